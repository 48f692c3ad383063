#include "diagnosis/diagnosers.h"

#include "base/error.h"
#include "diagnosis/internal/ros_baseline_diagnoser.h"
#include "diagnosis/internal/two_tier_diagnoser.h"
#include "diagnosis/results.h"

namespace faultbench::diagnosis {

using internal::DiagnoserMode;
using internal::RosBaselineDiagnoser;
using internal::TwoTierDiagnoser;

std::vector<std::unique_ptr<Diagnoser>> make_diagnosers(const ModelBundle& bundle) {
  std::vector<std::unique_ptr<Diagnoser>> out;
  out.reserve(kDiagnoserNames.size());
  for (const std::string& name : kDiagnoserNames) out.push_back(make_diagnoser(bundle, name));
  return out;
}

std::unique_ptr<Diagnoser> make_diagnoser(const ModelBundle& bundle, const std::string& name) {
  if (name == "ros_baseline") return std::make_unique<RosBaselineDiagnoser>();
  for (DiagnoserMode mode :
       {DiagnoserMode::kTwoTier, DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly}) {
    if (name == internal::diagnoser_mode_name(mode))
      return std::make_unique<TwoTierDiagnoser>(bundle, mode);
  }
  throw base::InputError("unknown diagnoser " + name +
                         " (two_tier, ml_only, kb_only or ros_baseline)");
}

}  // namespace faultbench::diagnosis
