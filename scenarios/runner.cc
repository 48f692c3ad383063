#include "scenarios/runner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include "base/build_info.h"
#include "base/check.h"
#include "base/error.h"
#include "base/sim_time.h"
#include "robots/telemetry_bag.h"
#include "robots/telemetry_bus.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"
#include "scenarios/fault_params.h"
#include "scenarios/fault_truth.h"
#include "scenarios/internal/known_map.h"
#include "scenarios/internal/mission_actions.h"
#include "scenarios/internal/output_directory.h"
#include "sim/nav/navigation_stack.h"
#include "sim/world.h"

namespace faultbench::scenarios {

using internal::known_map;
using internal::mission_command;
using internal::OutputDirectory;

namespace {

using base::seconds;

constexpr std::int64_t kLocalisationSamplePeriodNs = 20'000'000;  // 50 Hz

sim::nav::Pose2 planar(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return {X.translation().x(), X.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

// Running mean and maximum of a sampled error.
struct ErrorStats {
  double sum = 0.0, max = 0.0;
  std::uint64_t n = 0;
  void add(double e) {
    sum += e;
    max = std::max(max, e);
    ++n;
  }
  double mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
};

// Follows the ground truth over the span of the latest action carried out.
class ActionTracker {
 public:
  ActionTracker(const sim::nav::NavigationStack& navigation, std::vector<ActionRecord>& records,
                std::vector<sim::nav::Pose2>& targets)
      : navigation_(navigation), records_(records), targets_(targets) {}

  // After each physics step: opens the span of each action the stack carried out, then adds
  // the step's motion to the open span.
  void update(const sim::TruthState& truth) {
    const Eigen::Vector3d p = truth.X_WB.translation();
    while (applied_ < navigation_.mission_events().size()) {
      close(p);
      const sim::nav::MissionEvent& e = navigation_.mission_events()[applied_];
      ActionRecord& r = records_.at(applied_);
      r.applied = e.stamp;
      r.effect = sim::nav::mission_effect_name(e.effect);
      open_ = applied_++;
      still_since_.reset();
    }
    if (open_ != kNoSpan) {
      if (has_last_)
        records_[open_].distance_after += std::hypot(p.x() - last_.x(), p.y() - last_.y());
      const double speed = std::hypot(truth.v_WB.x(), truth.v_WB.y());
      if (speed >= kRestSpeed) {
        still_since_.reset();
      } else if (!still_since_) {
        still_since_ = seconds(truth.time_ns);
      }
    }
    last_ = p;
    has_last_ = true;
  }

  // Closes the open span at the run's end.
  void finish() { close(last_); }

 private:
  void close(const Eigen::Vector3d& p) {
    if (open_ == kNoSpan) return;
    ActionRecord& r = records_[open_];
    r.stopped_at = still_since_;
    if (r.command == sim::nav::mission_command_name(sim::nav::MissionCommandKind::kGoTo)) {
      const sim::nav::Pose2& target = targets_[open_];
      r.distance_to_target = std::hypot(p.x() - target.x, p.y() - target.y);
    }
    open_ = kNoSpan;
  }

  const sim::nav::NavigationStack& navigation_;
  std::vector<ActionRecord>& records_;
  std::vector<sim::nav::Pose2>& targets_;
  std::size_t applied_ = 0;
  // The action whose span is open (GCC 12 misreads an optional here as uninitialised).
  static constexpr std::size_t kNoSpan = SIZE_MAX;
  std::size_t open_ = kNoSpan;
  std::optional<double> still_since_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
};

// For each go-to action, the first SUCCEEDED off-route goal within its span.
void find_arrivals(const std::vector<sim::nav::GoalEvent>& events,
                   std::vector<ActionRecord>& actions) {
  for (std::size_t i = 0; i < actions.size(); ++i) {
    ActionRecord& a = actions[i];
    if (!a.applied || a.command != "go_to") continue;
    const double end = i + 1 < actions.size() && actions[i + 1].applied
                           ? *actions[i + 1].applied
                           : std::numeric_limits<double>::infinity();
    for (const sim::nav::GoalEvent& e : events) {
      if (e.waypoint_index == sim::nav::GoalManager::kOffRoute &&
          e.status == sim::nav::GoalStatus::kSucceeded && e.stamp >= *a.applied && e.stamp < end) {
        a.reached_at = e.stamp;
        break;
      }
    }
  }
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json actions_json(const std::vector<ActionRecord>& actions) {
  nlohmann::json out = nlohmann::json::array();
  for (const ActionRecord& a : actions) {
    out.push_back({{"action", a.action},
                   {"command", a.command},
                   {"issued_s", a.issued},
                   {"applied_s", optional_number(a.applied)},
                   {"effect", a.effect},
                   {"distance_after_m", a.distance_after},
                   {"stopped_at_s", optional_number(a.stopped_at)},
                   {"reached_at_s", optional_number(a.reached_at)},
                   {"distance_to_target_m", optional_number(a.distance_to_target)}});
  }
  return out;
}

nlohmann::json box_json(double x, double y, double z, double yaw, double size_x, double size_y,
                        double size_z) {
  return {{"x", x},           {"y", y},           {"z", z},          {"yaw", yaw},
          {"size_x", size_x}, {"size_y", size_y}, {"size_z", size_z}};
}

// What the world is made of, for the renders: a recorded run draws without its scenario file.
nlohmann::json world_json(const ScenarioSpec& spec) {
  const sim::ArenaSpec& a = spec.world.arena;
  nlohmann::json boxes = nlohmann::json::array();
  for (const sim::ArenaBox& b : a.obstacles) {
    nlohmann::json box = box_json(b.x, b.y, b.size_z / 2, b.yaw, b.size_x, b.size_y, b.size_z);
    box["name"] = b.name;
    boxes.push_back(box);
  }
  nlohmann::json waypoints = nlohmann::json::array();
  for (const Waypoint& w : spec.mission.waypoints) {
    waypoints.push_back({{"name", w.name}, {"x", w.x}, {"y", w.y}});
  }
  nlohmann::json payloads = nlohmann::json::array();
  for (const sim::Payload& p : spec.world.payloads) {
    nlohmann::json box = box_json(p.x, p.y, p.z, 0.0, p.size_x, p.size_y, p.size_z);
    box["name"] = p.name;
    box["link"] = p.link;
    box["mass"] = p.mass;
    payloads.push_back(box);
  }
  return {{"arena",
           {{"size_x", a.size_x},
            {"size_y", a.size_y},
            {"wall_height", a.wall_height},
            {"wall_thickness", a.wall_thickness},
            {"boxes", boxes}}},
          {"start",
           {{"x", spec.world.start.x}, {"y", spec.world.start.y}, {"yaw", spec.world.start.yaw}}},
          {"waypoints", waypoints},
          {"payloads", payloads}};
}

// What made the run: the one key that differs between two runs of the same scenario and seed
// from other commands or builds (the golden digests leave it out).
nlohmann::json provenance_json(const RunProvenance& p) {
  const auto text_or_null = [](const std::string& s) -> nlohmann::json {
    if (s.empty()) return nullptr;
    return s;
  };
  nlohmann::json model = nullptr;
  if (!p.model_dir.empty()) model = {{"dir", p.model_dir}, {"sha256", p.model_sha256}};
  return {{"faultbench_version", std::string(base::faultbench_version())},
          {"source_commit", std::string(base::source_commit())},
          {"command_line", text_or_null(p.command_line)},
          {"campaign", text_or_null(p.campaign_name)},
          {"model", model},
          {"diagnoser_command", text_or_null(p.diagnoser_command)}};
}

nlohmann::json run_json(const ScenarioSpec& spec, const RunSummary& summary,
                        const std::vector<sim::ScheduledFault>& faults, bool supervised,
                        const RunProvenance& provenance) {
  nlohmann::json j;
  j["faultbench_version"] = FAULTBENCH_VERSION;
  j["scenario"] = {{"name", spec.name},        {"description", spec.description},
                   {"file", spec.source_path}, {"sha256", spec.source_sha256},
                   {"robot", spec.robot_path}, {"urdf", spec.world.params.urdf_path}};
  j["seed"] = spec.world.seed;
  j["physics_rate_hz"] = spec.world.physics.rate;
  j["duration_s"] = spec.mission.duration;
  nlohmann::json schedule = nlohmann::json::array();
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const sim::FaultSpec& f = faults[i].spec();
    const FaultTruth truth = fault_truth(f);
    nlohmann::json entry = {{"type", sim::fault_type_name(f.type)},
                            {"label", truth.fault_class},
                            {"components", truth.components},
                            {"params", nlohmann::json::parse(fault_params_json(f))}};
    if (f.onset.lap) entry["onset_rule"] = "after lap " + std::to_string(*f.onset.lap);
    if (f.onset.waypoint)
      entry["onset_rule"] = entry["onset_rule"].get<std::string>() + " at " + *f.onset.waypoint;
    if (f.onset.time) entry["onset_rule"] = "at time";
    if (faults[i].effect_onset_ns()) {
      entry["onset_ns"] = *faults[i].effect_onset_ns();
      entry["onset_s"] = seconds(*faults[i].effect_onset_ns());
    } else {
      entry["onset_ns"] = nullptr;
    }
    if (faults[i].onset_ns()) entry["injected_s"] = seconds(*faults[i].onset_ns());
    if (f.type == sim::FaultType::kDeflatedTyre) {
      entry["tyre"] = {{"joint", f.deflated_tyre.joint},
                       {"radius_loss", f.deflated_tyre.radius_loss},
                       {"deflation_time_s", f.deflated_tyre.deflation_time}};
    }
    if (f.type == sim::FaultType::kUnseenObstacle && faults[i].onset_ns()) {
      const sim::UnseenObstacleParams& p = f.unseen_obstacle;
      const sim::ObstaclePlacement at = sim::unseen_obstacle_placement(p, spec.world.waypoints);
      entry["obstacle"] = box_json(at.x, at.y, p.size_z / 2, at.yaw, p.size_x, p.size_y, p.size_z);
    }
    if (faults[i].end_ns()) entry["end_s"] = seconds(*faults[i].end_ns());
    if (f.intermittent_on)
      entry["intermittent"] = {{"on_s", *f.intermittent_on}, {"off_s", *f.intermittent_off}};
    schedule.push_back(entry);
  }
  j["faults"] = schedule;
  nlohmann::json arrivals = nlohmann::json::array();
  for (const WaypointArrival& a : summary.arrivals) {
    arrivals.push_back({{"waypoint", a.waypoint}, {"lap", a.lap}, {"time_s", a.time}});
  }
  j["summary"] = {
      {"laps", summary.laps},
      {"goals_aborted", summary.goals_aborted},
      {"arrivals", arrivals},
      {"localisation_error_mean_m", summary.localisation_error_mean},
      {"localisation_error_max_m", summary.localisation_error_max},
      {"localisation_error_mean_before_fault_m", summary.localisation_error_mean_before_fault},
      {"localisation_error_mean_after_fault_m", summary.localisation_error_mean_after_fault}};
  j["topics"] = summary.message_counts;
  // Only when there is something to say, so the run.json of every shipped scenario stays as it was.
  if (!summary.notes.empty()) j["notes"] = summary.notes;
  j["world"] = world_json(spec);
  // Only a supervised run has the key, so an open-loop run.json stays as it always was.
  if (supervised) j["actions"] = actions_json(summary.actions);
  j["provenance"] = provenance_json(provenance);
  return j;
}

// Localisation error samples (m): the whole run, and before and after the first fault acts.
struct LocalisationErrors {
  ErrorStats all, before, after;

  void add(const sim::nav::Pose2& estimate, const sim::World& world, std::int64_t now_ns) {
    const Eigen::Vector3d truth = world.truth().X_WB.translation();
    const double e = std::hypot(estimate.x - truth.x(), estimate.y - truth.y());
    all.add(e);
    bool any_fault = false;
    for (const auto& f : world.faults()) any_fault |= f.onset_ns() && now_ns >= *f.onset_ns();
    (any_fault ? after : before).add(e);
  }
};

// The laps, arrivals and aborted goals of the goal manager's events.
void summarise_goals(const sim::nav::GoalManager& goals, const MissionSpec& mission,
                     RunSummary& summary) {
  summary.laps = goals.laps_completed();
  int lap = 1;
  for (const sim::nav::GoalEvent& e : goals.events()) {
    if (e.status == sim::nav::GoalStatus::kAborted) {
      ++summary.goals_aborted;
      continue;
    }
    // The emergency goal is off the route: neither an arrival nor a lap.
    if (e.waypoint_index == sim::nav::GoalManager::kOffRoute) continue;
    if (e.status != sim::nav::GoalStatus::kSucceeded) continue;
    summary.arrivals.push_back({mission.waypoints[e.waypoint_index].name, lap, e.stamp});
    if (e.waypoint_index == 0) ++lap;
  }
}

// The ground truth of each scheduled fault.
std::vector<FaultRecord> fault_records(const std::vector<sim::ScheduledFault>& faults) {
  std::vector<FaultRecord> out;
  for (const sim::ScheduledFault& f : faults) {
    FaultRecord r;
    r.type = sim::fault_type_name(f.spec().type);
    r.label = std::string("AbNormal") + sim::fault_label(f.spec().type);
    if (f.effect_onset_ns()) r.onset = seconds(*f.effect_onset_ns());
    if (f.onset_ns()) r.injected = seconds(*f.onset_ns());
    if (f.end_ns()) r.end = seconds(*f.end_ns());
    out.push_back(r);
  }
  return out;
}

// Closes the telemetry, writes run.json and moves the staged directory into place.
void commit_outputs(OutputDirectory& output, std::optional<robots::TelemetryRecorder>& recorder,
                    std::optional<robots::TelemetryBagWriter>& bag, const nlohmann::json& run) {
  if (recorder) recorder->close();
  if (bag) bag->close();
  std::ofstream json(output.staging_path() + "/run.json");
  json << run.dump(2) << '\n';
  json.close();
  if (!json) throw base::InputError(output.staging_path() + "/run.json: write failed");
  output.commit();
}

}  // namespace

RunSummary run_scenario(const ScenarioSpec& spec, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<OutputDirectory> output;
  if (!options.output_dir.empty()) output.emplace(options.output_dir);

  // The world and the robot's software.
  sim::World world(spec.world);
  const sim::nav::KnownMap map = known_map(spec.world.arena);
  std::vector<sim::nav::Pose2> waypoints;
  for (const Waypoint& w : spec.mission.waypoints) waypoints.push_back({w.x, w.y, 0.0});
  const sim::nav::Pose2 X_MB0{spec.world.start.x, spec.world.start.y, spec.world.start.yaw};
  sim::nav::NavigationStack navigation(spec.navigation, map, waypoints, X_MB0, planar(world.X_BL()),
                                       base::Rng(spec.world.seed).child("planner").next_u64());

  // The bus and what listens to it: the recorder, the counts, the observer, the supervisor.
  robots::TelemetryBus bus;
  std::optional<robots::TelemetryRecorder> recorder;
  if (output && spec.outputs.telemetry) {
    recorder.emplace(output->staging_path());
    bus.subscribe_all([&](const robots::TopicMessage& m) { recorder->record(m); });
  }
  std::optional<robots::TelemetryBagWriter> bag;
  if (output && spec.outputs.bag) {
    bag.emplace(output->staging_path() + "/run.bag", spec.world.robot);
    bus.subscribe_all([&](const robots::TopicMessage& m) { bag->record(m); });
  }
  std::map<std::string, std::uint64_t> counts;
  bus.subscribe_all([&](const robots::TopicMessage& m) { ++counts[m.topic]; });
  if (options.observer) bus.subscribe_all(options.observer);
  Supervisor* const supervisor = options.supervisor;
  if (supervisor) {
    // The supervisor judges from telemetry alone: the simulator's truth stays the scorer's.
    bus.subscribe_all([supervisor](const robots::TopicMessage& m) {
      if (m.topic != robots::topics::kGroundTruth) supervisor->on_message(m);
    });
  }

  RunSummary summary;
  std::vector<sim::nav::Pose2> action_targets;  // per action: the go-to pose, if any
  ActionTracker tracker(navigation, summary.actions, action_targets);
  summary.scenario = spec.name;
  summary.seed = spec.world.seed;
  LocalisationErrors errors;
  const std::int64_t end_ns = base::nanoseconds(spec.mission.duration);
  const std::int64_t progress_period_ns = base::nanoseconds(1.0);
  std::int64_t next_progress_ns = progress_period_ns;
  std::int64_t next_error_ns = 0;
  std::vector<robots::TopicMessage> derived;
  sim::Inputs inputs;
  inputs.cmd_drive = navigation.cmd_drive();

  // A lap onset fires when the lap closes; with a waypoint, at the next arrival there: the
  // route's next goal is then the waypoint after it.
  auto trigger_lap_faults = [&]() {
    for (std::size_t i = 0; i < world.faults().size(); ++i) {
      const sim::FaultOnset& onset = world.faults()[i].spec().onset;
      if (!onset.lap || navigation.goals().laps_completed() < *onset.lap) continue;
      if (onset.waypoint) {
        const auto& route = spec.mission.waypoints;
        const auto at = std::find_if(route.begin(), route.end(),
                                     [&](const Waypoint& w) { return w.name == *onset.waypoint; });
        FB_CHECK(at != route.end());
        const auto next = static_cast<int>((at - route.begin() + 1) % route.size());
        if (navigation.goals().goal_index() != next) continue;
      }
      world.trigger_fault(i);
    }
  };
  trigger_lap_faults();

  // The loop: one physics step, its messages, the navigation's tick, the supervisor.
  while (world.time_ns() < end_ns) {
    sim::StepRecord record = world.step(inputs);
    derived.clear();
    for (const robots::TopicMessage& m : record.messages) {
      bus.publish(m);
      navigation.on_message(m, derived);
    }
    navigation.tick(record.time_ns, derived);
    for (const robots::TopicMessage& m : derived) bus.publish(m);
    if (supervisor) {
      // Its outputs go on the bus; its action to the navigation, at the next controller tick.
      for (const robots::TopicMessage& m : supervisor->take_outputs()) {
        FB_CHECK(m.topic != robots::topics::kGroundTruth && m.time_ns <= record.time_ns);
        bus.publish(m);
      }
      if (const std::optional<diagnosis::Action> action = supervisor->take_action()) {
        const sim::nav::MissionCommand command = mission_command(*action, spec.mission);
        ActionRecord r;
        r.action = diagnosis::action_name(*action);
        r.command = sim::nav::mission_command_name(command.kind);
        r.issued = seconds(record.time_ns);
        summary.actions.push_back(r);
        action_targets.push_back(command.goal);
        navigation.command(command);
      }
      tracker.update(world.truth());
    }
    inputs.cmd_drive = navigation.cmd_drive();
    trigger_lap_faults();
    if (options.truth_observer) options.truth_observer(world.truth());
    if (record.time_ns >= next_error_ns) {
      errors.add(navigation.X_MB(), world, record.time_ns);
      next_error_ns += kLocalisationSamplePeriodNs;
    }
    if (options.progress && record.time_ns >= next_progress_ns) {
      options.progress(seconds(record.time_ns), spec.mission.duration);
      next_progress_ns += progress_period_ns;
    }
  }

  // The summary.
  tracker.finish();
  find_arrivals(navigation.goals().events(), summary.actions);
  summary.simulated_seconds = seconds(world.time_ns());
  summarise_goals(navigation.goals(), spec.mission, summary);
  summary.localisation_error_mean = errors.all.mean();
  summary.localisation_error_max = errors.all.max;
  summary.localisation_error_mean_before_fault = errors.before.mean();
  summary.localisation_error_mean_after_fault = errors.after.mean();
  summary.faults = fault_records(world.faults());
  summary.message_counts = counts;
  summary.notes = world.notes();

  // The outputs.
  if (output) {
    commit_outputs(
        *output, recorder, bag,
        run_json(spec, summary, world.faults(), supervisor != nullptr, options.provenance));
    summary.output_dir = options.output_dir;
    if (output->removed_stale_partial()) {
      summary.notes.push_back(options.output_dir +
                              ".partial was left by a run stopped before its end, and removed");
    }
  }
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace faultbench::scenarios
