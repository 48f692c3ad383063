#pragma once
// A line plot described as data (series, vertical markers, labelled axes with units) and drawn
// by PLplot into a PNG or SVG file of a given size: the one place the bench calls PLplot.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace faultbench::renders::internal {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

// One line: x[i], y[i] joined in order; NaN values break the line. Or, with points, a dot at
// each (x[i], y[i]) and no line.
struct Series {
  std::string label;  // its legend entry
  std::vector<double> x, y;
  Colour colour;
  bool dashed = false;
  bool points = false;
  double width = 1.0;  // of the line, in PLplot's units (about a pixel at 90 dpi)
};

// A vertical line across the plot at x, labelled at its top (fault onset, a diagnosis).
struct Marker {
  double x = 0.0;
  std::string label;
  Colour colour;
};

// A span of x shaded behind the series, from x0 to x1 (a diagnosis episode). Spans with one
// label share one legend entry, a box of their colour; none is labelled on the plot itself, so
// many short spans never pile up into unreadable text.
struct Band {
  double x0 = 0.0, x1 = 0.0;
  std::string label;
  Colour colour;  // drawn as given: a light tint keeps the lines over it readable
};

struct PlotSpec {
  std::string title;
  std::string x_label;  // with the unit: "time (s)"
  std::string y_label;
  std::vector<Series> series;
  std::vector<Marker> markers;
  bool equal_axes = false;            // one unit the same length on both axes (a trajectory)
  bool log_x = false, log_y = false;  // logarithmic axes: values <= 0 are left out
  // Named categories along x at 0, 1, 2, ...: their names label the axis instead of numbers.
  std::vector<std::string> x_categories{};
  // A fixed y axis (a share: 0 to 1); none: the data's range, padded.
  std::optional<std::pair<double, double>> y_range{};
  std::vector<Band> bands{};
};

// One row of a timeline strip: spans of time, each filled with its label's colour, and ticks
// at moments in the row (an action sent), each with a short label beside it.
struct TimelineRow {
  std::string name;
  std::vector<Band> spans;
  std::vector<Marker> ticks;
};

// Rows of spans over one time axis, top to bottom, the spans' labels in a legend (one entry a
// label): what each diagnoser said against the ground truth, at a glance.
struct TimelinePlotSpec {
  std::string title;
  std::string x_label;  // "time (s)"
  double x_min = 0.0, x_max = 0.0;
  std::vector<TimelineRow> rows;
};

// A table of counts drawn as coloured cells (a confusion matrix): each cell's shade is its
// share of its row, and its count is written in it.
struct MatrixPlotSpec {
  std::string title;
  std::string row_label, column_label;  // the axes' names: "case", "diagnosed class"
  std::vector<std::string> rows, columns;
  std::vector<std::vector<int>> counts;  // counts[row][column]
  Colour colour{31, 119, 180};           // the shade of a full row
};

enum class PlotFormat { kPng, kSvg };

// The format a file name asks for: ".png" or ".svg"; throws base::InputError for another.
PlotFormat plot_format_of(const std::string& path);

// Draws `spec` into `path` (its format from its extension) at width x height pixels (points for
// SVG), dark lines on white. Throws base::InputError when the spec has no finite point or the
// file cannot be written. PLplot keeps global state: calls are serialised.
void write_plot(const PlotSpec& spec, const std::string& path, int width, int height);

// The same for a timeline; throws base::InputError when it has no row or x_max <= x_min.
void write_timeline_plot(const TimelinePlotSpec& spec, const std::string& path, int width,
                         int height);

// The same for a matrix; throws base::InputError when it is empty or ragged.
void write_matrix_plot(const MatrixPlotSpec& spec, const std::string& path, int width, int height);

}  // namespace faultbench::renders::internal
