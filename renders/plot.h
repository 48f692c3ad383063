#pragma once
// A line plot described as data (series, vertical markers, labelled axes with units) and drawn
// by PLplot into a PNG or SVG file of a given size: the one place the bench calls PLplot.

#include <cstdint>
#include <string>
#include <vector>

namespace faultbench::renders {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

// One line: x[i], y[i] joined in order; NaN values break the line.
struct Series {
  std::string label;  // its legend entry
  std::vector<double> x, y;
  Colour colour;
  bool dashed = false;
};

// A vertical line across the plot at x, labelled at its top (fault onset, a diagnosis).
struct Marker {
  double x = 0.0;
  std::string label;
  Colour colour;
};

struct PlotSpec {
  std::string title;
  std::string x_label;  // with the unit: "time (s)"
  std::string y_label;
  std::vector<Series> series;
  std::vector<Marker> markers;
  bool equal_axes = false;  // one unit the same length on both axes (a trajectory)
};

enum class PlotFormat { kPng, kSvg };

// The format a file name asks for: ".png" or ".svg"; throws base::InputError for another.
PlotFormat plot_format_of(const std::string& path);

// Draws `spec` into `path` (its format from its extension) at width x height pixels (points for
// SVG), dark lines on white. Throws base::InputError when the spec has no finite point or the
// file cannot be written. PLplot keeps global state: calls are serialised.
void write_plot(const PlotSpec& spec, const std::string& path, int width, int height);

}  // namespace faultbench::renders
