#include "sim/floor_footprint.h"

#include <gtest/gtest.h>

#include <numbers>

namespace faultbench::sim {

TEST(FloorFootprint, RectanglesOverlapOnlyWhenNoAxisSeparatesThem) {
  const FloorRect a{0.0, 0.0, 0.0, 1.0, 0.5};
  EXPECT_TRUE(rects_overlap(a, {1.5, 0.0, 0.0, 0.6, 0.1}));
  EXPECT_FALSE(rects_overlap(a, {1.7, 0.0, 0.0, 0.6, 0.1}));
  EXPECT_FALSE(rects_overlap(a, {2.0, 0.0, 0.0, 1.0, 0.5}));  // touching edges
  // Turned 45 degrees, a square's corner reaches 0.71 along x: clear of the box at 1.75, not 1.6.
  const double q = std::numbers::pi / 4;
  EXPECT_TRUE(rects_overlap(a, {1.6, 0.0, q, 0.5, 0.5}));
  EXPECT_FALSE(rects_overlap(a, {1.75, 0.0, q, 0.5, 0.5}));
  // Separated only along the turned rectangle's own axis.
  EXPECT_FALSE(rects_overlap({0.0, 0.0, q, 1.0, 0.05}, {0.5, -0.5, 0.0, 0.2, 0.2}));
}

TEST(FloorFootprint, TheBoundsTakeBoxesAndWheelsAsPlacedInTheRootFrame) {
  const robots::RobotModel robot = robots::RobotModel::from_urdf_string(R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.4 0.2 0.1"/></geometry></collision></link>
  <link name="wheel"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.04"/></geometry></collision></link>
  <joint name="w" type="continuous"><parent link="base"/><child link="wheel"/>
    <origin xyz="-0.2 0.15 0"/><axis xyz="0 1 0"/></joint>
</robot>)",
                                                                        "r.urdf");
  const FootprintBounds b = footprint_bounds(robot);
  EXPECT_NEAR(b.min_x, -0.3, 1e-9);  // the wheel, radius 0.1 about x = -0.2
  EXPECT_NEAR(b.max_x, 0.3, 1e-9);   // the box's front
  EXPECT_NEAR(b.min_y, -0.1, 1e-9);
  EXPECT_NEAR(b.max_y, 0.17, 1e-9);  // the wheel's outer face
  // Placed facing +y at (1, 2): its centre (0, 0.035) in the root frame turns to (-0.035, 0).
  const FloorRect r = placed_footprint(b, 1.0, 2.0, std::numbers::pi / 2, 0.01);
  EXPECT_NEAR(r.x, 1.0 - 0.035, 1e-9);
  EXPECT_NEAR(r.y, 2.0, 1e-9);
  EXPECT_NEAR(r.half_x, 0.31, 1e-9);
  EXPECT_NEAR(r.half_y, 0.145, 1e-9);
}

TEST(FloorFootprint, TheArenaNamesTheWallOrTheObstacleInTheWay) {
  const ArenaSpec arena;  // 4.4 m x 4.0 m, crates at (1.7, 1.5) and (-1.7, -1.5)
  EXPECT_EQ(arena_solid_overlapping(arena, {0.0, 0.0, 0.0, 0.3, 0.3}), "");
  EXPECT_EQ(arena_solid_overlapping(arena, {2.0, 0.0, 0.0, 0.3, 0.3}), "the arena's walls");
  EXPECT_EQ(arena_solid_overlapping(arena, {1.3, 1.1, 0.0, 0.3, 0.3}), "obstacle crate_ne");
}

}  // namespace faultbench::sim
