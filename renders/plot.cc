#include "renders/plot.h"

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

namespace faultbench::renders {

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

// Draws the runs of finite points of one series.
void draw_series(const Series& s) {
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

void draw_legend(const PlotSpec& spec) {
  const auto n = static_cast<PLINT>(spec.series.size());
  if (n == 0) return;
  std::vector<PLINT> opt(n, PL_LEGEND_LINE), colours(n), styles(n);
  std::vector<PLFLT> widths(n, 1.0);
  std::vector<const char*> texts(n);
  for (PLINT i = 0; i < n; ++i) {
    colours[i] = kFirstFree + i;
    styles[i] = spec.series[i].dashed ? 2 : 1;
    texts[i] = spec.series[i].label.c_str();
  }
  std::vector<PLINT> text_colours(n, kInk);
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.06, kBackground, kInk, 1, 0, 0, n,
           opt.data(), 1.0, 0.8, 2.0, 0.0, text_colours.data(), texts.data(), nullptr, nullptr,
           nullptr, nullptr, colours.data(), styles.data(), widths.data(), nullptr, nullptr,
           nullptr, nullptr);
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

}  // namespace

PlotFormat plot_format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png") return PlotFormat::kPng;
  if (ext == ".svg") return PlotFormat::kSvg;
  throw base::InputError(path + ": a plot is written as .png or .svg");
}

void write_plot(const PlotSpec& spec, const std::string& path, int width, int height) {
  const PlotFormat format = plot_format_of(path);
  Range x, y;
  for (const Series& s : spec.series) {
    for (double v : s.x) x.add(v);
    for (double v : s.y) y.add(v);
  }
  if (x.empty() || y.empty()) throw base::InputError(path + ": '" + spec.title + "' has no point");
  for (const Marker& m : spec.markers) x.add(m.x);
  const Range px = x.padded(), py = y.padded();

  std::lock_guard<std::mutex> lock(plplot_mutex());
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(format == PlotFormat::kPng ? "pngcairo" : "svgcairo");
  plsfnam(path.c_str());
  plspage(90, 90, width, height, 0, 0);
  // PLplot's default is white on black; reports want ink on paper.
  plscol0(kBackground, 255, 255, 255);
  plscol0(kInk, 0, 0, 0);
  PLINT next = kFirstFree;
  for (const Series& s : spec.series) plscol0(next++, s.colour.r, s.colour.g, s.colour.b);
  const PLINT first_marker = next;
  for (const Marker& m : spec.markers) plscol0(next++, m.colour.r, m.colour.g, m.colour.b);
  plinit();
  pladv(0);
  // The plot on the left three quarters, the legend to its right where it hides no line.
  constexpr PLFLT kLeft = 0.09, kRight = 0.76, kBottom = 0.12, kTop = 0.9;
  if (spec.equal_axes) {
    plvpas(kLeft, kRight, kBottom, kTop, (py.high - py.low) / (px.high - px.low));
  } else {
    plvpor(kLeft, kRight, kBottom, kTop);
  }
  plwind(px.low, px.high, py.low, py.high);
  plcol0(kInk);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(spec.x_label.c_str(), spec.y_label.c_str(), spec.title.c_str());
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
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    plcol0(kFirstFree + static_cast<PLINT>(i));
    pllsty(spec.series[i].dashed ? 2 : 1);
    draw_series(spec.series[i]);
  }
  pllsty(1);
  draw_legend(spec);
  plend1();
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 || ec) {
    throw base::InputError(path + ": PLplot could not write the plot");
  }
  if (format == PlotFormat::kSvg) number_svg_surfaces_from_one(path);
}

}  // namespace faultbench::renders
