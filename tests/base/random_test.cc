#include "base/random.h"

#include <gtest/gtest.h>
#include <cmath>

namespace faultbench::base {

TEST(Rng, SameSeedGivesSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, ChildStreamsDifferByNameAndAreReproducible) {
  const Rng parent(7);
  Rng imu = parent.child("imu"), imu_again = parent.child("imu"), lidar = parent.child("lidar");
  const double first = imu.uniform();
  EXPECT_EQ(first, imu_again.uniform());
  EXPECT_NE(first, lidar.uniform());
}

TEST(Rng, NormalHasRequestedMoments) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(2.0, 0.5);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  // Standard error of the mean is 0.5 / sqrt(n) ~ 0.0011; these bounds are ~9 sigma.
  EXPECT_NEAR(mean, 2.0, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.01);
}

TEST(Rng, UniformStaysInItsInterval) {
  Rng rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform(-1.0, 2.0);
    EXPECT_GE(u, -1.0);
    EXPECT_LT(u, 2.0);
  }
}

}  // namespace faultbench::base
