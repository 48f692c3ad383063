#include "sim/internal/bullet_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robots/robot_params.h"

namespace faultbench::sim::internal {

namespace {

WorldSpec jackal_world() {
  WorldSpec spec;
  spec.params =
      robots::load_robot_params(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml");
  spec.robot = robots::RobotModel::from_urdf_file(spec.params.urdf_path);
  return spec;
}

}  // namespace

// crate_ne spans x in [1.5, 1.9], y in [1.3, 1.7], z in [0, 0.5]; rays run along +y at z = 0.3.
TEST(BulletSceneCastRay, HitsABoxFaceAtItsExactDistance) {
  const BulletScene scene(jackal_world());
  EXPECT_NEAR(scene.cast_ray({1.7, 0.0, 0.3}, {1.7, 10.0, 0.3}), 1.3, 1e-12);
  EXPECT_NEAR(scene.cast_ray({1.899, 0.0, 0.3}, {1.899, 10.0, 0.3}), 1.3, 1e-12);
}

TEST(BulletSceneCastRay, MissesABoxByAMillimetrePastItsEdge) {
  const BulletScene scene(jackal_world());
  // Past the crate's edge at x = 1.9 the ray goes on to the north wall's face at y = 2.0.
  EXPECT_NEAR(scene.cast_ray({1.901, 0.0, 0.3}, {1.901, 10.0, 0.3}), 2.0, 1e-12);
}

// A lidar beam of the baseline mission at 0.8 s: 120 m long, it passes the crate's corner
// (1.9, 1.3) 2 mm outside and goes on to the east wall's face at x = 2.2. Bullet's iterative
// btSubsimplexConvexCast (the default of btCollisionWorld::rayTest) reported the crate at
// 3.22 m once the scene had stepped, though not in a fresh scene.
TEST(BulletSceneCastRay, GrazingBeamMissesACornerWhateverTheSceneHasDone) {
  BulletScene scene(jackal_world());
  for (int i = 0; i < 400; ++i) {
    scene.set_drive(5.0, 5.0, 12.6);
    scene.step();
  }
  const Eigen::Vector3d from(-0.54425909347137891, -0.79990630400610097, 0.32176067882886566);
  const Eigen::Vector3d to(90.494291713071689, 77.347007124968513, -1.9237211333486834);
  const Eigen::Vector3d direction = (to - from).normalized();
  const double to_east_wall = (2.2 - from.x()) / direction.x();
  EXPECT_NEAR(scene.cast_ray(from, to), to_east_wall, 1e-9);
}

TEST(BulletSceneCastRay, IgnoresTheRobotAndSeesTheFloor) {
  const BulletScene scene(jackal_world());
  const Eigen::Vector3d base = scene.base().X_WB.translation();
  // Straight down through the chassis from above: the floor's top face at z = 0.
  EXPECT_NEAR(scene.cast_ray(base + Eigen::Vector3d(0, 0, 1.0), base - Eigen::Vector3d(0, 0, 1.0)),
              base.z() + 1.0, 1e-12);
  // Straight up out of the arena: nothing.
  EXPECT_TRUE(std::isinf(scene.cast_ray({0, 0, 1.0}, {0, 0, 100.0})));
}

}  // namespace faultbench::sim::internal
