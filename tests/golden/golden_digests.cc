#include "tests/golden/golden_digests.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "base/digest.h"
#include "base/error.h"
#include "base/file_bytes.h"
#include "robots/telemetry_csv.h"
#include "robots/telemetry_csv_reader.h"

namespace faultbench::golden {

namespace fs = std::filesystem;

std::string location_free_run_json(const std::string& text, const fs::path& source_root) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (const char* key : {"file", "robot", "urdf"}) {
    nlohmann::json& value = j["scenario"][key];
    if (!value.is_string()) continue;
    value = fs::path(value.get<std::string>()).lexically_relative(source_root).generic_string();
  }
  // What made the run (source commit, command line, model) is not what it did.
  j.erase("provenance");
  return j.dump(2);
}

std::string timing_free_results_json(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("wall_time_s");
  // What made the results (paths, source commit, command line) is not what they are.
  j.erase("provenance");
  // Every aggregate holds tick times: the diagnosers', each case's.
  const auto strip = [](nlohmann::json& node, const auto& self) -> void {
    if (!node.is_object()) return;
    node.erase("tick_cpu_s");
    node.erase("tick_wall_s");
    for (auto& [unused, child] : node.items()) self(child, self);
  };
  strip(j, strip);
  return j.dump(2);
}

Digests run_directory_digests(const fs::path& run_dir, const std::string& prefix,
                              const fs::path& source_root) {
  Digests out;
  for (const robots::KnownTopic& topic : robots::known_topics()) {
    const fs::path csv = run_dir / robots::topic_csv_filename(topic.topic);
    if (!fs::exists(csv)) continue;
    out[prefix + "/" + csv.filename().string()] =
        base::sha256_hex(base::read_file_bytes(csv.string()));
  }
  const fs::path run_json = run_dir / "run.json";
  out[prefix + "/run.json"] = base::sha256_hex(
      location_free_run_json(base::read_file_bytes(run_json.string()), source_root));
  return out;
}

Digests read_digests(const fs::path& file) {
  std::istringstream in(base::read_file_bytes(file.string()));
  Digests out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t gap = line.find("  ");
    if (gap != 64 || line.size() <= gap + 2) {
      throw base::InputError(file.string() + ":" + std::to_string(number) +
                             ": not \"<sha256>  <name>\"");
    }
    out[line.substr(gap + 2)] = line.substr(0, gap);
  }
  return out;
}

void write_digests(const fs::path& file, const Digests& digests) {
  std::string text =
      "# Golden digests (tests/golden/golden_digests.h). Regenerate only when a change of\n"
      "# behaviour is intended, with scripts/update_golden_digests.sh, and say so in the commit.\n";
  for (const auto& [name, digest] : digests) text += digest + "  " + name + "\n";
  base::write_file_bytes(file.string(), text);
}

std::vector<std::string> digest_differences(const Digests& expected, const Digests& actual) {
  std::vector<std::string> out;
  for (const auto& [name, digest] : expected) {
    const auto it = actual.find(name);
    if (it == actual.end()) {
      out.push_back("missing: " + name);
    } else if (it->second != digest) {
      out.push_back("changed: " + name);
    }
  }
  for (const auto& [name, unused] : actual) {
    if (!expected.count(name)) out.push_back("new: " + name);
  }
  return out;
}

}  // namespace faultbench::golden
