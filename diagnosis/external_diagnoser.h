#pragma once
// A diagnoser outside the bench, run as a process (`--diagnoser-cmd "python3 my_diag.py"`) and
// scored beside the bench's own. It reads the telemetry on stdin as JSON lines
// (robots/telemetry_json.h), and after the messages of each tick a line {"tick": 12.4} (s, every
// 0.1 s of the message clock, as the bench's diagnosers tick); it answers each tick line with one
// line on stdout:
//   {"time": 12.4, "class": "AbNormalFlatyre", "component": "front_right_wheel",
//    "action": "return_to_emergency_waypoint", "confidence": 0.9}
// (class Normal or AbNormal<Label>; component, action and confidence optional). A diagnoser
// that ends (crashes), does not answer within its time (hangs) or answers with something else
// (garbage) never stops the mission: each such tick is Normal, the problem is counted and named
// (problems()), and after a crash or a hang the process is gone and every later tick Normal.
// docs/diagnosis.md#your-own-diagnoser has the protocol in full.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"

namespace faultbench::diagnosis {

struct ExternalDiagnoserOptions {
  std::string command;             // run by /bin/sh -c
  std::string name = "external";   // its name in events, scores and reports
  double tick_period_s = 0.1;      // as the bench's diagnosers
  double answer_timeout_s = 10.0;  // wall time a tick's answer (or a write) may take
};

// Throws base::InputError when the options cannot make a diagnoser: an empty command, or a
// built-in diagnoser's name.
void check_external_diagnoser(const ExternalDiagnoserOptions& options);

// What went wrong with an external diagnoser's process, for the user.
struct ExternalDiagnoserProblems {
  int unanswered_ticks = 0;        // after it crashed or hung
  int bad_answers = 0;             // lines that were not a tick's answer
  std::vector<std::string> notes;  // the first bad answer, the crash or the hang, one sentence each
};

class ExternalDiagnoser : public Diagnoser {
 public:
  // Starts the command; base::InputError when it cannot, or when the name is a built-in's.
  explicit ExternalDiagnoser(ExternalDiagnoserOptions options);
  ~ExternalDiagnoser() override;

  std::string_view name() const override;
  std::vector<DiagnosisEvent> on_message(const robots::TopicMessage& msg) override;
  std::vector<DiagnosisEvent> advance_to(std::int64_t time_ns) override;
  std::vector<robots::TopicMessage> take_published() override;
  const std::vector<base::CpuWallSeconds>& tick_times() const override;

  const ExternalDiagnoserProblems& problems() const { return problems_; }

 private:
  struct Process;

  DiagnosisEvent tick(std::int64_t tick_ns);
  // The event a reply line gives, or nullopt (counted and noted) when it is not one.
  std::optional<DiagnosisEvent> parse_answer(const std::string& line, std::int64_t tick_ns);
  void give_up(const std::string& why);
  void publish(const DiagnosisEvent& e, std::int64_t time_ns);

  ExternalDiagnoserOptions options_;
  std::unique_ptr<Process> process_;  // null once it crashed or hung
  std::optional<std::int64_t> next_tick_ns_;
  std::int64_t period_ns_;
  int answers_read_ = 0;
  ExternalDiagnoserProblems problems_;
  std::vector<base::CpuWallSeconds> tick_times_;
  std::vector<robots::TopicMessage> published_;
};

}  // namespace faultbench::diagnosis
