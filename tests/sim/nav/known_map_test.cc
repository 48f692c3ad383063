#include "sim/nav/known_map.h"

#include <gtest/gtest.h>

namespace faultbench::sim::nav {

TEST(KnownMap, DistanceIsSignedToTheNearestBox) {
  KnownMap map;
  map.boxes.push_back({"crate", 0.0, 0.0, 0.5, 0.25, 0.0});
  EXPECT_NEAR(map.distance_to_nearest_box(1.5, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(map.distance_to_nearest_box(0.0, 0.0), -0.25, 1e-12);
  EXPECT_NEAR(map.distance_to_nearest_box(0.5 + 3.0, 0.25 + 4.0), 5.0, 1e-12);
}

TEST(KnownMap, EveryBoxGivesFourClosedEdges) {
  KnownMap map;
  map.boxes.push_back({"a", 1.0, 1.0, 0.5, 0.5, 0.3});
  const auto segs = map.segments();
  ASSERT_EQ(segs.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(segs[i].x1, segs[(i + 1) % 4].x0);
    EXPECT_DOUBLE_EQ(segs[i].y1, segs[(i + 1) % 4].y0);
  }
}

}  // namespace faultbench::sim::nav
