#include "scenarios/campaign.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>

#include "base/digest.h"
#include "base/error.h"
#include "base/file_bytes.h"
#include "base/random.h"
#include "diagnosis/results.h"
#include "ml/classifier.h"
#include "robots/config_node.h"
#include "scenarios/internal/sweep_variants.h"
#include "scenarios/internal/training_datasets.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios {

using internal::reference_scenarios;

namespace {

using robots::ConfigNode;

std::vector<std::uint64_t> read_seeds(const ConfigNode& n) {
  std::vector<double> values;
  n.require("seeds", values);
  if (values.empty()) n.fail_at("seeds", "at least one seed is needed");
  std::vector<std::uint64_t> seeds;
  for (double v : values) {
    if (!(v >= 0) || v != std::floor(v) || v > 9.0e15)
      n.fail_at("seeds", "a seed is a non-negative integer");
    const auto seed = static_cast<std::uint64_t>(v);
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
      n.fail_at("seeds", "seed " + std::to_string(seed) + " is listed twice");
    seeds.push_back(seed);
  }
  return seeds;
}

// One onset item: {time: S}, {lap: N} (with waypoint: W), {window: [A, B], draws: N, seed: S},
// which gives N onsets, or {own: true}, the scenario file's own onset for each of its faults.
std::vector<CampaignOnset> read_onset(const ConfigNode& item) {
  if (item.has("own")) {
    bool own = false;
    item.read("own", own);
    if (!own) item.fail_at("own", "only {own: true}: leave it out to give another onset");
    item.finish();
    return {CampaignOnset{}};
  }
  if (item.has("window")) {
    std::vector<double> window;
    item.read("window", window);
    if (window.size() != 2 || !(window[0] >= 0.0) || !(window[1] >= window[0]) ||
        window[1] > 86400.0)
      item.fail_at("window", "a window is [A, B] in s, 0 <= A <= B");
    int draws = 1;
    std::uint64_t seed = 0;
    item.require("draws", draws, 1, 100000);
    item.require("seed", seed);
    item.finish();
    base::Rng rng = base::Rng(seed).child("onset_window");
    std::vector<CampaignOnset> out;
    for (int k = 0; k < draws; ++k) {
      CampaignOnset onset;
      onset.time = std::round(rng.uniform(window[0], window[1]) * 100.0) / 100.0;
      out.push_back(onset);
    }
    return out;
  }
  CampaignOnset onset;
  if (item.has("time")) {
    double t = 0;
    item.read("time", t, 0.0, 86400.0);
    onset.time = t;
  }
  if (item.has("lap")) {
    int lap = 0;
    item.read("lap", lap, 0, 10000);
    onset.lap = lap;
  }
  if (item.has("waypoint")) {
    std::string w;
    item.read("waypoint", w);
    if (!onset.lap)
      item.fail_at("waypoint", "a waypoint onset needs its lap: {lap: N, waypoint: W}");
    onset.waypoint = w;
  }
  if (onset.time.has_value() == onset.lap.has_value())
    item.fail(
        "an onset is exactly one of {time: S}, {lap: N} (with waypoint: W), {window: ...} or "
        "{own: true}");
  item.finish();
  return {onset};
}

std::vector<CampaignOnset> read_onsets(const ConfigNode& list) {
  if (!list.is_sequence())
    list.fail("a list of onsets ({time: S}, {lap: N}, {window: ...}, {own: true})");
  std::vector<CampaignOnset> onsets;
  for (const ConfigNode& item : list.items()) {
    for (const CampaignOnset& o : read_onset(item)) {
      const bool repeated = std::any_of(onsets.begin(), onsets.end(),
                                        [&](const CampaignOnset& x) { return x.key() == o.key(); });
      if (repeated) item.fail("onset " + o.key() + " is listed twice");
      onsets.push_back(o);
    }
  }
  if (onsets.empty()) list.fail("at least one onset is needed");
  return onsets;
}

RunSet read_run_set(const ConfigNode& n, bool evaluation, const std::string& scenario_dir) {
  RunSet set;
  if (evaluation && n.has("closed_loop")) {
    std::string loop;
    n.read("closed_loop", loop);
    if (loop != "first" && loop != "each")
      n.fail_at("closed_loop", "'" + loop + "' is not first or each");
    set.each_diagnoser_steers = loop == "each";
  }
  set.seeds = read_seeds(n);
  if (auto list = n.optional_child("onsets")) set.onsets = read_onsets(*list);
  n.read("seed_per_run", set.seed_per_run);
  if (auto strides = n.optional_child("row_stride")) {
    if (!strides->is_map()) strides->fail("a map of algorithm: stride");
    for (const std::string& algorithm : strides->keys()) {
      int stride = 1;
      strides->read(algorithm, stride, 1, 1000000);
      set.row_stride[algorithm] = stride;
    }
  }
  if (auto sweeps = n.optional_child("sweeps")) {
    if (!sweeps->is_sequence()) sweeps->fail("a list of sweeps");
    std::set<std::string> variant_keys;
    for (const ConfigNode& item : sweeps->items()) {
      Sweep sweep = internal::read_sweep(item, scenario_dir);
      for (const RunVariant& v : sweep.variants) {
        if (!variant_keys.insert(sweep.scenario + " " + v.key()).second)
          item.fail("variant " + v.key() + " of " + sweep.scenario + " is swept twice");
      }
      if (item.has("seeds")) sweep.seeds = read_seeds(item);
      if (auto list = item.optional_child("onsets")) sweep.onsets = read_onsets(*list);
      item.finish();
      set.sweeps.push_back(std::move(sweep));
    }
  }
  n.finish();
  return set;
}

// A waypoint onset must name a waypoint of each scenario it applies to.
void check_onset_places(const ConfigNode& set_node, const RunSet& set,
                        const std::vector<std::string>& scenarios, const std::string& dir) {
  const auto check = [&](const std::string& scenario, const std::vector<CampaignOnset>& onsets) {
    std::optional<ScenarioSpec> spec;
    for (const CampaignOnset& o : onsets) {
      if (!o.waypoint) continue;
      if (!spec) spec = load_scenario(dir + "/" + scenario + ".yaml");
      const auto& route = spec->mission.waypoints;
      if (std::none_of(route.begin(), route.end(),
                       [&](const Waypoint& w) { return w.name == *o.waypoint; }))
        set_node.fail_at("onsets",
                         "waypoint " + *o.waypoint + " is not on the route of " + scenario);
    }
  };
  for (const std::string& s : scenarios) check(s, set.onsets);
  for (const Sweep& s : set.sweeps) check(s.scenario, s.onsets.value_or(set.onsets));
}

}  // namespace

const char* coverage_name(Coverage c) {
  switch (c) {
    case Coverage::kNone:
      return "";
    case Coverage::kTrained:
      return "trained";
    case Coverage::kInside:
      return "inside";
    case Coverage::kOutside:
      return "outside";
  }
  return "";
}

std::string RunVariant::key() const {
  std::string out;
  for (const SweepParam& p : params) {
    if (!out.empty()) out += ',';
    out += p.name;
    out += '=';
    out += p.value;
  }
  return out;
}

std::string CampaignOnset::key() const {
  if (lap && waypoint) return "lap" + std::to_string(*lap) + "@" + *waypoint;
  if (lap) return "lap" + std::to_string(*lap);
  if (time) {
    std::ostringstream s;
    s << 't' << *time;
    return s.str();
  }
  return "default";
}

CampaignSpec load_campaign(const std::string& path) {
  return load_campaign_text(base::read_input_file(path, "campaign file"), path,
                            std::filesystem::path(path).parent_path().string());
}

CampaignSpec load_campaign_text(const std::string& text, const std::string& source_name,
                                const std::string& base_dir) {
  const ConfigNode root = ConfigNode::load_string(text, source_name);
  CampaignSpec c;
  c.source_path = source_name;
  c.source_sha256 = base::sha256_hex(text);
  root.require_file_name("name", c.name);
  std::string dir = ".";
  root.read("scenario_dir", dir);
  c.scenario_dir =
      std::filesystem::absolute(std::filesystem::path(base_dir.empty() ? "." : base_dir) / dir)
          .lexically_normal()
          .string();
  c.scenarios = reference_scenarios();
  root.read("scenarios", c.scenarios);
  if (c.scenarios.empty()) root.fail_at("scenarios", "at least one scenario is needed");
  for (const std::string& s : c.scenarios) {
    std::error_code unreadable;  // a name too long for the file system is no file either
    if (!std::filesystem::exists(c.scenario_dir + "/" + s + ".yaml", unreadable))
      root.fail_at("scenarios", "no scenario file " + c.scenario_dir + "/" + s + ".yaml");
  }
  if (root.has("duration")) {
    double d = 0;
    root.read("duration", d, 1.0, 86400.0);
    c.duration = d;
  }
  c.training = read_run_set(root.child("training"), false, c.scenario_dir);
  c.evaluation = read_run_set(root.child("evaluation"), true, c.scenario_dir);
  // A sweep of a scenario as it is must not run what `scenarios` already runs: the two would
  // share their key in the results database.
  for (const auto& [set_name, set] :
       {std::pair<const char*, const RunSet*>{"training", &c.training},
        std::pair<const char*, const RunSet*>{"evaluation", &c.evaluation}}) {
    for (const Sweep& sweep : set->sweeps) {
      if (sweep.variants.size() != 1 || !sweep.variants[0].params.empty()) continue;
      if (std::find(c.scenarios.begin(), c.scenarios.end(), sweep.scenario) != c.scenarios.end())
        root.child(set_name).fail_at(
            "sweeps", sweep.scenario + " runs as it is among scenarios already; a sweep without " +
                          "grid or sample is for a scenario that is not");
    }
  }
  internal::set_coverage(c.training, c.evaluation, c.scenarios, c.scenario_dir);
  check_onset_places(root.child("training"), c.training, c.scenarios, c.scenario_dir);
  check_onset_places(root.child("evaluation"), c.evaluation, c.scenarios, c.scenario_dir);
  if (!c.evaluation.row_stride.empty())
    root.child("evaluation").fail_at("row_stride", "only training rows are learnt from");
  for (std::uint64_t s : c.evaluation.seeds) {
    if (std::find(c.training.seeds.begin(), c.training.seeds.end(), s) != c.training.seeds.end())
      root.child("evaluation")
          .fail_at("seeds", "seed " + std::to_string(s) +
                                " is also a training seed: evaluation needs held-out seeds");
  }
  if (auto f = root.optional_child("features")) {
    std::vector<std::string> sets;
    f->read("sets", sets);
    if (f->has("sets")) {
      if (sets.empty()) f->fail_at("sets", "at least one feature set is needed");
      c.feature_sets.clear();
      for (const std::string& s : sets) {
        try {
          c.feature_sets.push_back(diagnosis::parse_feature_set(s));
        } catch (const base::InputError& e) {
          f->fail_at("sets", e.what());
        }
      }
    }
    f->read("tick_hz", c.feature_params.tick_hz, 0.1, 1000.0);
    f->read("rate_window_s", c.feature_params.rate_window_s, 0.01, 3600.0);
    f->read("residual_window_s", c.feature_params.residual_window_s, 0.01, 3600.0);
    f->read("route_cell_m", c.feature_params.route.cell_m, 0.01, 10.0);
    f->read("route_heading_sectors", c.feature_params.route.heading_sectors, 1, 360);
    f->read("route_delay_s", c.feature_params.route.delay_s, 0.1, 3600.0);
    f->read("route_records_per_cell", c.feature_params.route.records_per_cell, 1, 1000000);
    f->read("route_min_passes", c.feature_params.route.min_passes, 1, 1000000);
    f->read("route_pass_gap_s", c.feature_params.route.pass_gap_s, 0.01, 3600.0);
    f->read("route_pose_max_age_s", c.feature_params.route_pose_max_age_s, 0.01, 3600.0);
    f->finish();
  }
  c.algorithms = ml::algorithm_names();
  root.read("algorithms", c.algorithms);
  const std::vector<std::string> known = ml::algorithm_names();
  for (const std::string& a : c.algorithms) {
    if (std::find(known.begin(), known.end(), a) == known.end())
      root.fail_at("algorithms", "unknown algorithm '" + a + "' (j48, nb, svm, logistic, mlp)");
  }
  if (std::find(c.algorithms.begin(), c.algorithms.end(), "j48") == c.algorithms.end())
    root.fail_at("algorithms", "j48 is needed: its tree becomes the knowledge tier's rules");
  for (const auto& [algorithm, stride] : c.training.row_stride) {
    if (std::find(c.algorithms.begin(), c.algorithms.end(), algorithm) == c.algorithms.end())
      root.child("training").child("row_stride").fail_at(algorithm, "not one of algorithms");
  }
  if (auto o = root.optional_child("online")) {
    std::string set = diagnosis::feature_set_name(c.online_feature_set);
    o->read("feature_set", set);
    try {
      c.online_feature_set = diagnosis::parse_feature_set(set);
    } catch (const base::InputError& e) {
      o->fail_at("feature_set", e.what());
    }
    o->read("algorithm", c.online_algorithm);
    o->read("envelope_margin", c.envelope_margin, 0.0, 100.0);
    o->finish();
    if (std::find(c.feature_sets.begin(), c.feature_sets.end(), c.online_feature_set) ==
        c.feature_sets.end())
      o->fail_at("feature_set", "the online feature set '" + set + "' is not one of features.sets");
    if (std::find(c.algorithms.begin(), c.algorithms.end(), c.online_algorithm) ==
        c.algorithms.end())
      o->fail_at("algorithm",
                 "the online algorithm '" + c.online_algorithm + "' is not one of algorithms");
  }
  if (auto p = root.optional_child("persistence")) {
    p->read("min_ticks", c.persistence.min_ticks, 1, 1000000);
    p->read("min_hold_s", c.persistence.min_hold_s, 0.0, 86400.0);
    p->finish();
  }
  root.read("jobs", c.jobs, 1, 256);
  root.finish();
  // A derived training seed must not meet an evaluation run's world either.
  for (const CampaignRun& e : campaign_runs(c, c.evaluation))
    for (const CampaignRun& t : campaign_runs(c, c.training))
      if (t.world_seed == e.world_seed && t.scenario == e.scenario)
        root.child("training")
            .fail_at("seed_per_run", "run " + t.scenario + " seed " + std::to_string(t.seed) +
                                         " derives the world seed of an evaluation run");
  return c;
}

std::uint64_t run_world_seed(std::uint64_t seed, const std::string& scenario,
                             std::size_t onset_index) {
  auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  std::uint64_t name_hash = 14695981039346656037ull;  // FNV-1a
  for (unsigned char c : scenario) name_hash = (name_hash ^ c) * 1099511628211ull;
  return mix(mix(mix(seed) ^ name_hash) + onset_index);
}

std::vector<CampaignRun> campaign_runs(const CampaignSpec& campaign, const RunSet& set) {
  std::vector<CampaignRun> runs;
  const auto add = [&](const std::string& scenario, const RunVariant& variant,
                       const std::vector<std::uint64_t>& seeds,
                       const std::vector<CampaignOnset>& onsets) {
    for (std::uint64_t seed : seeds)
      for (std::size_t k = 0; k < onsets.size(); ++k) {
        // Every variant of a sweep drives the same worlds: its curves compare severities on the
        // same missions, not on other noise.
        const std::uint64_t world = set.seed_per_run ? run_world_seed(seed, scenario, k) : seed;
        if (!set.each_diagnoser_steers) {
          runs.push_back({scenario, seed, onsets[k], world, "", variant});
          continue;
        }
        for (const std::string& name : diagnosis::kDiagnoserNames)
          runs.push_back({scenario, seed, onsets[k], world, name, variant});
      }
  };
  for (const std::string& scenario : campaign.scenarios) add(scenario, {}, set.seeds, set.onsets);
  for (const Sweep& sweep : set.sweeps)
    for (const RunVariant& variant : sweep.variants)
      add(sweep.scenario, variant, sweep.seeds.value_or(set.seeds),
          sweep.onsets.value_or(set.onsets));
  return runs;
}

ScenarioSpec campaign_run_spec(const CampaignSpec& campaign, const CampaignRun& run) {
  ScenarioSpec spec =
      internal::load_variant(campaign.scenario_dir + "/" + run.scenario + ".yaml", run.variant);
  spec.world.seed = run.world_seed;
  if (campaign.duration) spec.mission.duration = *campaign.duration;
  if (run.onset.time || run.onset.lap) {
    for (sim::FaultSpec& f : spec.world.faults)
      f.onset = sim::FaultOnset{run.onset.time, run.onset.lap, run.onset.waypoint};
  }
  return spec;
}

}  // namespace faultbench::scenarios
