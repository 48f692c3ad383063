#include "robots/diagnoser_arrays.h"

#include <algorithm>

#include "robots/topics.h"

namespace faultbench::robots {

bool is_diagnoser_array(const TopicMessage& msg) {
  if (msg.topic != topics::kDiagnostics) return false;
  const auto* array = std::get_if<DiagnosticArray>(&msg.message);
  if (array == nullptr || array->status.empty()) return false;
  return std::all_of(array->status.begin(), array->status.end(), [](const DiagnosticStatus& s) {
    return s.name.starts_with(kDiagnoserStatusPrefix);
  });
}

}  // namespace faultbench::robots
