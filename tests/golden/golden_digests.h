#pragma once
// Golden digests, in the manner of Box2D's hash checks: the SHA-256 of every topic CSV and
// run.json of the recorded missions, and of a small campaign's results.json, checked in as
// tests/golden/digests.sha256. Each entry is "<digest>  <name>" (sha256sum's layout); the name
// is "<mission>/<file>" or "campaign/results.json".
//
// What is digested is what must not change unnoticed: the bytes of each topic CSV as written;
// run.json with its three paths (scenario file, robot, URDF) relative to the checkout, so a
// clone elsewhere gives the same digest; results.json without its wall-clock figures
// (wall_time_s, tick_cpu_s, tick_wall_s), which no seed fixes.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace faultbench::golden {

using Digests = std::map<std::string, std::string>;  // name -> lower-case hex SHA-256

// The digests of one recorded run directory, each named "<prefix>/<file>": its topic CSVs
// (robots::known_topics' file names) and its run.json, paths relative to source_root.
Digests run_directory_digests(const std::filesystem::path& run_dir, const std::string& prefix,
                              const std::filesystem::path& source_root);

// run.json's text with scenario.file, scenario.robot and scenario.urdf relative to source_root.
std::string location_free_run_json(const std::string& text,
                                   const std::filesystem::path& source_root);
// results.json's text without wall_time_s, any tick_cpu_s or tick_wall_s, and the provenance.
std::string timing_free_results_json(const std::string& text);

// Reads and writes a digests file. read throws base::InputError naming the file and line of a
// malformed entry.
Digests read_digests(const std::filesystem::path& file);
void write_digests(const std::filesystem::path& file, const Digests& digests);

// One line per name whose digest differs, is missing or is new: "changed: <name>", "missing:
// <name>" (expected, not produced), "new: <name>" (produced, not expected). Empty when equal.
std::vector<std::string> digest_differences(const Digests& expected, const Digests& actual);

}  // namespace faultbench::golden
