#include "scripted_supervisor.h"
#include "base/sim_time.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "robots/diagnoser_arrays.h"
#include "robots/topics.h"

namespace faultbench::scenarios {

void ScriptedSupervisor::on_message(const robots::TopicMessage& msg) {
  now_ns_ = std::max(now_ns_, msg.time_ns);
  ++seen_[msg.topic];
}

std::vector<robots::TopicMessage> ScriptedSupervisor::take_outputs() {
  std::vector<robots::TopicMessage> out;
  if (now_ns_ < next_publish_ns_) return out;
  next_publish_ns_ += base::kNsPerSecond;
  robots::DiagnosticArray m;
  m.header = {static_cast<std::uint32_t>(published_++), now_ns_, ""};
  robots::DiagnosticStatus s;
  s.name = std::string(robots::kDiagnoserStatusPrefix).append("scripted");
  s.hardware_id = "jackal";
  s.message = last_action_;
  s.values.push_back({"action", last_action_});
  m.status.push_back(s);
  out.push_back({robots::topics::kDiagnostics, now_ns_, m});
  return out;
}

std::optional<diagnosis::Action> ScriptedSupervisor::take_action() {
  if (next_ >= script_.size()) return std::nullopt;
  const auto& [time, action] = script_[next_];
  if (now_ns_ < base::nanoseconds(time)) return std::nullopt;
  ++next_;
  last_action_ = diagnosis::action_name(action);
  return action;
}

}  // namespace faultbench::scenarios
