#pragma once
// Runs one scenario headless: a fresh simulated world, the robot's navigation software, the
// telemetry bus and recorder, the fault triggers, an optional supervisor in the loop, and a
// summary of what happened.
//   world.step -> sensor messages -> bus (recorder, navigation, supervisor) -> navigation.tick
//   -> supervisor outputs (bus) and action (navigation, at its next controller tick) -> cmd_drive

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "scenarios/scenario_spec.h"
#include "scenarios/supervisor.h"
#include "sim/world.h"

namespace faultbench::scenarios {

// When the robot reached a waypoint (move_base SUCCEEDED).
struct WaypointArrival {
  std::string waypoint;
  int lap = 0;        // the lap it belongs to (1-based)
  double time = 0.0;  // s
};

// A fault as it happened: the ground truth of the run.
struct FaultRecord {
  std::string type;   // lidar_loss, ...
  std::string label;  // AbNormal<label> in the data sets: Flatyre, ...
  // s, when the fault first acted on the robot (sim::ScheduledFault::effect_onset_ns): what a
  // diagnosis is labelled and scored against. Absent if the run ended first.
  std::optional<double> onset;
  std::optional<double> injected;  // s, when the bench injected it; an obstacle acts later
  std::optional<double> end;       // s, absent when it lasts to the end
};

// A supervisor's action and what it did to the mission, measured on the ground truth. Its span
// runs from when it was carried out to when the next action was (or the run's end).
struct ActionRecord {
  std::string action;                // diagnosis::action_name: stop, slow_down, ...
  std::string command;               // sim::nav::mission_command_name: stop, slow_down, ...
  double issued = 0.0;               // s, the physics step after which the supervisor gave it
  std::optional<double> applied;     // s, the controller tick that carried it out; absent if the
                                     // run ended first
  std::string effect;                // sim::nav::mission_effect_name; empty when never applied
  double distance_after = 0.0;       // m, ground-truth path length over its span
  std::optional<double> stopped_at;  // s, from when the robot stayed at rest (ground-truth
                                     // planar speed < kRestSpeed) to the end of its span
  std::optional<double> reached_at;  // s, go-to only: move_base SUCCEEDED at the target
  std::optional<double> distance_to_target;  // m, go-to only: ground truth to the target at
                                             // the end of its span
};

// m/s: ground-truth planar speed below which the robot counts as at rest.
inline constexpr double kRestSpeed = 0.02;

struct RunSummary {
  std::string scenario;
  std::string output_dir;
  std::uint64_t seed = 0;
  double simulated_seconds = 0.0;
  double wall_seconds = 0.0;
  int laps = 0;
  int goals_aborted = 0;
  std::vector<WaypointArrival> arrivals;
  // Localisation error: |map pose estimate - ground truth| in the plane (m), sampled at 50 Hz.
  double localisation_error_mean = 0.0;
  double localisation_error_max = 0.0;
  double localisation_error_mean_before_fault = 0.0;
  double localisation_error_mean_after_fault = 0.0;
  std::vector<FaultRecord> faults;
  std::map<std::string, std::uint64_t> message_counts;  // per topic
  std::vector<ActionRecord> actions;                    // the supervisor's, in order
  // What the run found in its way and dealt with, one sentence each (a DIR.partial that a
  // killed run left, removed), for the user to read.
  std::vector<std::string> notes;

  double real_time_factor() const {
    return wall_seconds > 0 ? simulated_seconds / wall_seconds : 0.0;
  }
};

// What made a run besides its scenario, for run.json's "provenance" (which also gives this
// faultbench's version and source commit): empty fields are recorded as null.
struct RunProvenance {
  std::string command_line;       // the command that ran it
  std::string campaign_name;      // the campaign it is an evaluation run of
  std::string model_dir;          // absolute: the model whose diagnosers were in the loop
  std::string model_sha256;       // diagnosis::model_fingerprint of model_dir
  std::string diagnoser_command;  // an external diagnoser's (--diagnoser-cmd)
};

// progress(simulated seconds so far, total simulated seconds).
using ProgressCallback = std::function<void(double, double)>;

struct RunOptions {
  // Where telemetry and run.json go. Written to DIR.partial and renamed when complete, so a run
  // that fails leaves nothing half-written. Empty: write nothing.
  std::string output_dir;
  ProgressCallback progress;
  // Every message, as published, for callers that watch a run (tests, the diagnoser).
  std::function<void(const robots::TopicMessage&)> observer;
  // The simulator's truth after every physics step: for the scorer and tests only.
  std::function<void(const sim::TruthState&)> truth_observer;
  // In the loop when set (not owned; it must outlive the run): sees the telemetry, publishes,
  // and acts on the mission. Without one the run is exactly the open-loop run.
  Supervisor* supervisor = nullptr;
  RunProvenance provenance;
};

// Runs the scenario to its duration. Throws base::InputError for unusable outputs.
RunSummary run_scenario(const ScenarioSpec& spec, const RunOptions& options);

}  // namespace faultbench::scenarios
