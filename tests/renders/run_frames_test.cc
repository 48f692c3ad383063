// The renders of a recorded run: the robot is drawn where the ground truth puts it, the walls
// and the floor where the arena has them, the background outside; each moment (onset, first
// diagnosis, end) is written from above and from the chase camera; a URDF that cannot be read
// is named by its key in run.json.
#include "renders/run_frames.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "renders/internal/camera.h"
#include "renders/internal/offscreen_renderer.h"
#include "renders/internal/run_scene.h"
#include "renders/run_record.h"
#include "tests/renders/colour_near.h"
#include "tests/renders/hand_made_run.h"
#include "tests/renders/png_file.h"

namespace faultbench::renders {

namespace palette = internal::palette;

using internal::Camera;
using internal::Colour;
using internal::Image;
using internal::OffscreenRenderer;
using internal::pixel_of;
using internal::plan_bounds;
using internal::PlanBounds;
using internal::run_scene_at;
using internal::top_down_camera;

namespace {

namespace fs = std::filesystem;
using test_colours::kLitTolerance, test_colours::near;
using test_runs::fresh_dir, test_runs::hand_made_run, test_runs::kUrdf, test_runs::truth_xy;

Colour pixel(const Image& image, const Camera& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector2d px = pixel_of(camera, p);
  return image.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
}

TEST(RunFrames, TheTopDownViewPutsTheRobotWhereTheGroundTruthIs) {
  const RunRecord run = read_run_record(hand_made_run());
  ASSERT_EQ(run.truth.size(), 61u);
  const robots::RobotModel robot = robots::RobotModel::from_urdf_file(kUrdf);
  const PlanBounds b = plan_bounds(run);
  const Camera camera = top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, 1280, 720);
  OffscreenRenderer renderer(1280, 720);
  for (const double t : {0.5, 4.5}) {
    SCOPED_TRACE(t);
    const Image image = renderer.render(run_scene_at(run, robot, t), camera);
    // The chassis's top, 0.12 m ahead of its centre (clear of the lidar on it).
    const Eigen::Vector2d here = truth_xy(t);
    EXPECT_TRUE(near(pixel(image, camera, {here.x() + 0.12, here.y(), 0.25}), palette::kChassis,
                     kLitTolerance));
    // Where the robot was not: the floor, then the background outside the walls.
    EXPECT_TRUE(
        near(pixel(image, camera, {here.x(), here.y() + 0.6, 0}), palette::kFloor, kLitTolerance));
    EXPECT_TRUE(near(image.at(2, 2), palette::kBackground, 0));
    // The walls' tops: north and east.
    EXPECT_TRUE(near(pixel(image, camera, {0, 2.05, 0.6}), palette::kWall, kLitTolerance));
    EXPECT_TRUE(near(pixel(image, camera, {2.25, 0, 0.6}), palette::kWall, kLitTolerance));
    EXPECT_TRUE(near(pixel(image, camera, {1.7, 1.5, 0.5}), palette::kCrate, kLitTolerance));
  }
  // The unseen obstacle is drawn once dropped (1 s), and not before.
  const Eigen::Vector3d obstacle_top{0.8, -0.8 + 0.1, 0.1};
  const Image before = renderer.render(run_scene_at(run, robot, 0.5), camera);
  const Image after = renderer.render(run_scene_at(run, robot, 1.5), camera);
  EXPECT_FALSE(near(pixel(before, camera, obstacle_top), palette::kObstacle, kLitTolerance));
  EXPECT_TRUE(near(pixel(after, camera, obstacle_top), palette::kObstacle, kLitTolerance));
}

TEST(RunFrames, ADeflatingTyreIsDrawnAsTheFaultyPartAndShrinks) {
  const RunRecord run = read_run_record(
      hand_made_run(kUrdf, R"({"type": "deflated_tyre", "label": "AbNormalFlatyre", "onset_s": 2.0,
                 "tyre": {"joint": "front_right_wheel", "radius_loss": 0.5,
                          "deflation_time_s": 2.0}})"));
  ASSERT_TRUE(run.faults.at(0).tyre);
  const robots::RobotModel robot = robots::RobotModel::from_urdf_file(kUrdf);
  const PlanBounds b = plan_bounds(run);
  const Camera camera = top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, 1280, 720);
  OffscreenRenderer renderer(1280, 720);
  auto faulty_pixels = [&](double t) {
    const Image image = renderer.render(run_scene_at(run, robot, t), camera);
    std::size_t n = 0;
    for (int row = 0; row < image.height; ++row) {
      for (int column = 0; column < image.width; ++column) {
        // The faulty part's hue at any shade on the curved tyre: red and blue well above green.
        const Colour c = image.at(column, row);
        n += (c.r - c.g > 60 && c.b - c.g > 30) ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_EQ(faulty_pixels(1.5), 0u) << "before the onset the tyre is a wheel like the others";
  const std::size_t deflating = faulty_pixels(2.5), flat = faulty_pixels(5.0);
  EXPECT_GT(deflating, 100u);
  // From above a wheel is its diameter long: half the radius, half the pixels, roughly.
  EXPECT_LT(flat, deflating * 3 / 4);
  EXPECT_GT(flat, deflating / 4);
}

TEST(RunFrames, EachMomentIsWrittenFromAboveAndFromBehind) {
  const std::string dir = hand_made_run();
  const auto moments = write_run_frames(dir, dir + "/frames");
  ASSERT_EQ(moments.size(), 3u);
  EXPECT_EQ(moments[0].name, "onset");
  EXPECT_EQ(moments[0].caption, "onset of unseen_obstacle at 2.00 s");
  EXPECT_EQ(moments[1].name, "first_diagnosis");
  EXPECT_EQ(moments[1].caption, "first diagnosis, AbNormalUnseenObstacle at 3.00 s");
  EXPECT_EQ(moments[2].name, "end");
  EXPECT_DOUBLE_EQ(moments[2].time_s, 6.0);
  for (const RenderedMoment& m : moments) {
    ASSERT_EQ(m.files.size(), 2u);
    EXPECT_EQ(fs::path(m.files[0]).filename(), m.name + "_top.png");
    EXPECT_EQ(fs::path(m.files[1]).filename(), m.name + "_chase.png");
    for (const std::string& f : m.files) {
      const PngImage png = read_png(f);
      ASSERT_TRUE(png.ok) << f;
      EXPECT_EQ(png.width, 1280) << f;
      EXPECT_EQ(png.height, 720) << f;
      EXPECT_GT(png.count(palette::kChassis.r, palette::kChassis.g, palette::kChassis.b, 40), 500u)
          << f << ": the robot";
    }
  }
}

TEST(RunFrames, ASimulatedRunIsDrawnFromItsOwnRecord) {
  const std::string dir = fresh_dir("simulated");
  test_runs::simulate_run(FAULTBENCH_SOURCE_DIR "/scenarios/weightedbaseline_jackal.yaml",
                          dir + "/run", 3, 8.0, 4.0);
  const RunRecord run = read_run_record(dir + "/run");
  EXPECT_EQ(run.waypoints.size(), 4u);
  EXPECT_EQ(run.payloads.size(), 1u) << "the weighted baseline's 5 kg";
  ASSERT_FALSE(run.scans.empty());
  // No robot given: the URDF that run.json names.
  const auto moments = write_run_frames(dir + "/run", dir + "/frames");
  ASSERT_EQ(moments.size(), 1u) << "a fault-free run has its end only";
  const PngImage top = read_png(moments[0].files[0]);
  ASSERT_TRUE(top.ok);
  EXPECT_GT(top.count(palette::kPayload.r, palette::kPayload.g, palette::kPayload.b, 30), 50u)
      << "the payload on the chassis";
  EXPECT_GT(top.count(palette::kLidarRay.r, palette::kLidarRay.g, palette::kLidarRay.b, 0), 500u)
      << "the lidar's rays and hits";
}

TEST(RunFrames, AnUnreadableUrdfIsNamedByItsKey) {
  const std::string dir = hand_made_run("/nonexistent/robot.urdf");
  try {
    write_run_frames(dir, dir + "/frames");
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: key scenario.urdf"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
  }
}

TEST(RunFrames, AMissingKeyOfRunJsonIsNamed) {
  const std::string dir = fresh_dir("bad_key");
  std::ofstream(fs::path(dir) / "run.json")
      << R"({"scenario": {"name": "x", "urdf": "a.urdf"}, "seed": 1, "duration_s": 1,
            "faults": [], "world": {"arena": {"size_x": 4, "size_y": 4, "wall_height": 1,
            "wall_thickness": 0.1, "boxes": [{"x": 1}]}, "waypoints": [], "payloads": []}})";
  try {
    read_run_json(dir);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key world.arena.boxes[0].y: missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace faultbench::renders
