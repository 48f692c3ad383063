#include "renders/run_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/sim_time.h"
#include "robots/diagnoser_arrays.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"

namespace faultbench::renders {

namespace {

namespace fs = std::filesystem;
namespace topics = robots::topics;
using nlohmann::json;

// Reads run.json's keys, naming the file and the key path in each refusal.
class JsonReader {
 public:
  explicit JsonReader(std::string path) : path_(std::move(path)) {}

  const json& child(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.is_object() || !parent.contains(key)) fail(where + key, "missing");
    return parent[key];
  }
  double number(const json& parent, const std::string& key, const std::string& where) const {
    const json& v = child(parent, key, where);
    if (!v.is_number()) fail(where + key, "not a number");
    return v.get<double>();
  }
  std::string text(const json& parent, const std::string& key, const std::string& where) const {
    const json& v = child(parent, key, where);
    if (!v.is_string()) fail(where + key, "not a string");
    return v.get<std::string>();
  }
  std::optional<double> optional_number(const json& parent, const std::string& key) const {
    if (!parent.contains(key) || !parent[key].is_number()) return std::nullopt;
    return parent[key].get<double>();
  }
  std::string optional_text(const json& parent, const std::string& key) const {
    if (!parent.contains(key) || !parent[key].is_string()) return {};
    return parent[key].get<std::string>();
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw base::InputError(path_ + ": key " + key + ": " + what);
  }

  PlacedBox box(const json& j, const std::string& where) const {
    PlacedBox b;
    b.x = number(j, "x", where);
    b.y = number(j, "y", where);
    b.z = number(j, "z", where);
    b.yaw = number(j, "yaw", where);
    b.size_x = number(j, "size_x", where);
    b.size_y = number(j, "size_y", where);
    b.size_z = number(j, "size_z", where);
    if (j.contains("name") && j["name"].is_string()) b.name = j["name"].get<std::string>();
    if (j.contains("link") && j["link"].is_string()) b.link = j["link"].get<std::string>();
    return b;
  }

 private:
  std::string path_;
};

std::string index_key(const std::string& list, std::size_t i) {
  return list + "[" + std::to_string(i) + "].";
}

void read_world(const JsonReader& r, const json& world, RunRecord& out) {
  const json& arena = r.child(world, "arena", "world.");
  out.arena.size_x = r.number(arena, "size_x", "world.arena.");
  out.arena.size_y = r.number(arena, "size_y", "world.arena.");
  out.arena.wall_height = r.number(arena, "wall_height", "world.arena.");
  out.arena.wall_thickness = r.number(arena, "wall_thickness", "world.arena.");
  const json& boxes = r.child(arena, "boxes", "world.arena.");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    out.arena.boxes.push_back(r.box(boxes[i], index_key("world.arena.boxes", i)));
  }
  const json& waypoints = r.child(world, "waypoints", "world.");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::string where = index_key("world.waypoints", i);
    out.waypoints.push_back({r.text(waypoints[i], "name", where),
                             r.number(waypoints[i], "x", where),
                             r.number(waypoints[i], "y", where)});
  }
  const json& payloads = r.child(world, "payloads", "world.");
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    out.payloads.push_back(r.box(payloads[i], index_key("world.payloads", i)));
  }
}

Eigen::Isometry3d pose_of(const robots::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  // A recorded quaternion may be unnormalised or NaN after a fault: keep the position then.
  if (std::isfinite(q.norm()) && q.norm() > 1e-9) X.linear() = q.normalized().toRotationMatrix();
  return X;
}

template <class T>
const T* latest_at(const std::vector<T>& items, double t) {
  if (items.empty()) return nullptr;
  auto it = std::upper_bound(items.begin(), items.end(), t,
                             [](double time, const T& item) { return time < item.time_s; });
  return it == items.begin() ? &items.front() : &*(it - 1);
}

}  // namespace

RunRecord read_run_json(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / "run.json").string();
  std::ifstream in(path);
  if (!in) throw base::InputError(path + ": cannot open");
  json run;
  try {
    in >> run;
  } catch (const json::exception& e) {
    throw base::InputError(path + ": not JSON: " + e.what());
  }
  const JsonReader r(path);
  RunRecord out;
  const json& scenario = r.child(run, "scenario", "");
  out.scenario = r.text(scenario, "name", "scenario.");
  out.description = r.optional_text(scenario, "description");
  out.scenario_file = r.optional_text(scenario, "file");
  out.urdf_path = r.text(scenario, "urdf", "scenario.");
  out.seed = static_cast<std::uint64_t>(r.number(run, "seed", ""));
  out.duration_s = r.number(run, "duration_s", "");
  const json& faults = r.child(run, "faults", "");
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string where = index_key("faults", i);
    RecordedFault f;
    f.type = r.text(faults[i], "type", where);
    f.label = r.optional_text(faults[i], "label");
    f.onset_s = r.optional_number(faults[i], "onset_s");
    f.injected_s = r.optional_number(faults[i], "injected_s");
    f.end_s = r.optional_number(faults[i], "end_s");
    if (faults[i].contains("obstacle"))
      f.obstacle = r.box(faults[i]["obstacle"], where + "obstacle.");
    if (faults[i].contains("tyre")) {
      const json& t = faults[i]["tyre"];
      f.tyre = RecordedTyre{r.text(t, "joint", where + "tyre."),
                            r.number(t, "radius_loss", where + "tyre."),
                            r.number(t, "deflation_time_s", where + "tyre.")};
    }
    out.faults.push_back(f);
  }
  if (run.contains("summary")) {
    const json& m = run["summary"];
    out.summary.laps = static_cast<int>(r.optional_number(m, "laps").value_or(0));
    out.summary.goals_aborted = static_cast<int>(r.optional_number(m, "goals_aborted").value_or(0));
    out.summary.localisation_error_mean_m =
        r.optional_number(m, "localisation_error_mean_m").value_or(0);
    out.summary.localisation_error_max_m =
        r.optional_number(m, "localisation_error_max_m").value_or(0);
  }
  // Runs recorded before the world was written to run.json draw without the arena.
  if (run.contains("world")) read_world(r, run["world"], out);
  if (run.contains("provenance")) {
    const json& p = run["provenance"];
    RecordedProvenance& to = out.provenance;
    to.faultbench_version = r.optional_text(p, "faultbench_version");
    to.source_commit = r.optional_text(p, "source_commit");
    to.command_line = r.optional_text(p, "command_line");
    to.campaign = r.optional_text(p, "campaign");
    if (p.contains("model") && p["model"].is_object()) {
      to.model_dir = r.optional_text(p["model"], "dir");
      to.model_sha256 = r.optional_text(p["model"], "sha256");
    }
  }
  return out;
}

robots::RobotModel read_run_robot(const RunRecord& run, const std::string& run_dir) {
  try {
    return robots::RobotModel::from_urdf_file(run.urdf_path);
  } catch (const base::InputError& e) {
    throw base::InputError((fs::path(run_dir) / "run.json").string() +
                           ": key scenario.urdf: " + e.what());
  }
}

std::optional<std::string> published_class(const robots::TopicMessage& m) {
  if (!robots::is_diagnoser_array(m)) return std::nullopt;
  const auto& status = std::get<robots::DiagnosticArray>(m.message).status;
  if (status.empty()) return std::nullopt;
  for (const robots::KeyValue& kv : status.front().values) {
    if (kv.key == "class") return kv.value;
  }
  return std::nullopt;
}

RunRecord read_run_record(const std::string& run_dir) {
  RunRecord out = read_run_json(run_dir);
  // Only the topics a render draws: the run's other files are not read at all.
  robots::TelemetryCsvReader reader(
      run_dir, {topics::kGroundTruth, topics::kAmclPose, topics::kScan, topics::kDiagnostics});
  std::string last_class = "Normal";
  while (auto m = reader.next()) {
    const double t = base::seconds(m->time_ns);
    if (const auto* odom = std::get_if<robots::Odometry>(&m->message);
        odom && m->topic == topics::kGroundTruth) {
      out.truth.push_back({t, pose_of(odom->pose.pose)});
    } else if (const auto* amcl = std::get_if<robots::PoseWithCovarianceStamped>(&m->message)) {
      out.estimate.push_back({t, pose_of(amcl->pose.pose)});
    } else if (const auto* scan = std::get_if<robots::LaserScan>(&m->message)) {
      out.scans.push_back({t, scan->header.frame_id, scan->angle_min, scan->angle_increment,
                           scan->range_min, scan->range_max, scan->ranges});
    } else if (auto cls = published_class(*m); cls && *cls != last_class) {
      out.diagnoses.push_back({t, *cls});
      last_class = *cls;
    }
  }
  return out;
}

const TimedPose* pose_at(const std::vector<TimedPose>& poses, double t) {
  return latest_at(poses, t);
}

const TimedScan* scan_at(const std::vector<TimedScan>& scans, double t) {
  return latest_at(scans, t);
}

}  // namespace faultbench::renders
