#pragma once
// What the renders need of one recorded run (the directory `faultbench run` writes): the world
// it drove in and its fault schedule from run.json, and the poses, scans and published
// diagnoses from its topic CSVs. Read once; renders of any time come from it.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "robots/robot_model.h"

namespace faultbench::renders {

// A box in the world frame (arena crates, the unseen obstacle) or in a link's frame (payloads).
struct PlacedBox {
  std::string name;
  std::string link;                           // payloads only: the link it is fixed to
  double x = 0, y = 0, z = 0;                 // m, centre
  double yaw = 0;                             // rad, about z
  double size_x = 0, size_y = 0, size_z = 0;  // m, full edge lengths
};

struct ArenaLayout {
  double size_x = 0, size_y = 0;               // m, inner extent, centred on the world origin
  double wall_height = 0, wall_thickness = 0;  // m
  std::vector<PlacedBox> boxes;                // the obstacles the map knows
};

struct RouteWaypoint {
  std::string name;
  double x = 0, y = 0;  // m, world frame
};

// A deflating tyre as run.json gives it: its rolling radius falls linearly from the onset.
struct RecordedTyre {
  std::string joint;            // the wheel's joint in the URDF
  double radius_loss = 0;       // fraction of the radius lost when flat
  double deflation_time_s = 0;  // s from onset to flat
};

struct RecordedFault {
  std::string type;                   // run.json's faults[i].type: "deflated_tyre", ...
  std::string label;                  // the class its rows get: "AbNormalFlatyre", ...
  std::optional<double> onset_s;      // when it first acted; absent if the run ended first
  std::optional<double> injected_s;   // when it was injected
  std::optional<double> end_s;        // when it ended, if it had a duration
  std::optional<PlacedBox> obstacle;  // the unseen obstacle where it was dropped
  std::optional<RecordedTyre> tyre;   // the deflated tyre
};

struct TimedPose {
  double time_s = 0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // base_link in the world (map)
};

struct TimedScan {
  double time_s = 0;
  std::string frame_id;
  double angle_min = 0, angle_increment = 0;  // rad
  double range_min = 0, range_max = 0;        // m
  std::vector<float> ranges;
};

// A change of the class the diagnoser published on `diagnostics`.
struct DiagnosisChange {
  double time_s = 0;
  std::string fault_class;  // "Normal", "AbNormalFlatyre", ...
};

// run.json's summary of the mission.
struct MissionSummary {
  int laps = 0;
  int goals_aborted = 0;
  double localisation_error_mean_m = 0, localisation_error_max_m = 0;
};

// run.json's provenance: what made the run. Empty where it recorded null, and all empty for a
// run.json written before faultbench recorded it.
struct RecordedProvenance {
  std::string faultbench_version, source_commit, command_line, campaign, model_dir, model_sha256;
};

struct RunRecord {
  std::string scenario;
  std::string description;
  std::string scenario_file;
  std::uint64_t seed = 0;
  double duration_s = 0;
  std::string urdf_path;  // as run.json gives it (relative to where the run was started)
  ArenaLayout arena;
  std::vector<RouteWaypoint> waypoints;
  std::vector<PlacedBox> payloads;
  std::vector<RecordedFault> faults;
  MissionSummary summary;
  std::vector<TimedPose> truth;     // ground_truth, when recorded
  std::vector<TimedPose> estimate;  // amcl_pose: the robot's own belief, map frame
  std::vector<TimedScan> scans;
  std::vector<DiagnosisChange> diagnoses;
  RecordedProvenance provenance;
};

// run.json alone: scenario, world and faults. Throws base::InputError naming the file and key.
RunRecord read_run_json(const std::string& run_dir);
// run.json and the telemetry. Throws base::InputError naming the file at fault.
RunRecord read_run_record(const std::string& run_dir);

// The robot of a run, read from the URDF that run.json names (scenario.urdf); throws
// base::InputError naming that key when it cannot be read.
robots::RobotModel read_run_robot(const RunRecord& run, const std::string& run_dir);

// The class a diagnoser's array on `diagnostics` publishes, if `m` is one.
std::optional<std::string> published_class(const robots::TopicMessage& m);

// The latest entry at or before t (the first when t precedes them all); nullptr when empty.
const TimedPose* pose_at(const std::vector<TimedPose>& poses, double t);
const TimedScan* scan_at(const std::vector<TimedScan>& scans, double t);

}  // namespace faultbench::renders
