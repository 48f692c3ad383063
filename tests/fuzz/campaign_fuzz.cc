// A campaign file (scenarios/paper.yaml, sweep.yaml), its scenarios from the shipped ones, and
// the list of runs it expands to.

#include "scenarios/campaign.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  faultbench::fuzz::refused_or_done([&] {
    const faultbench::scenarios::CampaignSpec c = faultbench::scenarios::load_campaign_text(
        faultbench::fuzz::as_text(data, size), "fuzz.yaml", FAULTBENCH_SOURCE_DIR "/scenarios");
    faultbench::scenarios::campaign_runs(c, c.training);
    faultbench::scenarios::campaign_runs(c, c.evaluation);
  });
  return 0;
}
