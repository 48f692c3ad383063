#pragma once
// Where a render looks from: a view and a projection in OpenGL's conventions, and the pixel a
// world point lands on (the tests check renders by it).

#include <Eigen/Geometry>

namespace faultbench::renders::internal {

struct Camera {
  int width = 1280, height = 720;                            // px
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // world -> eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye -> clip
};

// Straight down on the rectangle [x_min, x_max] x [y_min, y_max] (m), orthographic, world +x
// to the right and +y up the image, the whole rectangle in view at the largest scale.
Camera top_down_camera(double x_min, double x_max, double y_min, double y_max, int width,
                       int height);

// Behind and above a robot whose base is at X_WB, looking past it along its heading, in
// perspective: what a chase camera on a drone would see.
Camera chase_camera(const Eigen::Isometry3d& X_WB, int width, int height);

// The pixel (column, row from the top-left corner, fractional) a world point projects to.
Eigen::Vector2d pixel_of(const Camera& camera, const Eigen::Vector3d& p_W);

}  // namespace faultbench::renders::internal
