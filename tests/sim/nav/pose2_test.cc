#include "sim/nav/pose2.h"

#include <gtest/gtest.h>
#include <cmath>
#include <numbers>

namespace faultbench::sim::nav {

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 X_AB{1.0, -2.0, 0.7};
  const Pose2 I = compose(X_AB, inverse(X_AB));
  EXPECT_NEAR(I.x, 0.0, 1e-12);
  EXPECT_NEAR(I.y, 0.0, 1e-12);
  EXPECT_NEAR(I.yaw, 0.0, 1e-12);
}

TEST(Pose2, ComposeRotatesTheChildOffset) {
  const Pose2 X_AC = compose({1.0, 0.0, std::numbers::pi / 2}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(X_AC.x, 1.0, 1e-12);
  EXPECT_NEAR(X_AC.y, 1.0, 1e-12);
}

TEST(Pose2, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25 - 4 * std::numbers::pi), 0.25, 1e-12);
}

}  // namespace faultbench::sim::nav
