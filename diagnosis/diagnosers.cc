#include "diagnosis/diagnosers.h"

#include "diagnosis/internal/ros_baseline_diagnoser.h"
#include "diagnosis/internal/two_tier_diagnoser.h"

namespace faultbench::diagnosis {

using internal::DiagnoserMode;
using internal::RosBaselineDiagnoser;
using internal::TwoTierDiagnoser;

std::vector<std::unique_ptr<Diagnoser>> make_diagnosers(const ModelBundle& bundle) {
  std::vector<std::unique_ptr<Diagnoser>> out;
  for (DiagnoserMode mode :
       {DiagnoserMode::kTwoTier, DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly})
    out.push_back(std::make_unique<TwoTierDiagnoser>(bundle, mode));
  out.push_back(std::make_unique<RosBaselineDiagnoser>());
  return out;
}

}  // namespace faultbench::diagnosis
