#include "tests/scenarios/truth_csv.h"

#include <cstdio>
#include <sstream>

#include "base/error.h"
#include "base/file_bytes.h"
#include "robots/telemetry_csv_reader.h"

namespace faultbench::scenarios {

namespace {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void write_truth_csv(const std::string& path, const std::vector<sim::TruthState>& truth) {
  std::ostringstream out;
  out << "time_ns,x,y,vx,vy";
  if (!truth.empty()) {
    for (const sim::WheelTruth& w : truth.front().wheels) {
      out << "," << w.joint << ".radius," << w.joint << ".angular_velocity";
    }
  }
  out << ",obstacles_x_y...\n";
  for (const sim::TruthState& s : truth) {
    out << s.time_ns << "," << exact(s.X_WB.translation().x()) << ","
        << exact(s.X_WB.translation().y()) << "," << exact(s.v_WB.x()) << "," << exact(s.v_WB.y());
    for (const sim::WheelTruth& w : s.wheels) {
      out << "," << exact(w.radius) << "," << exact(w.angular_velocity);
    }
    for (const Eigen::Isometry3d& X_WO : s.X_WO) {
      out << "," << exact(X_WO.translation().x()) << "," << exact(X_WO.translation().y());
    }
    out << "\n";
  }
  base::write_file_bytes(path, out.str());
}

std::vector<sim::TruthState> read_truth_csv(const std::string& path) {
  std::istringstream in(base::read_file_bytes(path));
  std::string line;
  if (!std::getline(in, line)) throw base::InputError(path + ": empty");
  // The header names the wheels: "<joint>.radius,<joint>.angular_velocity" after five columns.
  const std::vector<std::string> header = robots::split_csv_line(line, path + ":1");
  std::vector<std::string> joints;
  for (std::size_t c = 5; c + 1 < header.size(); c += 2) {
    joints.push_back(header[c].substr(0, header[c].find('.')));
  }
  std::vector<sim::TruthState> out;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> cells = robots::split_csv_line(line, where);
    if (cells.size() < 5 + 2 * joints.size() || (cells.size() - 5) % 2 != 0) {
      throw base::InputError(where + ": " + std::to_string(cells.size()) + " cells");
    }
    sim::TruthState s;
    try {
      s.time_ns = std::stoll(cells[0]);
      s.X_WB.translation() << std::stod(cells[1]), std::stod(cells[2]), 0.0;
      s.v_WB << std::stod(cells[3]), std::stod(cells[4]), 0.0;
      std::size_t c = 5;
      for (const std::string& joint : joints) {
        sim::WheelTruth w;
        w.joint = joint;
        w.radius = std::stod(cells[c++]);
        w.angular_velocity = std::stod(cells[c++]);
        s.wheels.push_back(w);
      }
      for (; c < cells.size(); c += 2) {
        Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
        X_WO.translation() << std::stod(cells[c]), std::stod(cells[c + 1]), 0.0;
        s.X_WO.push_back(X_WO);
      }
    } catch (const std::logic_error&) {
      throw base::InputError(where + ": not a number");
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace faultbench::scenarios
