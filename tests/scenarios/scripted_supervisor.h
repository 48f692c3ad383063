#pragma once
// A supervisor for tests: issues scripted actions at fixed simulated times and publishes a
// one-status DiagnosticArray at 1 Hz naming the last action, as the diagnoser will.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/sim_time.h"
#include "scenarios/supervisor.h"

namespace faultbench::scenarios {

class ScriptedSupervisor : public Supervisor {
 public:
  // script: (s, action) in time order; each is issued once the telemetry reaches its time.
  explicit ScriptedSupervisor(std::vector<std::pair<double, diagnosis::Action>> script)
      : script_(std::move(script)) {}

  void on_message(const robots::TopicMessage& msg) override;
  std::vector<robots::TopicMessage> take_outputs() override;
  std::optional<diagnosis::Action> take_action() override;

  // Messages seen per topic.
  const std::map<std::string, std::uint64_t>& seen() const { return seen_; }
  // DiagnosticArrays published.
  std::uint64_t published() const { return published_; }

 private:
  std::vector<std::pair<double, diagnosis::Action>> script_;
  std::size_t next_ = 0;
  std::int64_t now_ns_ = 0;
  std::int64_t next_publish_ns_ = base::kNsPerSecond;
  std::uint64_t published_ = 0;
  std::string last_action_ = "none";
  std::map<std::string, std::uint64_t> seen_;
};

}  // namespace faultbench::scenarios
