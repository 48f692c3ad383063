#include "scenarios/internal/sweep_variants.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <system_error>
#include <variant>

#include "base/error.h"
#include "base/file_bytes.h"
#include "base/random.h"
#include "scenarios/fault_params.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios::internal {

using robots::ConfigNode;

namespace {

// The scenario's text with faults[variant.fault].params[name] set to each value. A value goes in
// as the scalar the grid held, never parsed again as YAML: a quoted '"\4' or '{a: 1}' in a grid
// is one text value for the scenario loader to judge, not an escape error or a map.
std::string patched_text(const std::string& text, const std::string& path,
                         const RunVariant& variant) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw base::InputError(path + ": " + e.what());
  }
  YAML::Node faults = root["faults"];
  if (!faults.IsSequence() || variant.fault >= faults.size())
    throw base::InputError(path + ": has no faults[" + std::to_string(variant.fault) +
                           "] for a sweep to vary");
  YAML::Node fault = faults[variant.fault];
  for (const SweepParam& p : variant.params) {
    // "mass" is params.mass; "intermittent.on" is the fault's own key path.
    std::vector<std::string> path;
    if (p.name.find('.') == std::string::npos) path.push_back("params");
    for (std::size_t at = 0; at <= p.name.size();) {
      const std::size_t dot = std::min(p.name.find('.', at), p.name.size());
      path.push_back(p.name.substr(at, dot - at));
      at = dot + 1;
    }
    YAML::Node node = fault;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      if (!node[path[k]] || !node[path[k]].IsMap()) node[path[k]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[path[k]]);
    }
    node[path.back()] = YAML::Node(p.value);
  }
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

std::optional<double> as_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Every combination of the grid's values, the first key varying slowest.
std::vector<std::vector<SweepParam>> grid_points(const ConfigNode& grid) {
  if (!grid.is_map() || grid.keys().empty()) grid.fail("a map of parameter: [values]");
  std::vector<std::vector<SweepParam>> points{{}};
  for (const std::string& name : grid.keys()) {
    std::vector<std::string> values;
    grid.read(name, values);
    if (values.empty()) grid.fail_at(name, "at least one value is needed");
    for (std::size_t i = 0; i < values.size(); ++i)
      if (std::count(values.begin(), values.end(), values[i]) > 1)
        grid.fail_at(name, "value " + values[i] + " is listed twice");
    std::vector<std::vector<SweepParam>> next;
    for (const auto& point : points)
      for (const std::string& v : values) {
        next.push_back(point);
        next.back().push_back({name, v});
      }
    points = std::move(next);
  }
  return points;
}

// count points, each parameter uniform in its [low, high] from the sample's seed.
std::vector<std::vector<SweepParam>> sample_points(const ConfigNode& sample) {
  int count = 0;
  std::uint64_t seed = 0;
  sample.require("count", count, 1, 100000);
  sample.require("seed", seed);
  const ConfigNode ranges = sample.child("ranges");
  if (!ranges.is_map() || ranges.keys().empty()) ranges.fail("a map of parameter: [low, high]");
  std::vector<std::pair<std::string, std::pair<double, double>>> bounds;
  for (const std::string& name : ranges.keys()) {
    std::vector<double> range;
    ranges.read(name, range);
    if (range.size() != 2 || !(range[0] <= range[1]))
      ranges.fail_at(name, "a range is [low, high] with low <= high");
    bounds.push_back({name, {range[0], range[1]}});
  }
  sample.finish();
  base::Rng rng = base::Rng(seed).child("sweep_sample");
  std::vector<std::vector<SweepParam>> points;
  for (int k = 0; k < count; ++k) {
    std::vector<SweepParam> point;
    point.reserve(bounds.size());
    for (const auto& [name, range] : bounds)
      point.push_back({name, number_text(rng.uniform(range.first, range.second))});
    points.push_back(std::move(point));
  }
  return points;
}

std::string scenario_file(const std::string& dir, const std::string& name) {
  return dir + "/" + name + ".yaml";
}

}  // namespace

Sweep read_sweep(const ConfigNode& item, const std::string& scenario_dir) {
  Sweep sweep;
  item.require("scenario", sweep.scenario);
  const std::string path = scenario_file(scenario_dir, sweep.scenario);
  // The error_code form: a name the file system refuses (too long) is a missing file too.
  std::error_code unreadable;
  if (!std::filesystem::is_regular_file(path, unreadable)) {
    item.fail_at("scenario", "no scenario file " + path);
  }
  int fault = 0;
  item.read("fault", fault, 0, 1000);
  sweep.fault = static_cast<std::size_t>(fault);
  item.read("severity", sweep.severity);
  if (item.has("grid") && item.has("sample"))
    item.fail("give exactly one of grid or sample, or neither for the scenario as it is");
  // Neither: the scenario as its file has it, run in this run set alone (a scenario that is
  // evaluated and never trained on, or the reverse).
  if (!item.has("grid") && !item.has("sample")) {
    if (!sweep.severity.empty())
      item.fail_at("severity", "a severity is drawn over a grid or a sample; give one");
    RunVariant as_it_is;
    as_it_is.fault = sweep.fault;
    sweep.variants.push_back(as_it_is);
    return sweep;
  }
  const std::string source = item.has("grid") ? "grid" : "sample";
  const std::vector<std::vector<SweepParam>> points =
      item.has("grid") ? grid_points(item.child("grid")) : sample_points(item.child("sample"));
  for (const std::vector<SweepParam>& point : points) {
    RunVariant v;
    v.fault = sweep.fault;
    v.params = point;
    v.severity_param = sweep.severity;
    if (!sweep.severity.empty()) {
      const auto at = std::find_if(point.begin(), point.end(),
                                   [&](const SweepParam& p) { return p.name == sweep.severity; });
      if (at == point.end())
        item.fail_at("severity", "'" + sweep.severity + "' is not a parameter of the " + source);
      v.severity = as_number(at->value);
      if (!v.severity)
        item.fail_at("severity", "'" + sweep.severity + "' = " + at->value + " is not a number");
    }
    sweep.variants.push_back(std::move(v));
  }
  // Every variant must load as the scenario loader reads it: its message names the parameter.
  for (const RunVariant& v : sweep.variants) {
    try {
      const ScenarioSpec spec = load_variant(path, v);
      if (spec.world.faults.size() <= sweep.fault)
        item.fail_at("fault",
                     "the scenario has " + std::to_string(spec.world.faults.size()) + " faults");
    } catch (const base::InputError& e) {
      item.fail_at(source, std::string("variant ") + v.key() + ": " + e.what());
    }
  }
  return sweep;
}

ScenarioSpec load_variant(const std::string& path, const RunVariant& variant) {
  if (variant.params.empty()) return load_scenario(path);
  const std::string text = base::read_file_bytes(path);
  return load_scenario_text(patched_text(text, path, variant),
                            path + " (sweep variant " + variant.key() + ")",
                            std::filesystem::path(path).parent_path().string());
}

namespace {

// Whether two parameter values are the same: as numbers when both are, else as text.
bool same_value(const std::string& a, const std::string& b) {
  const auto x = as_number(a), y = as_number(b);
  if (x && y) return std::abs(*x - *y) <= 1e-9 * std::max(1.0, std::abs(*x));
  return a == b;
}

// Every parameter of a variant's fault as text: the scenario file's (defaults included, and its
// intermittent pattern) with the variant's in their place.
std::map<std::string, std::string> full_params(const ScenarioSpec& own, const RunVariant& v) {
  std::map<std::string, std::string> out;
  if (v.fault < own.world.faults.size()) {
    const sim::FaultSpec& f = own.world.faults[v.fault];
    for (const FaultParam& p : fault_params(f)) {
      out[p.name] = std::holds_alternative<double>(p.value) ? number_text(std::get<double>(p.value))
                                                            : std::get<std::string>(p.value);
    }
    if (f.intermittent_on) out["intermittent.on"] = number_text(*f.intermittent_on);
    if (f.intermittent_off) out["intermittent.off"] = number_text(*f.intermittent_off);
  }
  for (const SweepParam& p : v.params) out[p.name] = p.value;
  return out;
}

// Whether training's run of `trained` speaks for `v`: equal in every parameter but the severity.
bool comparable(const std::map<std::string, std::string>& trained,
                const std::map<std::string, std::string>& v, const std::string& severity) {
  if (trained.size() != v.size() || !trained.count(severity)) return false;
  for (const auto& [name, value] : v) {
    if (name == severity) continue;
    const auto it = trained.find(name);
    if (it == trained.end() || !same_value(it->second, value)) return false;
  }
  return true;
}

}  // namespace

void set_coverage(const RunSet& training, RunSet& evaluation,
                  const std::vector<std::string>& scenarios, const std::string& scenario_dir) {
  for (Sweep& s : evaluation.sweeps) {
    const ScenarioSpec own = load_scenario(scenario_file(scenario_dir, s.scenario));
    // What training ran of this scenario's fault: its sweeps' variants, and the file as it is
    // when training runs the scenario.
    std::vector<std::map<std::string, std::string>> ran;
    for (const Sweep& t : training.sweeps)
      if (t.scenario == s.scenario)
        for (const RunVariant& tv : t.variants)
          if (tv.fault == s.fault) ran.push_back(full_params(own, tv));
    if (std::find(scenarios.begin(), scenarios.end(), s.scenario) != scenarios.end()) {
      RunVariant as_it_is;
      as_it_is.fault = s.fault;
      ran.push_back(full_params(own, as_it_is));
    }
    for (RunVariant& v : s.variants) {
      if (!v.severity) continue;  // no severity: nothing to judge
      const std::map<std::string, std::string> mine = full_params(own, v);
      std::vector<double> seen;
      for (const auto& r : ran) {
        if (!comparable(r, mine, v.severity_param)) continue;
        if (const auto x = as_number(r.at(v.severity_param))) seen.push_back(*x);
      }
      if (seen.empty()) {
        v.coverage = Coverage::kOutside;
        continue;
      }
      const auto [low, high] = std::minmax_element(seen.begin(), seen.end());
      const bool exact = std::any_of(seen.begin(), seen.end(), [&](double x) {
        return same_value(number_text(x), number_text(*v.severity));
      });
      v.coverage = exact                                         ? Coverage::kTrained
                   : *v.severity >= *low && *v.severity <= *high ? Coverage::kInside
                                                                 : Coverage::kOutside;
    }
  }
}

}  // namespace faultbench::scenarios::internal
