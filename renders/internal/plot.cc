#include "renders/internal/plot.h"

#include <plplot.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>

#include "base/error.h"
#include "base/file_bytes.h"

namespace faultbench::renders::internal {

namespace {

// Colour map 0 entries: the background, the axes and text, then one per series and marker.
constexpr PLINT kBackground = 0, kInk = 1, kFirstFree = 2;

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  bool empty() const { return low > high; }
  // Grown by 5 % on each side (a flat series gets +-1), so no line sits on the frame.
  Range padded() const {
    const double span = high - low;
    const double pad = span > 0 ? 0.05 * span : 1.0;
    return {low - pad, high + pad};
  }
};

constexpr const char* kDot = "\u25cf";  // a filled circle, the glyph of a points series
constexpr PLFLT kDotScale = 0.6;        // its size against the text's

// A value where the axis draws it: its logarithm on a log axis (NaN, left out, when <= 0).
double on_axis(double v, bool log) {
  if (!log) return v;
  return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
}

Series on_axes(Series s, bool log_x, bool log_y) {
  for (double& v : s.x) v = on_axis(v, log_x);
  for (double& v : s.y) v = on_axis(v, log_y);
  return s;
}

// Draws one series: its finite points as dots, or the runs of them as lines.
void draw_series(const Series& s) {
  if (s.points) {
    std::vector<PLFLT> x, y;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x.push_back(s.x[i]);
        y.push_back(s.y[i]);
      }
    }
    plschr(0.0, kDotScale);
    if (!x.empty()) plstring(static_cast<PLINT>(x.size()), x.data(), y.data(), kDot);
    plschr(0.0, 1.0);
    return;
  }
  std::vector<PLFLT> x, y;
  auto flush = [&] {
    if (x.size() >= 2) plline(static_cast<PLINT>(x.size()), x.data(), y.data());
    if (x.size() == 1) plstring(1, x.data(), y.data(), "#(210)");  // a lone point: a dot
    x.clear();
    y.clear();
  };
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    x.push_back(s.x[i]);
    y.push_back(s.y[i]);
  }
  flush();
}

// A legend entry: a line (a series), a dot (a points series) or a box (a band's label).
struct LegendEntry {
  PLINT opt = PL_LEGEND_LINE;
  PLINT colour = kInk;
  PLINT style = 1;
  PLFLT width = 1.0;
  const char* text = "";
};

// The legend, outside the plot on its right, where it hides no line.
void draw_legend(const std::vector<LegendEntry>& entries) {
  const auto n = static_cast<PLINT>(entries.size());
  if (n == 0) return;
  std::vector<PLINT> opt(n), colours(n), styles(n), symbol_numbers(n, 1), patterns(n, 0);
  std::vector<PLFLT> widths(n), symbol_scales(n, kDotScale), box_scales(n, 0.8), box_widths(n, 1.0);
  std::vector<const char*> texts(n), symbols(n, kDot);
  for (PLINT k = 0; k < n; ++k) {
    const LegendEntry& e = entries[static_cast<std::size_t>(k)];
    opt[k] = e.opt;
    colours[k] = e.colour;
    styles[k] = e.style;
    widths[k] = e.width;
    texts[k] = e.text;
  }
  std::vector<PLINT> text_colours(n, kInk);
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.06, kBackground, kInk, 1, 0, 0, n,
           opt.data(), 1.0, 0.8, 2.0, 0.0, text_colours.data(), texts.data(), colours.data(),
           patterns.data(), box_scales.data(), box_widths.data(), colours.data(), styles.data(),
           widths.data(), colours.data(), symbol_scales.data(), symbol_numbers.data(),
           symbols.data());
}

// One colour map entry per distinct band label, from `first` on, in the order they appear.
class BandColours {
 public:
  BandColours(const std::vector<Band>& bands, PLINT first) {
    for (const Band& b : bands) {
      if (index_.try_emplace(b.label, first + static_cast<PLINT>(labels_.size())).second)
        labels_.push_back(&b);
    }
  }
  std::size_t size() const { return labels_.size(); }
  PLINT of(const std::string& label) const { return index_.at(label); }
  void set_colours() const {
    for (const Band* b : labels_) plscol0(of(b->label), b->colour.r, b->colour.g, b->colour.b);
  }
  void add_legend(std::vector<LegendEntry>& entries) const {
    for (const Band* b : labels_)
      entries.push_back({PL_LEGEND_COLOR_BOX, of(b->label), 1, 1.0, b->label.c_str()});
  }

 private:
  std::map<std::string, PLINT> index_;
  std::vector<const Band*> labels_;  // the first band of each label
};

// Where the plot ends on the right so that a legend of labels this long fits beside it.
PLFLT plot_right_edge(std::size_t longest_label) {
  return 0.76 - 0.013 * static_cast<double>(std::max<std::size_t>(longest_label, 16) - 16);
}

void fill_rectangle(double x0, double x1, double y0, double y1) {
  PLFLT xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
  plfill(4, xs, ys);
}

// Cairo numbers its surfaces across the process ("surface72"), so the same plot would not give
// the same SVG bytes after other plots; each file's surfaces are numbered from 1 instead.
void number_svg_surfaces_from_one(const std::string& path) {
  std::string text = base::read_file_bytes(path);
  std::map<std::string, std::string> renamed;
  std::string out;
  out.reserve(text.size());
  const std::string key = "surface";
  std::size_t at = 0;
  for (std::size_t hit = text.find(key); hit != std::string::npos; hit = text.find(key, at)) {
    std::size_t end = hit + key.size();
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    out.append(text, at, hit - at);
    const std::string name = text.substr(hit, end - hit);
    if (end == hit + key.size()) {
      out += name;
    } else {
      auto [it, fresh] = renamed.try_emplace(name, "");
      if (fresh) it->second = key + std::to_string(renamed.size());
      out += it->second;
    }
    at = end;
  }
  out.append(text, at, std::string::npos);
  base::write_file_bytes(path, out);
}

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

// A new PLplot stream writing `path`, with `colours` entries in colour map 0 (PLplot's 16 at
// least); the caller holds plplot_mutex.
void open_stream(PlotFormat format, const std::string& path, int width, int height,
                 PLINT colours = 16) {
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(format == PlotFormat::kPng ? "pngcairo" : "svgcairo");
  plsfnam(path.c_str());
  plspage(90, 90, width, height, 0, 0);
  plscmap0n(std::max<PLINT>(colours, 16));
  // PLplot's default is white on black; reports want ink on paper.
  plscol0(kBackground, 255, 255, 255);
  plscol0(kInk, 0, 0, 0);
}

void close_stream(PlotFormat format, const std::string& path) {
  plend1();
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 || ec) {
    throw base::InputError(path + ": PLplot could not write the plot");
  }
  if (format == PlotFormat::kSvg) number_svg_surfaces_from_one(path);
}

}  // namespace

PlotFormat plot_format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png") return PlotFormat::kPng;
  if (ext == ".svg") return PlotFormat::kSvg;
  throw base::InputError(path + ": a plot is written as .png or .svg");
}

void write_plot(const PlotSpec& given, const std::string& path, int width, int height) {
  const PlotFormat format = plot_format_of(path);
  PlotSpec spec = given;
  for (Series& s : spec.series) s = on_axes(std::move(s), spec.log_x, spec.log_y);
  for (Marker& m : spec.markers) m.x = on_axis(m.x, spec.log_x);
  Range x, y;
  for (const Series& s : spec.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x.add(s.x[i]);
        y.add(s.y[i]);
      }
    }
  }
  if (x.empty() || y.empty()) throw base::InputError(path + ": '" + spec.title + "' has no point");
  for (const Marker& m : spec.markers) x.add(m.x);
  const auto categories = static_cast<double>(spec.x_categories.size());
  const Range px = categories > 0 ? Range{-0.5, categories - 0.5} : x.padded();
  const Range py = spec.y_range ? Range{spec.y_range->first, spec.y_range->second} : y.padded();

  for (Band& b : spec.bands) {
    b.x0 = on_axis(b.x0, spec.log_x);
    b.x1 = on_axis(b.x1, spec.log_x);
  }
  const PLINT first_marker = kFirstFree + static_cast<PLINT>(spec.series.size());
  const BandColours band_colours(spec.bands,
                                 first_marker + static_cast<PLINT>(spec.markers.size()));

  std::lock_guard<std::mutex> lock(plplot_mutex());
  // One colour per series, per marker and per band label: a run's plot may have more than 14.
  open_stream(format, path, width, height,
              kFirstFree + static_cast<PLINT>(spec.series.size() + spec.markers.size() +
                                              band_colours.size()));
  PLINT next = kFirstFree;
  for (const Series& s : spec.series) plscol0(next++, s.colour.r, s.colour.g, s.colour.b);
  for (const Marker& m : spec.markers) plscol0(next++, m.colour.r, m.colour.g, m.colour.b);
  band_colours.set_colours();
  plinit();
  pladv(0);
  // The plot on the left three quarters, the legend to its right where it hides no line.
  // A long legend entry takes room from the plot; category names on two lines from below it.
  std::size_t longest_label = 0;
  for (const Series& s : spec.series) longest_label = std::max(longest_label, s.label.size());
  for (const Band& b : spec.bands) longest_label = std::max(longest_label, b.label.size());
  constexpr PLFLT kLeft = 0.09, kTop = 0.9;
  const PLFLT right = plot_right_edge(longest_label);
  const PLFLT bottom = categories > 0 ? 0.17 : 0.12;
  if (spec.equal_axes) {
    plvpas(kLeft, right, bottom, kTop, (py.high - py.low) / (px.high - px.low));
  } else {
    plvpor(kLeft, right, bottom, kTop);
  }
  plwind(px.low, px.high, py.low, py.high);
  // The bands first, under the axes and lines, each clipped to the plot.
  for (const Band& b : spec.bands) {
    const double x0 = std::max(b.x0, px.low), x1 = std::min(b.x1, px.high);
    if (!(x1 > x0)) continue;
    plcol0(band_colours.of(b.label));
    fill_rectangle(x0, x1, py.low, py.high);
  }
  plcol0(kInk);
  const char* x_box = categories > 0 ? "bc" : spec.log_x ? "bcnstl" : "bcnst";
  plbox(x_box, 0, 0, spec.log_y ? "bcnstvl" : "bcnstv", 0, 0);
  for (std::size_t i = 0; i < spec.x_categories.size(); ++i) {
    // Staggered on two lines when there are many, so that neighbours do not run together.
    const double at = (static_cast<double>(i) - px.low) / (px.high - px.low);
    const bool lower = spec.x_categories.size() > 4 && i % 2 == 1;
    plmtex("b", lower ? 2.9 : 1.5, at, 0.5, spec.x_categories[i].c_str());
  }
  if (categories > 0) {
    pllab("", spec.y_label.c_str(), spec.title.c_str());
    plmtex("b", 4.4, 0.5, 0.5, spec.x_label.c_str());
  } else {
    pllab(spec.x_label.c_str(), spec.y_label.c_str(), spec.title.c_str());
  }
  bool label_at_top = false;
  plschr(0.0, 0.75);  // marker labels smaller than the axes', so two side by side fit
  for (std::size_t i = 0; i < spec.markers.size(); ++i) {
    const Marker& m = spec.markers[i];
    plcol0(first_marker + static_cast<PLINT>(i));
    pllsty(3);
    const PLFLT mx[2] = {m.x, m.x}, my[2] = {py.low, py.high};
    plline(2, mx, my);
    pllsty(1);
    // The label runs along its line, just right of it: down from the top, or, when the marker
    // before is close enough for the two to overlap, up from the bottom.
    const double width = px.high - px.low, height = py.high - py.low;
    const bool close = i > 0 && std::fabs(m.x - spec.markers[i - 1].x) < 0.05 * width;
    label_at_top = close ? !label_at_top : true;
    const double lx = m.x + 0.005 * width;
    if (label_at_top) {
      plptex(lx, py.high - 0.02 * height, 0.0, -1.0, 0.0, m.label.c_str());
    } else {
      plptex(lx, py.low + 0.02 * height, 0.0, 1.0, 0.0, m.label.c_str());
    }
  }
  plschr(0.0, 1.0);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const Series& s = spec.series[i];
    const PLINT colour = kFirstFree + static_cast<PLINT>(i);
    plcol0(colour);
    pllsty(s.dashed ? 2 : 1);
    plwidth(s.width);
    draw_series(s);
    // An unlabelled series (a band's edge) has no entry.
    if (!s.label.empty()) {
      legend.push_back({s.points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE, colour, s.dashed ? 2 : 1,
                        s.width, s.label.c_str()});
    }
  }
  pllsty(1);
  plwidth(1.0);
  band_colours.add_legend(legend);
  draw_legend(legend);
  close_stream(format, path);
}

void write_timeline_plot(const TimelinePlotSpec& spec, const std::string& path, int width,
                         int height) {
  const PlotFormat format = plot_format_of(path);
  if (spec.rows.empty() || !(spec.x_max > spec.x_min)) {
    throw base::InputError(path + ": '" + spec.title + "' has no row or no time span");
  }
  std::vector<Band> all_spans;
  for (const TimelineRow& row : spec.rows)
    all_spans.insert(all_spans.end(), row.spans.begin(), row.spans.end());
  const BandColours colours(all_spans, kFirstFree);
  const auto rows = static_cast<double>(spec.rows.size());

  std::lock_guard<std::mutex> lock(plplot_mutex());
  open_stream(format, path, width, height, kFirstFree + static_cast<PLINT>(colours.size()));
  colours.set_colours();
  plinit();
  pladv(0);
  // Row names on the left, the legend on the right.
  std::size_t longest_label = 0;
  for (const Band& b : all_spans) longest_label = std::max(longest_label, b.label.size());
  plvpor(0.14, plot_right_edge(longest_label), 0.2, 0.86);
  plwind(spec.x_min, spec.x_max, 0.0, rows);
  for (std::size_t r = 0; r < spec.rows.size(); ++r) {
    const TimelineRow& row = spec.rows[r];
    const double y0 = rows - 1.0 - static_cast<double>(r);  // the first row on top
    for (const Band& b : row.spans) {
      const double x0 = std::max(b.x0, spec.x_min), x1 = std::min(b.x1, spec.x_max);
      if (!(x1 > x0)) continue;
      plcol0(colours.of(b.label));
      fill_rectangle(x0, x1, y0 + 0.15, y0 + 0.85);
    }
    plcol0(kInk);
    plschr(0.0, 0.7);
    for (const Marker& t : row.ticks) {
      const PLFLT tx[2] = {t.x, t.x}, ty[2] = {y0 + 0.05, y0 + 0.95};
      plwidth(2.0);
      plline(2, tx, ty);
      plwidth(1.0);
      plptex(t.x + 0.004 * (spec.x_max - spec.x_min), y0 + 0.75, 1.0, 0.0, 0.0, t.label.c_str());
    }
    plschr(0.0, 0.85);
    plmtex("lv", 0.8, (y0 + 0.5) / rows, 1.0, row.name.c_str());
    plschr(0.0, 1.0);
  }
  plcol0(kInk);
  plbox("bcnst", 0, 0, "bc", 0, 0);
  pllab(spec.x_label.c_str(), "", spec.title.c_str());
  std::vector<LegendEntry> legend;
  colours.add_legend(legend);
  draw_legend(legend);
  close_stream(format, path);
}

void write_matrix_plot(const MatrixPlotSpec& spec, const std::string& path, int width, int height) {
  const PlotFormat format = plot_format_of(path);
  const std::size_t rows = spec.rows.size(), columns = spec.columns.size();
  bool ragged = spec.counts.size() != rows;
  for (const auto& r : spec.counts) ragged = ragged || r.size() != columns;
  if (rows == 0 || columns == 0 || ragged) {
    throw base::InputError(path + ": '" + spec.title + "' is not a rows x columns table");
  }
  std::lock_guard<std::mutex> lock(plplot_mutex());
  open_stream(format, path, width, height);
  plinit();
  pladv(0);
  // Room on the left for the row names, below for the column names.
  plvpor(0.24, 0.95, 0.22, 0.88);
  plwind(0, static_cast<double>(columns), 0, static_cast<double>(rows));
  plschr(0.0, 0.8);
  for (std::size_t r = 0; r < rows; ++r) {
    int total = 0;
    for (int c : spec.counts[r]) total += c;
    // Row 0 at the top, as a table reads.
    const double y0 = static_cast<double>(rows - 1 - r);
    for (std::size_t c = 0; c < columns; ++c) {
      const int count = spec.counts[r][c];
      const double share = total > 0 ? static_cast<double>(count) / total : 0.0;
      auto shade = [share](std::uint8_t full) {
        return static_cast<PLINT>(std::lround(255.0 + (full - 255.0) * share));
      };
      plscol0(kFirstFree, shade(spec.colour.r), shade(spec.colour.g), shade(spec.colour.b));
      plcol0(kFirstFree);
      const double x0 = static_cast<double>(c);
      fill_rectangle(x0, x0 + 1, y0, y0 + 1);
      plcol0(share > 0.6 ? kBackground : kInk);  // white on a dark cell
      plptex(x0 + 0.5, y0 + 0.4, 1.0, 0.0, 0.5, std::to_string(count).c_str());
    }
    plcol0(kInk);
    plmtex("lv", 0.8, (y0 + 0.5) / static_cast<double>(rows), 1.0, spec.rows[r].c_str());
  }
  plcol0(kInk);
  for (std::size_t c = 0; c < columns; ++c) {
    // Staggered on two lines, so that long neighbours do not run into each other.
    const double at = (static_cast<double>(c) + 0.5) / static_cast<double>(columns);
    plmtex("b", c % 2 == 0 ? 1.5 : 2.9, at, 0.5, spec.columns[c].c_str());
  }
  plschr(0.0, 1.0);
  plbox("bc", 1, 0, "bc", 1, 0);
  pllab("", "", spec.title.c_str());
  plmtex("b", 4.8, 0.5, 0.5, spec.column_label.c_str());
  plmtex("t", 0.6, -0.25, 0.0, spec.row_label.c_str());
  close_stream(format, path);
}

}  // namespace faultbench::renders::internal
