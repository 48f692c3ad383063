// The off-screen renderer on a known scene: each thing is drawn where its camera projects it,
// in its own colour, over the background; lines keep their exact colour; the same scene gives
// the same bytes; a size OSMesa cannot take is refused.
#include "renders/internal/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "base/error.h"
#include "tests/renders/colour_near.h"

namespace faultbench::renders {

using internal::Camera;
using internal::chase_camera;
using internal::Colour;
using internal::Image;
using internal::Lines;
using internal::OffscreenRenderer;
using internal::pixel_of;
using internal::Scene;
using internal::Solid;
using internal::top_down_camera;

namespace {

using test_colours::kLitTolerance, test_colours::near;

constexpr Colour kBackground{10, 20, 30}, kFloor{200, 200, 200}, kRed{220, 30, 30},
    kLine{0, 200, 0};

::testing::AssertionResult colour_is(const Image& image, const Eigen::Vector2d& px,
                                     const Colour& want, int tolerance) {
  const int column = static_cast<int>(px.x()), row = static_cast<int>(px.y());
  if (column < 0 || column >= image.width || row < 0 || row >= image.height) {
    return ::testing::AssertionFailure() << "pixel " << column << "," << row << " is outside";
  }
  const Colour got = image.at(column, row);
  if (near(got, want, tolerance)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pixel " << column << "," << row << " is " << int(got.r) << "," << int(got.g) << ","
         << int(got.b) << ", not " << int(want.r) << "," << int(want.g) << "," << int(want.b);
}

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

// A 4 m x 3 m floor, a red box on it at (1, -0.5) and a green line along y = 1.
Scene known_scene() {
  Scene s;
  s.background = kBackground;
  s.solids.push_back({Solid::Kind::kBox, at(0, 0, -0.005), {4.0, 3.0, 0.01}, kFloor});
  s.solids.push_back({Solid::Kind::kBox, at(1.0, -0.5, 0.1, 0.3), {0.4, 0.3, 0.2}, kRed});
  s.lines.push_back({Lines::Kind::kStrip, {{-1.5, 1.0, 0.01}, {1.5, 1.0, 0.01}}, kLine, 3.0f});
  return s;
}

TEST(OffscreenRenderer, TopDownDrawsEachThingWhereTheCameraProjectsIt) {
  OffscreenRenderer renderer(640, 360);
  const Camera camera = top_down_camera(-3, 3, -2, 2, 640, 360);
  const Image image = renderer.render(known_scene(), camera);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 360);
  EXPECT_TRUE(colour_is(image, pixel_of(camera, {1.0, -0.5, 0.2}), kRed, kLitTolerance));
  EXPECT_TRUE(colour_is(image, pixel_of(camera, {-1.0, -0.5, 0.0}), kFloor, kLitTolerance));
  EXPECT_TRUE(colour_is(image, pixel_of(camera, {0.0, 1.0, 0.01}), kLine, 0));
  // Beyond the floor: the background, exactly.
  EXPECT_TRUE(colour_is(image, pixel_of(camera, {2.5, 0.0, 0.0}), kBackground, 0));
  EXPECT_TRUE(colour_is(image, {1, 1}, kBackground, 0));
  // World +x is to the right and +y up the image.
  EXPECT_GT(pixel_of(camera, {1, 0, 0}).x(), pixel_of(camera, {0, 0, 0}).x());
  EXPECT_LT(pixel_of(camera, {0, 1, 0}).y(), pixel_of(camera, {0, 0, 0}).y());
}

TEST(OffscreenRenderer, TheTopDownCameraFitsTheWholeRectangle) {
  const Camera camera = top_down_camera(-3, 3, -2, 2, 640, 360);
  // 6 m x 4 m in a 16:9 image: the height is the limit, the rectangle's top and bottom touch.
  EXPECT_NEAR(pixel_of(camera, {0, 2, 0}).y(), 0.0, 1e-9);
  EXPECT_NEAR(pixel_of(camera, {0, -2, 0}).y(), 360.0, 1e-9);
  EXPECT_NEAR(pixel_of(camera, {0, 0, 0}).x(), 320.0, 1e-9);
  EXPECT_GT(pixel_of(camera, {-3, 0, 0}).x(), 0.0);
  EXPECT_LT(pixel_of(camera, {3, 0, 0}).x(), 640.0);
}

TEST(OffscreenRenderer, TheChaseCameraLooksAlongTheRobotsHeading) {
  const Eigen::Isometry3d X_WB = at(1.0, -0.5, 0.1, 0.3);
  const Camera camera = chase_camera(X_WB, 640, 360);
  const Eigen::Vector2d robot = pixel_of(camera, X_WB.translation());
  EXPECT_NEAR(robot.x(), 320.0, 1e-6) << "on the centre line";
  EXPECT_GT(robot.y(), 180.0) << "below the centre: the camera looks past the robot";
  EXPECT_LT(robot.y(), 360.0);
  const Image image = OffscreenRenderer(640, 360).render(known_scene(), camera);
  // The box's top, seen from behind and above, is in front of the camera and lit.
  const Colour c = image.at(static_cast<int>(robot.x()),
                            static_cast<int>(pixel_of(camera, {1.0, -0.5, 0.2}).y()));
  EXPECT_GT(c.r, 150);
  EXPECT_LT(c.g, 80);
}

TEST(OffscreenRenderer, TheSameSceneGivesTheSameBytes) {
  OffscreenRenderer renderer(320, 180);
  const Camera camera = top_down_camera(-3, 3, -2, 2, 320, 180);
  const Image a = renderer.render(known_scene(), camera);
  const Image b = OffscreenRenderer(320, 180).render(known_scene(), camera);
  EXPECT_EQ(a.rgb, b.rgb);
  Scene moved = known_scene();
  moved.solids[1].X_WS = at(-1.0, 0.5, 0.1);
  EXPECT_NE(renderer.render(moved, camera).rgb, a.rgb);
}

TEST(OffscreenRenderer, ASizeOutOfRangeIsRefused) {
  EXPECT_THROW(OffscreenRenderer(0, 100), base::InputError);
  EXPECT_THROW(OffscreenRenderer(100, -1), base::InputError);
  EXPECT_THROW(OffscreenRenderer(100000, 100), base::InputError);
}

}  // namespace
}  // namespace faultbench::renders
