#include "diagnosis/diagnoser.h"

#include <algorithm>

#include "robots/topics.h"

namespace faultbench::diagnosis {

Diagnoser::~Diagnoser() = default;

bool is_diagnoser_array(const robots::TopicMessage& msg) {
  if (msg.topic != robots::topics::kDiagnostics) return false;
  const auto* array = std::get_if<robots::DiagnosticArray>(&msg.message);
  if (array == nullptr || array->status.empty()) return false;
  return std::all_of(
      array->status.begin(), array->status.end(),
      [](const robots::DiagnosticStatus& s) { return s.name.starts_with(kDiagnoserStatusPrefix); });
}

}  // namespace faultbench::diagnosis
