// Compares (check) or writes (write) the golden digests of the recorded missions and the small
// campaign against tests/golden/digests.sha256.
//
//   golden_digests check|write DIGESTS_FILE SOURCE_ROOT MISSIONS_DIR CAMPAIGN_DIR MISSION...

#include <exception>
#include <iostream>
#include <string>

#include "base/digest.h"
#include "base/file_bytes.h"
#include "tests/golden/golden_digests.h"

int main(int argc, char** argv) {
  using namespace faultbench;
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc < 7 || (mode != "check" && mode != "write")) {
    std::cerr << "usage: golden_digests check|write DIGESTS_FILE SOURCE_ROOT MISSIONS_DIR "
                 "CAMPAIGN_DIR MISSION...\n";
    return 2;
  }
  const std::string digests_file = argv[2], source_root = argv[3], missions = argv[4],
                    campaign = argv[5];
  try {
    golden::Digests actual;
    for (int i = 6; i < argc; ++i) {
      actual.merge(golden::run_directory_digests(missions + "/" + argv[i], argv[i], source_root));
    }
    actual["campaign/results.json"] = base::sha256_hex(
        golden::timing_free_results_json(base::read_file_bytes(campaign + "/results.json")));
    if (mode == "write") {
      golden::write_digests(digests_file, actual);
      std::cout << "golden_digests: wrote " << actual.size() << " digests to " << digests_file
                << "\n";
      return 0;
    }
    const std::vector<std::string> differences =
        golden::digest_differences(golden::read_digests(digests_file), actual);
    if (differences.empty()) {
      std::cout << "golden_digests: all " << actual.size() << " digests match\n";
      return 0;
    }
    std::cerr << "golden_digests: " << differences.size() << " of the outputs differ from "
              << digests_file << ":\n";
    for (const std::string& d : differences) std::cerr << "  " << d << "\n";
    std::cerr << "If this change of behaviour is intended, regenerate them with\n"
              << "  scripts/update_golden_digests.sh\n"
              << "and say in the commit message what changed and why.\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "golden_digests: " << e.what() << "\n";
    return 2;
  }
}
