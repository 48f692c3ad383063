#pragma once
// Shared by the tests of a campaign split over shards or MPI ranks: a small campaign written
// into a scratch directory, its model trained once, and results.json without the figures that
// are wall-clock measurements.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace cli_tests {

// Three cases over four held-out seeds, 12 s each: 12 runs of different lengths of work.
inline std::string small_campaign_text() {
  return std::string("name: small_scale\nscenario_dir: ") + FAULTBENCH_SOURCE_DIR +
         "/scenarios\n"
         "scenarios: [baseline_jackal, lidarIntercept_jackal, flatyre_jackal]\n"
         "duration: 12\n"
         "training: {seeds: [1], onsets: [{time: 6}]}\n"
         "evaluation: {seeds: [2, 3, 4, 5], onsets: [{time: 6}]}\n"
         "features: {sets: [extended]}\n"
         "algorithms: [j48]\n";
}

// results.json without wall_time_s, the per-tick times (tick_cpu_s, tick_wall_s) and the
// provenance (the command lines, and so the sessions, differ from one way of running to another).
inline nlohmann::json timeless_results(const std::filesystem::path& dir) {
  std::ifstream in(dir / "results.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("wall_time_s");
  j.erase("provenance");
  for (auto& [name, d] : j["diagnosers"].items()) {
    d.erase("tick_cpu_s");
    d.erase("tick_wall_s");
    for (auto& [c, f] : d["cases"].items()) {
      f.erase("tick_cpu_s");
      f.erase("tick_wall_s");
    }
  }
  return j;
}

struct Scratch {
  std::filesystem::path path;
  explicit Scratch(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("faultbench_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Scratch() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

}  // namespace cli_tests
