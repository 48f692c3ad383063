#include "sim/floor_footprint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace faultbench::sim {

namespace {

std::array<Eigen::Vector2d, 4> corners(const FloorRect& r) {
  const Eigen::Vector2d c(r.x, r.y), u(std::cos(r.yaw), std::sin(r.yaw)), v(-u.y(), u.x());
  return {c + r.half_x * u + r.half_y * v, c - r.half_x * u + r.half_y * v,
          c - r.half_x * u - r.half_y * v, c + r.half_x * u - r.half_y * v};
}

// Whether the projections of both rectangles' corners on `axis` are apart.
bool separated_on(const Eigen::Vector2d& axis, const std::array<Eigen::Vector2d, 4>& a,
                  const std::array<Eigen::Vector2d, 4>& b) {
  const auto span = [&axis](const std::array<Eigen::Vector2d, 4>& pts) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector2d& p : pts) {
      lo = std::min(lo, p.dot(axis));
      hi = std::max(hi, p.dot(axis));
    }
    return std::pair{lo, hi};
  };
  const auto [alo, ahi] = span(a);
  const auto [blo, bhi] = span(b);
  return ahi <= blo || bhi <= alo;
}

}  // namespace

bool rects_overlap(const FloorRect& a, const FloorRect& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const double yaw : {a.yaw, b.yaw}) {
    const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
    if (separated_on(u, ca, cb) || separated_on(Eigen::Vector2d(-u.y(), u.x()), ca, cb)) {
      return false;
    }
  }
  return true;
}

FootprintBounds footprint_bounds(const robots::RobotModel& robot) {
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (const robots::Link& link : robot.links()) {
    const Eigen::Isometry3d X_RL = robot.X_RootL(link.name);
    for (const robots::PlacedGeometry& c : link.collisions) {
      const Eigen::Isometry3d X_RS = X_RL * c.X_LS;
      const Eigen::Vector3d o = X_RS.translation();
      Eigen::Vector2d half = Eigen::Vector2d::Zero();  // the shape's half extent along x and y
      const robots::Geometry& g = c.geometry;
      switch (g.kind) {
        case robots::Geometry::Kind::kBox:
          for (int i = 0; i < 2; ++i) {
            half[i] = 0.5 * X_RS.linear().row(i).cwiseAbs().dot(g.box_size);
          }
          break;
        case robots::Geometry::Kind::kCylinder:
          for (int i = 0; i < 2; ++i) {
            const double a = std::abs(X_RS.linear()(i, 2));  // its axis along root x or y
            half[i] = a * g.length / 2 + g.radius * std::sqrt(std::max(0.0, 1.0 - a * a));
          }
          break;
        case robots::Geometry::Kind::kSphere:
          half.setConstant(g.radius);
          break;
        case robots::Geometry::Kind::kMesh:
          continue;  // not simulated
      }
      lo_x = std::min(lo_x, o.x() - half.x());
      hi_x = std::max(hi_x, o.x() + half.x());
      lo_y = std::min(lo_y, o.y() - half.y());
      hi_y = std::max(hi_y, o.y() + half.y());
    }
  }
  if (!(lo_x <= hi_x)) return {};
  return {lo_x, hi_x, lo_y, hi_y};
}

FloorRect placed_footprint(const FootprintBounds& b, double x, double y, double yaw,
                           double margin) {
  const double cx = (b.min_x + b.max_x) / 2, cy = (b.min_y + b.max_y) / 2;
  return {x + std::cos(yaw) * cx - std::sin(yaw) * cy, y + std::sin(yaw) * cx + std::cos(yaw) * cy,
          yaw, b.length() / 2 + margin, b.width() / 2 + margin};
}

std::string arena_solid_overlapping(const ArenaSpec& arena, const FloorRect& rect) {
  for (const Eigen::Vector2d& p : corners(rect)) {
    if (std::abs(p.x()) > arena.size_x / 2 || std::abs(p.y()) > arena.size_y / 2) {
      return "the arena's walls";
    }
  }
  for (const ArenaBox& box : arena.obstacles) {
    if (rects_overlap(rect, {box.x, box.y, box.yaw, box.size_x / 2, box.size_y / 2})) {
      return "obstacle " + box.name;
    }
  }
  return "";
}

}  // namespace faultbench::sim
