#pragma once
// A 3D scene as plain data, in the world frame (z up, metres): lit solids (boxes, cylinders)
// and unlit lines (route, trajectories, lidar rays). What the off-screen renderer draws; built
// from a recorded run by renders/run_scene.h.

#include <Eigen/Geometry>
#include <vector>

#include "renders/internal/plot.h"

namespace faultbench::renders::internal {

struct Solid {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  // The solid's frame in the world: a box is centred on it; a cylinder too, its axis along z.
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // m; a cylinder's is (2r, 2r, length)
  Colour colour;
};

// Points joined in order (closed: the last back to the first), taken two by two as separate
// segments, or drawn as dots.
struct Lines {
  enum class Kind { kStrip, kLoop, kSegments, kPoints };
  Kind kind = Kind::kStrip;
  std::vector<Eigen::Vector3d> points;  // m, world frame
  Colour colour;
  float width_px = 2.0f;  // line width, or dot size
};

struct Scene {
  Colour background{38, 42, 50};
  std::vector<Solid> solids;
  std::vector<Lines> lines;
};

}  // namespace faultbench::renders::internal
