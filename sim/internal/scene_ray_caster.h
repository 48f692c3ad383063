#pragma once
// The lidar's view of the Bullet scene: a RayCaster that casts against the scene's collision
// world. World's sensors and the benchmarks use this one class, so both measure the same path.

#include "sim/internal/bullet_scene.h"
#include "sim/internal/lidar_model.h"

namespace faultbench::sim::internal {

class SceneRayCaster : public RayCaster {
 public:
  explicit SceneRayCaster(const BulletScene& scene) : scene_(scene) {}
  // Distance (m) from `from` to the first surface that is not the robot's, or +inf (world).
  double cast(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const override {
    return scene_.cast_ray(from, to);
  }
  void cast_all(const Eigen::Vector3d& from, const std::vector<Eigen::Vector3d>& to,
                std::vector<double>& distances) const override {
    scene_.cast_rays(from, to, distances);
  }

 private:
  const BulletScene& scene_;
};

}  // namespace faultbench::sim::internal
