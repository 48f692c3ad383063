#pragma once
// A tick's diagnosis read back from the tick graph: the confirmed fault the evidence ranks
// highest, its component, whether it is intermittent, the action, the confidence, the cause
// chain through the ontology's states, and the rules and stated facts that explain it.

#include <cstddef>
#include <string>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "diagnosis/internal/tick_graph.h"
#include "diagnosis/internal/two_tier_diagnoser.h"

namespace faultbench::diagnosis::internal {

// `ml_classes` names the entries of an MlResult's distribution (the classifier's class values).
DiagnosisEvent conclude(const TickGraph& graph, const TickRecord& tick, DiagnoserMode mode,
                        const std::vector<std::string>& ml_classes, std::size_t max_facts);

}  // namespace faultbench::diagnosis::internal
