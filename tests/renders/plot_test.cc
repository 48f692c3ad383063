// Plots as files a user opens: a PNG of the size asked for, ink on white with each series in its
// colour, an SVG of that size, the same bytes twice, and clear errors for what cannot be drawn.
#include "renders/internal/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "tests/renders/png_file.h"
#include "tests/scratch.h"

namespace faultbench::renders {

using internal::Colour;
using internal::PlotSpec;
using internal::Series;
using internal::write_plot;

namespace {

namespace fs = std::filesystem;

std::string temp(const std::string& name) {
  return fs::path(test_scratch::scratch_path("plot_" + name)).string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

PlotSpec sine_and_marker() {
  PlotSpec spec{"A sine", "time (s)", "value (1)", {}, {}};
  Series sine{"sine", {}, {}, {200, 30, 30}};
  for (int i = 0; i <= 200; ++i) {
    sine.x.push_back(i * 0.05);
    sine.y.push_back(std::sin(i * 0.05));
  }
  spec.series.push_back(sine);
  spec.markers.push_back({5.0, "onset", {30, 30, 200}});
  return spec;
}

TEST(Plot, APngHasTheSizeAskedForInkOnWhiteAndEachColourDrawn) {
  const std::string path = temp("sine.png");
  write_plot(sine_and_marker(), path, 640, 480);
  const PngImage png = read_png(path);
  ASSERT_TRUE(png.ok) << path;
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 480);
  const std::size_t pixels = 640u * 480u;
  EXPECT_GT(png.count(255, 255, 255), pixels / 2) << "the background is white";
  EXPECT_GT(png.count(0, 0, 0, 60), 500u) << "axes and labels in black";
  EXPECT_GT(png.count(200, 30, 30, 40), 200u) << "the series in its colour";
  EXPECT_GT(png.count(30, 30, 200, 40), 30u) << "the marker (a dashed line) in its colour";
  EXPECT_EQ(png.rgb.at(0), 255u) << "the top-left corner is background";
}

// PLplot's colour map holds 16 colours unless asked for more: a run's timeline plots more
// series and markers than that, and each must still be drawn in its own colour.
TEST(Plot, TwentySeriesAreEachDrawnInTheirColour) {
  PlotSpec spec{"Twenty sines", "time (s)", "value (1)", {}, {}};
  const Colour red{200, 30, 30}, green{30, 160, 30}, blue{30, 30, 200}, grey{128, 128, 128};
  for (int k = 0; k < 20; ++k) {
    char label[8];
    std::snprintf(label, sizeof label, "s%d", k);
    Series s{label, {}, {}, k == 0 ? red : k == 14 ? green : k == 19 ? blue : grey};
    for (int i = 0; i <= 200; ++i) {
      s.x.push_back(i * 0.05);
      s.y.push_back(std::sin(i * 0.05) + 3 * k);
    }
    spec.series.push_back(s);
  }
  const std::string path = temp("twenty.png");
  write_plot(spec, path, 800, 600);
  const PngImage png = read_png(path);
  ASSERT_TRUE(png.ok) << path;
  EXPECT_GT(png.count(red.r, red.g, red.b, 40), 100u) << "the first series";
  EXPECT_GT(png.count(green.r, green.g, green.b, 40), 100u) << "the fifteenth (map entry 16)";
  EXPECT_GT(png.count(blue.r, blue.g, blue.b, 40), 100u) << "the twentieth";
}

// A band shades its span of x only, in its colour, under the series.
TEST(Plot, ABandShadesItsSpanInItsColour) {
  PlotSpec spec = sine_and_marker();
  spec.bands.push_back({2.0, 4.0, "diagnosis: X", {250, 200, 230}});
  const std::string path = temp("band.png");
  write_plot(spec, path, 640, 480);
  const PngImage png = read_png(path);
  ASSERT_TRUE(png.ok);
  // The span is a fifth of the axis (of 0 to 10) across most of the plot's height.
  const std::size_t shaded = png.count(250, 200, 230, 4);
  EXPECT_GT(shaded, 640u * 480u / 30) << "the band";
  EXPECT_LT(shaded, 640u * 480u / 8) << "only its span";
  EXPECT_GT(png.count(200, 30, 30, 40), 200u) << "the series still shows over it";
}

TEST(Plot, ATimelineHasItsSizeAndEachSpansColourAndRefusesNoRows) {
  internal::TimelinePlotSpec spec{"t", "time (s)", 0.0, 10.0, {}};
  spec.rows.push_back({"a", {{0.0, 5.0, "A", {200, 30, 30}}, {5.0, 10.0, "B", {30, 30, 200}}}, {}});
  spec.rows.push_back({"b", {{0.0, 10.0, "B", {30, 30, 200}}}, {{5.0, "stop", {}}}});
  const std::string path = temp("timeline.png");
  internal::write_timeline_plot(spec, path, 800, 240);
  const PngImage png = read_png(path);
  ASSERT_TRUE(png.ok);
  EXPECT_EQ(png.width, 800);
  EXPECT_EQ(png.height, 240);
  EXPECT_GT(png.count(200, 30, 30, 4), 2000u) << "A";
  EXPECT_GT(png.count(30, 30, 200, 4), 2u * png.count(200, 30, 30, 4)) << "B, three times A";
  spec.rows.clear();
  EXPECT_THROW(internal::write_timeline_plot(spec, temp("none.png"), 800, 240), base::InputError);
}

TEST(Plot, AnSvgHasTheSizeAskedFor) {
  const std::string path = temp("sine.svg");
  write_plot(sine_and_marker(), path, 800, 450);
  const std::string svg = bytes_of(path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"800pt\" height=\"450pt\""), std::string::npos) << svg.substr(0, 300);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<path"), std::string::npos) << "something is drawn";
}

// Cairo numbers surfaces across the process: the second SVG must not differ for it.
TEST(Plot, TheSameSpecGivesTheSameBytes) {
  for (const char* ext : {".png", ".svg"}) {
    const std::string a = temp(std::string("a") + ext), b = temp(std::string("b") + ext);
    write_plot(sine_and_marker(), a, 320, 240);
    write_plot(sine_and_marker(), b, 320, 240);
    EXPECT_TRUE(bytes_of(a) == bytes_of(b)) << ext;
  }
}

TEST(Plot, RefusesAnotherFormatAndASpecWithNoPoint) {
  EXPECT_THROW(write_plot(sine_and_marker(), temp("sine.jpg"), 320, 240), base::InputError);
  PlotSpec empty{"Nothing", "x", "y", {}, {}};
  empty.series.push_back({"all NaN", {1.0}, {std::nan("")}, {}});
  try {
    write_plot(empty, temp("empty.png"), 320, 240);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Nothing' has no point"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace faultbench::renders
