#include "scenarios/campaign_evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include "base/sim_time.h"
#include "diagnosis/external_diagnoser.h"
#include "diagnosis/telemetry_run.h"
#include "robots/diagnoser_arrays.h"
#include "scenarios/fault_truth.h"
#include "sim/nav/mission_command.h"

namespace faultbench::scenarios {

DiagnoserPanel::DiagnoserPanel(std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers,
                               bool in_the_loop)
    : diagnosers_(std::move(diagnosers)), events_(diagnosers_.size()), in_the_loop_(in_the_loop) {}

DiagnoserPanel::~DiagnoserPanel() = default;

void DiagnoserPanel::take(std::size_t i, std::vector<diagnosis::DiagnosisEvent> events) {
  for (diagnosis::DiagnosisEvent& e : events) {
    if (i == 0) {
      const diagnosis::DiagnosisEvent* before = events_[0].empty() ? nullptr : &events_[0].back();
      if (on_change_ && (!before || before->fault_class != e.fault_class ||
                         before->component != e.component || before->action != e.action))
        on_change_(e);
      if (e.action != last_action_) {
        last_action_ = e.action;
        pending_action_ = e.action;
      }
    }
    events_[i].push_back(std::move(e));
  }
}

void DiagnoserPanel::on_message(const robots::TopicMessage& msg) {
  if (robots::is_diagnoser_array(msg)) return;  // its own output, live or recorded
  for (std::size_t i = 0; i < diagnosers_.size(); ++i) take(i, diagnosers_[i]->on_message(msg));
}

std::vector<robots::TopicMessage> DiagnoserPanel::take_outputs() {
  std::vector<robots::TopicMessage> out;
  for (std::size_t i = 0; i < diagnosers_.size(); ++i) {
    std::vector<robots::TopicMessage> published = diagnosers_[i]->take_published();
    if (i != 0) continue;  // the observers' arrays are dropped: one array per topic and tick
    for (robots::TopicMessage& m : published) {
      // The ROS baseline's own arrays read like the robot's (jackal_node: ...): on the bus they
      // would be taken for its telemetry, so only faultbench's diagnosis arrays go out.
      if (robots::is_diagnoser_array(m)) out.push_back(std::move(m));
    }
  }
  return out;
}

std::vector<std::string> DiagnoserPanel::problems() const {
  std::vector<std::string> out;
  for (const auto& d : diagnosers_) {
    const auto* external = dynamic_cast<const diagnosis::ExternalDiagnoser*>(d.get());
    if (external == nullptr) continue;
    const diagnosis::ExternalDiagnoserProblems& p = external->problems();
    out.insert(out.end(), p.notes.begin(), p.notes.end());
    if (p.bad_answers > 0 || p.unanswered_ticks > 0) {
      out.push_back(std::string(external->name()) + ": " + std::to_string(p.bad_answers) +
                    " bad answers, " + std::to_string(p.unanswered_ticks) +
                    " ticks unanswered after it ended; each such tick scored as Normal");
    }
  }
  return out;
}

std::optional<diagnosis::Action> DiagnoserPanel::take_action() {
  if (!in_the_loop_) return std::nullopt;
  return std::exchange(pending_action_, std::nullopt);
}

void DiagnoserPanel::finish(std::int64_t end_ns) {
  for (std::size_t i = 0; i < diagnosers_.size(); ++i) {
    take(i, diagnosers_[i]->advance_to(end_ns));
    diagnosers_[i]->take_published();
  }
}

diagnosis::GroundTruth run_ground_truth(const ScenarioSpec& spec, const RunSummary& summary) {
  diagnosis::GroundTruth truth;
  truth.case_name = spec.name;
  truth.run_start_s = 0.0;
  truth.run_end_s = spec.mission.duration;
  // Every fault that acted, each with its own onset and end. A fault that never acted (the run
  // ended before the robot reached the obstacle) is no part of it: a run in which none acted is
  // nominal, nothing to detect, and every diagnosis in it a false alarm.
  std::vector<diagnosis::TruthFault> acted;
  for (std::size_t i = 0; i < summary.faults.size() && i < spec.world.faults.size(); ++i) {
    if (!summary.faults[i].onset) continue;
    FaultTruth fault = fault_truth(spec.world.faults[i]);
    acted.push_back({i, std::move(fault.fault_class), std::move(fault.components),
                     *summary.faults[i].onset, summary.faults[i].end});
  }
  truth.set_faults(std::move(acted));
  return truth;
}

diagnosis::ClosedLoop closed_loop(const diagnosis::GroundTruth& truth, const RunSummary& summary,
                                  const std::vector<diagnosis::DiagnosisEvent>& events) {
  using sim::nav::MissionCommandKind;
  const auto is = [](const ActionRecord& a, MissionCommandKind kind) {
    return a.command == sim::nav::mission_command_name(kind);
  };
  std::vector<diagnosis::ActionOutcome> outcomes;
  for (std::size_t i = 0; i < summary.actions.size(); ++i) {
    const ActionRecord& a = summary.actions[i];
    diagnosis::ActionOutcome o;
    o.time = a.issued;
    o.action = a.action;
    if (a.applied) {
      const double span_end = i + 1 < summary.actions.size() && summary.actions[i + 1].applied
                                  ? *summary.actions[i + 1].applied
                                  : summary.simulated_seconds;
      if (is(a, MissionCommandKind::kGoTo)) {
        o.achieved_at = a.reached_at;
      } else if (is(a, MissionCommandKind::kStop)) {
        o.achieved_at = a.stopped_at;
      } else if (is(a, MissionCommandKind::kReplan)) {
        if (a.effect == sim::nav::mission_effect_name(sim::nav::MissionEffect::kGoalResent)) {
          for (const WaypointArrival& w : summary.arrivals) {
            if (w.time >= *a.applied && w.time < span_end) {
              o.achieved_at = w.time;
              break;
            }
          }
        }
      } else {
        o.achieved_at = a.applied;  // slow_down, resume: done once carried out
      }
      o.achieved = o.achieved_at.has_value();
    }
    outcomes.push_back(std::move(o));
  }
  std::string end_state = "route";
  for (auto it = summary.actions.rbegin(); it != summary.actions.rend(); ++it) {
    if (!it->applied) continue;
    if (is(*it, MissionCommandKind::kGoTo)) {
      end_state = it->reached_at ? "at_emergency_waypoint" : "off_route";
    } else if (is(*it, MissionCommandKind::kStop)) {
      end_state = "stopped";
    }
    break;
  }
  return diagnosis::score_closed_loop(truth, events, std::move(outcomes), std::move(end_state));
}

EvaluatedRun evaluate_run(const ScenarioSpec& spec, const CampaignRun& run, DiagnoserPanel& panel,
                          const diagnosis::PersistenceRule& rule, const std::string& output_dir,
                          const RunProvenance& provenance) {
  RunOptions options;
  options.output_dir = output_dir;
  options.provenance = provenance;
  options.supervisor = &panel;
  EvaluatedRun out;
  out.run = run;
  out.summary = run_scenario(spec, options);
  panel.finish(base::nanoseconds(spec.mission.duration));
  out.truth = run_ground_truth(spec, out.summary);
  for (std::size_t i = 0; i < panel.size(); ++i) {
    out.events.push_back(panel.events(i));
    out.scores.push_back(diagnosis::score_run(out.truth, panel.diagnoser(i).name(), panel.events(i),
                                              panel.diagnoser(i).tick_times(), rule));
  }
  if (panel.size() > 0 && panel.in_the_loop()) {
    out.scores[0].loop = closed_loop(out.truth, out.summary, panel.events(0));
  }
  out.problems = panel.problems();
  return out;
}

diagnosis::ReplayedSpan diagnose_recorded_run(const std::string& recording, DiagnoserPanel& panel,
                                              const robots::TopicRemap& remap) {
  diagnosis::ReplayedSpan span;
  diagnosis::replay_recorded_run(
      recording, {},
      [&](const robots::TopicMessage& m) {
        if (m.topic == "ground_truth") return;  // the scorer's, never a diagnoser's
        if (span.messages > 0 && m.time_ns > span.last_ns + kMaxClockJumpNs) {
          if (span.skipped++ == 0) span.first_skipped_ns = m.time_ns;
          return;
        }
        if (span.messages++ == 0) span.first_ns = span.last_ns = m.time_ns;
        span.last_ns = std::max(span.last_ns, m.time_ns);
        panel.on_message(m);
      },
      remap);
  const std::optional<diagnosis::RunGroundTruth> truth =
      diagnosis::recorded_ground_truth(recording);
  panel.finish(truth ? truth->duration_ns : span.last_ns);
  return span;
}

}  // namespace faultbench::scenarios
