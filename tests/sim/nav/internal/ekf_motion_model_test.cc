#include "sim/nav/internal/ekf_motion_model.h"

#include <gtest/gtest.h>
#include <cmath>
#include <numbers>

#include "base/random.h"

namespace faultbench::sim::nav::internal {
namespace {

TEST(EkfMotionModel, JacobianMatchesCentralDifferences) {
  base::Rng rng(42);
  constexpr double kStep = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    EkfVector s;
    s << rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.normal(0, 1),
        rng.normal(0, 0.3), rng.normal(0, 1);
    const double dt = rng.uniform(0.001, 0.5);
    const EkfMatrix F = propagation_jacobian(s, dt);
    for (int j = 0; j < 6; ++j) {
      EkfVector plus = s, minus = s;
      plus(j) += kStep;
      minus(j) -= kStep;
      const EkfVector column = (propagate(plus, dt) - propagate(minus, dt)) / (2 * kStep);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(F(i, j), column(i), 1e-8) << "d" << i << "/d" << j << " trial " << trial;
      }
    }
  }
}

TEST(EkfMotionModel, StraightLineStepMovesAlongTheHeading) {
  EkfVector s;
  s << 1.0, 2.0, std::numbers::pi / 6, 0.5, 0.0, 0.0;
  const EkfVector next = propagate(s, 2.0);
  EXPECT_NEAR(next(0), 1.0 + std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(next(1), 2.0 + 0.5, 1e-12);
  EXPECT_NEAR(next(2), std::numbers::pi / 6, 1e-15);
}

}  // namespace
}  // namespace faultbench::sim::nav::internal
