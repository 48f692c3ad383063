#include "diagnosis/external_diagnoser.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "base/error.h"
#include "base/number_text.h"
#include "base/sim_time.h"
#include "diagnosis/internal/child_process.h"
#include "diagnosis/results.h"
#include "robots/diagnoser_arrays.h"
#include "robots/telemetry_json.h"
#include "robots/topics.h"

namespace faultbench::diagnosis {

namespace {

using nlohmann::json;

std::optional<Action> action_named(const std::string& name) {
  for (Action a : {Action::kContinue, Action::kSlowDown, Action::kChangePlan,
                   Action::kReturnToEmergencyWaypoint, Action::kStop}) {
    if (action_name(a) == name) return a;
  }
  return std::nullopt;
}

// Normal or AbNormal<Label>, the label letters and digits ("+" joins several faults).
bool is_class_name(const std::string& s) {
  if (s == kNormal) return true;
  if (s.rfind(kAbNormalPrefix, 0) != 0 || s.size() == std::string(kAbNormalPrefix).size())
    return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+') return false;
  }
  return true;
}

// A line as the user's tool would show it: cut short, its control characters escaped.
std::string quoted(const std::string& line) {
  std::string out;
  for (char c : line.substr(0, 120)) {
    if (static_cast<unsigned char>(c) < 0x20) {
      out += "\\x";
      out += "0123456789abcdef"[(c >> 4) & 0xf];
      out += "0123456789abcdef"[c & 0xf];
    } else {
      out += c;
    }
  }
  return "'" + out + (line.size() > 120 ? "...'" : "'");
}

}  // namespace

void check_external_diagnoser(const ExternalDiagnoserOptions& options) {
  for (const std::string& built_in : kDiagnoserNames) {
    if (options.name == built_in)
      throw base::InputError("--diagnoser-name " + options.name + ": a built-in diagnoser's name");
  }
  if (options.command.empty()) throw base::InputError("--diagnoser-cmd: empty command");
}

struct ExternalDiagnoser::Process {
  explicit Process(const std::string& command) : child(command) {}
  internal::ChildProcess child;
};

ExternalDiagnoser::ExternalDiagnoser(ExternalDiagnoserOptions options)
    : options_(std::move(options)), period_ns_(base::nanoseconds(options_.tick_period_s)) {
  check_external_diagnoser(options_);
  process_ = std::make_unique<Process>(options_.command);
}

ExternalDiagnoser::~ExternalDiagnoser() = default;

std::string_view ExternalDiagnoser::name() const { return options_.name; }

std::vector<DiagnosisEvent> ExternalDiagnoser::on_message(const robots::TopicMessage& msg) {
  // The scorer's truth and the diagnosers' own arrays are no telemetry of the robot.
  if (msg.topic == robots::topics::kGroundTruth || robots::is_diagnoser_array(msg)) return {};
  std::vector<DiagnosisEvent> events;
  if (!next_tick_ns_) next_tick_ns_ = msg.time_ns + period_ns_;
  while (*next_tick_ns_ < msg.time_ns) {
    events.push_back(tick(*next_tick_ns_));
    *next_tick_ns_ += period_ns_;
  }
  if (process_) {
    const auto timeout = std::chrono::milliseconds(std::llround(options_.answer_timeout_s * 1e3));
    const auto io = process_->child.write(robots::message_json_line(msg) + "\n", timeout);
    if (io == internal::ChildProcess::Io::kTimeout) {
      give_up("stopped reading its stdin (a message waited " +
              std::to_string(options_.answer_timeout_s) + " s)");
    } else if (io == internal::ChildProcess::Io::kClosed) {
      give_up("ended before the message at " + base::fixed(base::seconds(msg.time_ns), 3) +
              " s (its stdin closed)");
    }
  }
  return events;
}

std::vector<DiagnosisEvent> ExternalDiagnoser::advance_to(std::int64_t time_ns) {
  std::vector<DiagnosisEvent> events;
  if (!next_tick_ns_) return events;
  while (*next_tick_ns_ <= time_ns) {
    events.push_back(tick(*next_tick_ns_));
    *next_tick_ns_ += period_ns_;
  }
  return events;
}

std::vector<robots::TopicMessage> ExternalDiagnoser::take_published() {
  return std::exchange(published_, {});
}

const std::vector<base::CpuWallSeconds>& ExternalDiagnoser::tick_times() const {
  return tick_times_;
}

DiagnosisEvent ExternalDiagnoser::tick(std::int64_t tick_ns) {
  const base::Stopwatch stopwatch;
  DiagnosisEvent event;
  event.time = base::seconds(tick_ns);
  event.diagnoser = options_.name;
  std::optional<DiagnosisEvent> answer;
  if (process_) {
    const auto timeout = std::chrono::milliseconds(std::llround(options_.answer_timeout_s * 1e3));
    const json tick_line = {{"tick", event.time}};
    std::string line;
    using Io = internal::ChildProcess::Io;
    Io io = process_->child.write(tick_line.dump() + "\n", timeout);
    if (io == Io::kOk) io = process_->child.read_line(line, timeout);
    if (io == Io::kOk) {
      ++answers_read_;
      answer = parse_answer(line, tick_ns);
    } else if (io == Io::kTimeout) {
      give_up("did not answer the tick at " + base::fixed(event.time, 3) + " s within " +
              base::fixed(options_.answer_timeout_s, 1) + " s (hung)");
    } else {
      give_up("ended before the tick at " + base::fixed(event.time, 3) + " s");
    }
  }
  if (!process_ && !answer) ++problems_.unanswered_ticks;
  if (answer) event = std::move(*answer);
  publish(event, tick_ns);
  tick_times_.push_back(stopwatch.elapsed());
  return event;
}

std::optional<DiagnosisEvent> ExternalDiagnoser::parse_answer(const std::string& line,
                                                              std::int64_t tick_ns) {
  const std::string where = "answer " + std::to_string(answers_read_) + " " + quoted(line);
  const auto bad = [&](const std::string& why) -> std::optional<DiagnosisEvent> {
    if (problems_.bad_answers++ == 0)
      problems_.notes.push_back(options_.name + ": " + where + ": " + why + " (that tick Normal)");
    return std::nullopt;
  };
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception&) {
    return bad("not JSON");
  }
  if (!j.is_object()) return bad("not a JSON object");
  if (!j.contains("time") || !j["time"].is_number()) return bad("no number \"time\"");
  const double time = j["time"].get<double>();
  if (std::fabs(time - base::seconds(tick_ns)) > 5e-7)
    return bad("\"time\" " + base::fixed(time, 3) + " s is not the tick's " +
               base::fixed(base::seconds(tick_ns), 3) + " s");
  if (!j.contains("class") || !j["class"].is_string() ||
      !is_class_name(j["class"].get<std::string>()))
    return bad("\"class\" is not Normal or AbNormal<Label>");
  DiagnosisEvent e;
  e.time = base::seconds(tick_ns);
  e.diagnoser = options_.name;
  e.fault_class = j["class"].get<std::string>();
  e.confidence = 1.0;
  if (j.contains("component")) {
    if (!j["component"].is_string()) return bad("\"component\" is not a string");
    e.component = j["component"].get<std::string>();
  }
  if (j.contains("action")) {
    const std::optional<Action> a =
        j["action"].is_string() ? action_named(j["action"].get<std::string>()) : std::nullopt;
    if (!a)
      return bad(
          "\"action\" is not one of continue, slow_down, change_plan, "
          "return_to_emergency_waypoint, stop");
    e.action = *a;
  }
  if (j.contains("confidence")) {
    if (!j["confidence"].is_number()) return bad("\"confidence\" is not a number");
    e.confidence = j["confidence"].get<double>();
  }
  e.rules.push_back("external:" + options_.name);
  return e;
}

void ExternalDiagnoser::give_up(const std::string& why) {
  if (!process_) return;
  process_->child.kill();
  const std::string status = process_->child.end_status();
  problems_.notes.push_back(options_.name + ": " + why + (status.empty() ? "" : ", " + status) +
                            "; every later tick Normal");
  process_.reset();
}

void ExternalDiagnoser::publish(const DiagnosisEvent& e, std::int64_t time_ns) {
  robots::DiagnosticStatus status;
  status.level =
      e.fault_class == kNormal ? robots::DiagnosticStatus::kOk : robots::DiagnosticStatus::kError;
  status.name = std::string(robots::kDiagnoserStatusPrefix).append(e.diagnoser);
  status.message = e.fault_class + " -> " + std::string(action_name(e.action));
  status.hardware_id = e.component;
  status.values = {{"class", e.fault_class},
                   {"component", e.component},
                   {"action", std::string(action_name(e.action))}};
  robots::DiagnosticArray array;
  array.header.stamp_ns = time_ns;
  array.status.push_back(std::move(status));
  published_.push_back({robots::topics::kDiagnostics, time_ns, std::move(array)});
}

}  // namespace faultbench::diagnosis
