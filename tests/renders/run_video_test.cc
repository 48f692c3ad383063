// A run as a video: the top-down frame every step of simulated time, encoded by ffmpeg when it is
// on the PATH (here a stand-in script that records how it was called), else left as a PNG
// sequence; ffmpeg's failure is reported with its status and the frames are kept.
#include "renders/run_video.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "tests/renders/hand_made_run.h"
#include "tests/renders/png_file.h"

namespace faultbench::renders {
namespace {

namespace fs = std::filesystem;
using test_runs::fresh_dir;
using test_runs::hand_made_run;

// PATH set to one directory for the test's life, restored after.
class PathOf {
 public:
  explicit PathOf(const std::string& dir) : saved_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", dir.c_str(), 1);
  }
  ~PathOf() { ::setenv("PATH", saved_.c_str(), 1); }

 private:
  std::string saved_;
};

// A stand-in ffmpeg: records its arguments and writes its last one (the output), or fails.
std::string fake_ffmpeg(const std::string& name, int status) {
  const fs::path dir = fs::path(fresh_dir(name));
  fs::create_directories(dir);
  std::ofstream(dir / "ffmpeg") << "#!/bin/sh\necho \"$@\" > " << (dir / "args").string()
                                << "\nfor a; do last=$a; done\necho video > \"$last\"\nexit "
                                << status << "\n";
  fs::permissions(dir / "ffmpeg", fs::perms::owner_all);
  return dir.string();
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunVideoOptions small() {
  RunVideoOptions o;
  o.width = 320;
  o.height = 180;
  return o;
}

TEST(RunVideo, WithoutFfmpegTheFramesAreLeftAsAPngSequence) {
  const std::string run = hand_made_run();
  const std::string empty = fresh_dir("no_ffmpeg");
  fs::create_directories(empty);
  const PathOf path(empty);
  const RunVideo v = write_run_video(run, run + "/video", nullptr, small());
  EXPECT_EQ(v.frames, 25u) << "0 to 6 s every 0.25 s";
  EXPECT_TRUE(v.video.empty());
  ASSERT_EQ(v.sequence, run + "/video/sequence");
  for (const char* f : {"frame_00000.png", "frame_00024.png"}) {
    const PngImage png = read_png(v.sequence + "/" + f);
    ASSERT_TRUE(png.ok) << f;
    EXPECT_EQ(png.width, 320);
    EXPECT_EQ(png.height, 180);
  }
  EXPECT_FALSE(fs::exists(v.sequence + "/frame_00025.png"));
}

TEST(RunVideo, FfmpegOnThePathEncodesTheSequenceIntoAnMp4) {
  const std::string run = hand_made_run();
  const std::string bin = fake_ffmpeg("ffmpeg_ok", 0);
  const PathOf path(bin);
  const RunVideo v = write_run_video(run, run + "/video", nullptr, small());
  EXPECT_EQ(v.video, run + "/video/run.mp4");
  EXPECT_EQ(read(v.video), "video\n");
  EXPECT_FALSE(fs::exists(run + "/video/sequence")) << "the frames go once encoded";
  const std::string args = read(fs::path(bin) / "args");
  EXPECT_NE(args.find("-framerate 20 -i " + run + "/video/sequence/frame_%05d.png"),
            std::string::npos)
      << args;
  EXPECT_NE(args.find("-c:v libx264 -preset veryfast -pix_fmt yuv420p"), std::string::npos) << args;
}

TEST(RunVideo, AFailingFfmpegIsReportedAndTheFramesAreKept) {
  const std::string run = hand_made_run();
  const PathOf path(fake_ffmpeg("ffmpeg_fails", 3));
  try {
    write_run_video(run, run + "/video", nullptr, small());
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("failed with status 3"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(run + "/video/sequence/frame_00000.png"));
}

}  // namespace
}  // namespace faultbench::renders
