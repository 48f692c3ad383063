#include "diagnosis/scoring.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "base/check.h"
#include "base/sim_time.h"
#include "diagnosis/diagnosis_event.h"

namespace faultbench::diagnosis {

const std::vector<std::string> kCaseNames = {"baseline_jackal",       "weightedbaseline_jackal",
                                             "flatyre_jackal",        "imuIntercept_jackal",
                                             "lidarIntercept_jackal", "odomDrift_jackal",
                                             "unseenObstacle_jackal"};

const std::vector<std::string> kDiagnosedClasses = {kNormal,
                                                    "AbNormalFlatyre",
                                                    "AbNormalImuIntercept",
                                                    "AbNormalLidarIntercept",
                                                    "AbNormalOdomDrift",
                                                    "AbNormalUnseenObstacle",
                                                    kOtherClass};

double GroundTruth::nominal_s() const {
  const double end = faulty() ? onset_s : run_end_s;
  return std::max(0.0, end - run_start_s);
}

std::vector<TruthFault> GroundTruth::acting_faults() const {
  if (!faults.empty()) return faults;
  if (!faulty()) return {};
  return {TruthFault{0, fault_class, components, onset_s, end_s}};
}

void GroundTruth::set_faults(std::vector<TruthFault> acted) {
  faults = std::move(acted);
  const auto first =
      std::min_element(faults.begin(), faults.end(), [](const TruthFault& a, const TruthFault& b) {
        return a.onset_s < b.onset_s || (a.onset_s == b.onset_s && a.index < b.index);
      });
  if (first == faults.end()) {
    fault_class.clear();
    components.clear();
    end_s.reset();
    return;
  }
  fault_class = first->fault_class;
  components = first->components;
  onset_s = first->onset_s;
  end_s = first->end_s;
}

std::optional<double> latency_target_s(std::string_view case_name) {
  const GroundTruth truth = case_ground_truth(case_name, 0.0, std::nullopt, 0.0, 1.0);
  if (!truth.faulty()) return std::nullopt;
  const bool lost_sensor =
      truth.fault_class == "AbNormalLidarIntercept" || truth.fault_class == "AbNormalImuIntercept";
  return lost_sensor ? 1.0 : 3.0;
}

GroundTruth case_ground_truth(std::string_view case_name, double onset_s,
                              std::optional<double> end_s, double run_start_s, double run_end_s,
                              std::string_view drift_side) {
  GroundTruth truth;
  truth.case_name = case_name;
  truth.onset_s = onset_s;
  truth.end_s = end_s;
  truth.run_start_s = run_start_s;
  truth.run_end_s = run_end_s;
  // jackal:affects of the fault modes in kb/ontologies/jackal.ttl.
  if (case_name == "flatyre_jackal") {
    truth.fault_class = "AbNormalFlatyre";
    truth.components = {"front_right_wheel", "front_right_tyre"};
  } else if (case_name == "imuIntercept_jackal") {
    truth.fault_class = "AbNormalImuIntercept";
    truth.components = {"imu"};
  } else if (case_name == "lidarIntercept_jackal") {
    truth.fault_class = "AbNormalLidarIntercept";
    truth.components = {"lidar"};
  } else if (case_name == "odomDrift_jackal") {
    truth.fault_class = "AbNormalOdomDrift";
    truth.components = {std::string(drift_side).append("_encoder")};
  } else if (case_name == "unseenObstacle_jackal") {
    truth.fault_class = "AbNormalUnseenObstacle";
    truth.components = {"node_move_base"};
  }
  return truth;
}

GroundTruth case_ground_truth(const RunGroundTruth& recorded) {
  const double run_end_s = base::seconds(recorded.duration_ns);
  std::vector<TruthFault> acted;
  for (std::size_t i = 0; i < recorded.faults.size(); ++i) {
    const GroundTruthFault& fault = recorded.faults[i];
    if (!fault.onset_ns) continue;  // never acted: the run ended first
    std::optional<double> end_s;
    if (fault.end_ns) end_s = base::seconds(*fault.end_ns);
    TruthFault t{i, fault.label, fault.components, base::seconds(*fault.onset_ns), end_s};
    // A run.json that records its fault's class and components says what was injected, whatever
    // the scenario is called; one without them (an older faultbench) falls back to the case's.
    if (fault.components.empty()) {
      const GroundTruth of_case =
          case_ground_truth(recorded.scenario, t.onset_s, end_s, 0.0, run_end_s);
      if (!of_case.faulty()) continue;
      t.fault_class = of_case.fault_class;
      t.components = of_case.components;
    }
    acted.push_back(std::move(t));
  }
  GroundTruth truth = case_ground_truth(recorded.scenario, 0.0, std::nullopt, 0.0, run_end_s);
  truth.set_faults(std::move(acted));
  return truth;
}

namespace {

// One tick: a time and the events the diagnoser emitted at it.
struct Tick {
  double time = 0.0;
  std::vector<const DiagnosisEvent*> events;
  bool abnormal() const {
    return std::any_of(events.begin(), events.end(),
                       [](const DiagnosisEvent* e) { return e->fault_class != kNormal; });
  }
  // Its events' non-Normal classes, sorted, each once.
  std::vector<std::string> classes() const {
    std::vector<std::string> out;
    for (const DiagnosisEvent* e : events) {
      if (e->fault_class != kNormal) out.push_back(e->fault_class);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  // The tick's class: its events' non-Normal classes, sorted and joined by "+", or Normal.
  std::string label() const { return joined(classes()); }

  static std::string joined(const std::vector<std::string>& classes) {
    if (classes.empty()) return kNormal;
    std::string out;
    for (const std::string& c : classes) out.append(out.empty() ? "" : "+").append(c);
    return out;
  }
};

// A class carried on ticks [first, last] without a break, within one range of ticks.
struct Hold {
  std::string fault_class;
  std::string component;  // of the event at the first tick
  std::size_t first = 0, last = 0;
  std::optional<std::size_t> persistent_at;  // the tick at which the rule was met
};

std::vector<Tick> group_ticks(const std::vector<DiagnosisEvent>& events) {
  std::vector<Tick> ticks;
  for (const DiagnosisEvent& event : events) {
    FB_CHECK(ticks.empty() || event.time >= ticks.back().time);
    if (ticks.empty() || event.time != ticks.back().time) ticks.push_back(Tick{event.time, {}});
    ticks.back().events.push_back(&event);
  }
  return ticks;
}

// The holds of every class over ticks [begin, end), in order of their first tick (then of the
// events at that tick).
std::vector<Hold> holds(const std::vector<Tick>& ticks, std::size_t begin, std::size_t end,
                        const PersistenceRule& rule) {
  std::vector<Hold> done;
  std::vector<Hold> open;
  for (std::size_t i = begin; i < end; ++i) {
    std::vector<Hold> still_open;
    for (const DiagnosisEvent* event : ticks[i].events) {
      const auto same = [&](const Hold& h) { return h.fault_class == event->fault_class; };
      if (std::any_of(still_open.begin(), still_open.end(), same)) continue;
      auto it = std::find_if(open.begin(), open.end(), same);
      Hold hold = it != open.end() ? std::move(*it)
                                   : Hold{event->fault_class, event->component, i, i, std::nullopt};
      if (it != open.end()) open.erase(it);
      hold.last = i;
      if (!hold.persistent_at && static_cast<int>(i - hold.first + 1) >= rule.min_ticks &&
          ticks[i].time - ticks[hold.first].time >= rule.min_hold_s) {
        hold.persistent_at = i;
      }
      still_open.push_back(std::move(hold));
    }
    for (Hold& h : open) done.push_back(std::move(h));  // not carried on this tick: ended
    open = std::move(still_open);
  }
  for (Hold& h : open) done.push_back(std::move(h));
  std::stable_sort(done.begin(), done.end(),
                   [](const Hold& a, const Hold& b) { return a.first < b.first; });
  return done;
}

}  // namespace

double percentile(std::vector<double> values, double p) {
  FB_CHECK(p > 0.0 && p <= 100.0);
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::max<std::size_t>(rank, 1) - 1];
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

std::optional<TickTimeStats> tick_time_stats(std::vector<double> seconds) {
  if (seconds.empty()) return std::nullopt;
  std::sort(seconds.begin(), seconds.end());
  return TickTimeStats{percentile(seconds, 50.0), percentile(seconds, 99.0), seconds.back()};
}

namespace {

// The faults of a run as the scorer reads them: every one that acted, the first onset (the
// run's onset) and the end of the last to end (none while one lasts to the run's end).
struct ActingFaults {
  std::vector<TruthFault> faults;
  double onset_s = 0.0;
  std::optional<double> end_s;

  explicit ActingFaults(const GroundTruth& truth) : faults(truth.acting_faults()) {
    if (faults.empty()) return;
    onset_s = faults.front().onset_s;
    end_s = faults.front().end_s;
    for (const TruthFault& f : faults) {
      onset_s = std::min(onset_s, f.onset_s);
      if (end_s && f.end_s) end_s = std::max(*end_s, *f.end_s);
    }
    for (const TruthFault& f : faults)
      if (!f.end_s) end_s.reset();
  }
  bool faulty() const { return !faults.empty(); }
  // The classes of the faults active at t, sorted, each once.
  std::vector<std::string> active_classes(double t) const {
    std::vector<std::string> out;
    for (const TruthFault& f : faults)
      if (f.active_at(t)) out.push_back(f.fault_class);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
};

// The first tick at or after t.
std::size_t first_tick_from(const std::vector<Tick>& ticks, double t) {
  return static_cast<std::size_t>(
      std::lower_bound(ticks.begin(), ticks.end(), t,
                       [](const Tick& tick, double s) { return tick.time < s; }) -
      ticks.begin());
}

// The window after the first declaration (after the onset when none) to the faults' end: the
// share of its time each tick class was right, its changes, its wrong-class episodes and lapses.
// A tick is judged against the faults active at its time: right when it names exactly their
// classes, wrong when it names a class not active then, a lapse when Normal while one is.
void score_window(const ActingFaults& acting, double run_end_s, const std::vector<Tick>& ticks,
                  std::size_t onset_tick, RunScore& score) {
  const double start = score.declared_s.value_or(acting.onset_s);
  const double end = std::max(start, acting.end_s.value_or(run_end_s));
  score.scored_s = end - start;
  if (!(score.scored_s > 0.0)) return;
  double correct_s = 0.0;
  std::string previous;
  bool in_wrong = false, in_lapse = false;
  for (std::size_t i = onset_tick; i < ticks.size() && ticks[i].time < end; ++i) {
    const double next = i + 1 < ticks.size() ? std::min(ticks[i + 1].time, end) : end;
    const double span = next - std::max(ticks[i].time, start);
    if (span <= 0.0) continue;  // before the window opens
    const std::vector<std::string> named = ticks[i].classes();
    const std::vector<std::string> active = acting.active_classes(ticks[i].time);
    const std::string label = Tick::joined(named);
    if (named == active) correct_s += span;
    if (!previous.empty() && label != previous) ++score.class_changes;
    previous = label;
    const bool wrong = std::any_of(named.begin(), named.end(), [&](const std::string& c) {
      return !std::binary_search(active.begin(), active.end(), c);
    });
    const bool lapse = named.empty() && !active.empty() && score.declared_s;
    if (wrong && !in_wrong) ++score.wrong_class_episodes;
    if (lapse && !in_lapse) ++score.normal_lapses;
    if (wrong) score.wrong_class_s += span;
    if (lapse) score.normal_lapse_s += span;
    in_wrong = wrong;
    in_lapse = lapse;
  }
  score.correct_time_fraction = std::clamp(correct_s / score.scored_s, 0.0, 1.0);
  if (score.declared_s)
    score.class_changes_per_minute = score.class_changes / (score.scored_s / 60.0);
}

// One fault scored on its own: the first hold of its class that starts at or after its onset
// (holds cut there) and not after its end, and persists. `first_tick` is that hold's first tick.
FaultScore score_fault(const TruthFault& fault, const std::vector<Tick>& ticks,
                       const PersistenceRule& rule, std::optional<std::size_t>& first_tick) {
  FaultScore out;
  out.index = fault.index;
  out.fault_class = fault.fault_class;
  out.onset_s = fault.onset_s;
  for (const Hold& h : holds(ticks, first_tick_from(ticks, fault.onset_s), ticks.size(), rule)) {
    if (h.fault_class != fault.fault_class || !h.persistent_at) continue;
    if (fault.end_s && ticks[h.first].time > *fault.end_s) break;
    out.detected = true;
    out.latency_s = ticks[h.first].time - fault.onset_s;
    out.confirmed_latency_s = ticks[*h.persistent_at].time - fault.onset_s;
    first_tick = h.first;
    break;
  }
  out.missed = !out.detected;
  return out;
}

}  // namespace

void set_tick_times(RunScore& score, std::vector<TickTime> tick_times) {
  std::vector<double> cpu, wall;
  for (const TickTime& t : tick_times) {
    cpu.push_back(t.cpu);
    wall.push_back(t.wall);
  }
  score.tick_cpu = tick_time_stats(std::move(cpu));
  score.tick_wall = tick_time_stats(std::move(wall));
  score.tick_times = std::move(tick_times);
}

RunScore score_run(const GroundTruth& truth, std::string_view diagnoser,
                   const std::vector<DiagnosisEvent>& events,
                   const std::vector<TickTime>& tick_times, const PersistenceRule& rule) {
  FB_CHECK(rule.min_ticks >= 1);
  const ActingFaults acting(truth);
  RunScore score;
  score.case_name = truth.case_name;
  score.diagnoser = diagnoser;
  score.faulty = acting.faulty();
  score.nominal_s = truth.nominal_s();
  set_tick_times(score, tick_times);

  const std::vector<Tick> ticks = group_ticks(events);
  // Ticks before the (first) onset are nominal; a fault-free run is nominal throughout.
  const std::size_t onset_tick =
      acting.faulty() ? first_tick_from(ticks, acting.onset_s) : ticks.size();

  // False alarms: episodes of non-Normal ticks in the nominal part holding a persistent class.
  const std::vector<Hold> nominal_holds = holds(ticks, 0, onset_tick, rule);
  for (std::size_t i = 0; i < onset_tick;) {
    if (!ticks[i].abnormal()) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < onset_tick && ticks[j].abnormal()) ++j;
    score.spurious_ticks += static_cast<int>(j - i);
    const bool persistent =
        std::any_of(nominal_holds.begin(), nominal_holds.end(), [&](const Hold& h) {
          return h.fault_class != kNormal && h.first >= i && h.first < j && h.persistent_at;
        });
    if (persistent) ++score.false_alarms;
    i = j;
  }

  // After the onset (or over the whole fault-free run): the first declaration, which must not
  // start after every fault has ended.
  const std::size_t from = acting.faulty() ? onset_tick : 0;
  for (const Hold& h : holds(ticks, from, ticks.size(), rule)) {
    if (h.fault_class == kNormal || !h.persistent_at) continue;
    if (acting.faulty() && acting.end_s && ticks[h.first].time > *acting.end_s) continue;
    score.diagnosed_class = h.fault_class;
    score.diagnosed_component = h.component;
    score.declared_s = ticks[h.first].time;
    break;
  }
  if (!acting.faulty()) return score;
  // Isolated: the first declaration names a fault active at its first tick; its component is
  // right when it is one of such a fault's.
  for (const TruthFault& f : acting.faults) {
    if (!score.declared_s || f.fault_class != score.diagnosed_class ||
        !f.active_at(*score.declared_s))
      continue;
    score.isolated = true;
    score.component_right |= std::find(f.components.begin(), f.components.end(),
                                       score.diagnosed_component) != f.components.end();
  }

  // Each fault on its own; the run is detected when every one is, within the largest latency.
  std::vector<std::optional<std::size_t>> first_ticks(acting.faults.size());
  for (std::size_t k = 0; k < acting.faults.size(); ++k)
    score.faults.push_back(score_fault(acting.faults[k], ticks, rule, first_ticks[k]));
  std::optional<std::size_t> earliest;
  score.detected = true;
  for (std::size_t k = 0; k < score.faults.size(); ++k) {
    const FaultScore& f = score.faults[k];
    score.detected = score.detected && f.detected;
    score.latency_s = std::max(score.latency_s, f.latency_s);
    score.confirmed_latency_s = std::max(score.confirmed_latency_s, f.confirmed_latency_s);
    if (first_ticks[k] && (!earliest || *first_ticks[k] < *earliest)) earliest = first_ticks[k];
  }
  for (std::size_t k = 0; k < score.faults.size(); ++k)
    score.faults[k].named_first = first_ticks[k] && first_ticks[k] == earliest;
  if (!score.detected) score.latency_s = score.confirmed_latency_s = 0.0;
  score.missed = !score.detected;
  score_window(acting, truth.run_end_s, ticks, onset_tick, score);
  return score;
}

ClosedLoop score_closed_loop(const GroundTruth& truth, const std::vector<DiagnosisEvent>& events,
                             std::vector<ActionOutcome> actions, std::string end_state) {
  ClosedLoop loop;
  loop.in_the_loop = true;
  loop.end_state = std::move(end_state);
  const std::vector<Tick> ticks = group_ticks(events);
  // Each tick's episode number (0 for Normal).
  std::vector<int> episode(ticks.size(), 0);
  int count = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const std::string label = ticks[i].label();
    if (label == kNormal) continue;
    if (i == 0 || ticks[i - 1].label() != label) ++count;
    episode[i] = count;
  }
  for (ActionOutcome& a : actions) {
    const auto at = std::upper_bound(ticks.begin(), ticks.end(), a.time,
                                     [](double s, const Tick& t) { return s < t.time; });
    a.episode = at == ticks.begin() ? 0 : episode[static_cast<std::size_t>(at - ticks.begin()) - 1];
    if (!truth.faulty() || a.time < truth.onset_s) continue;
    ++loop.actions_after_onset;
    if (a.action == action_name(Action::kReturnToEmergencyWaypoint)) {
      loop.return_ordered = true;
      loop.return_reached |= a.achieved;
    }
  }
  loop.actions = std::move(actions);
  return loop;
}

Aggregate aggregate(const std::vector<const RunScore*>& runs) {
  Aggregate a;
  std::vector<double> latencies, correct, changes, cpu, wall;
  double nominal_s = 0.0;
  for (const RunScore* run : runs) {
    ++a.runs;
    if (run->faulty) ++a.faulty_runs;
    if (run->detected) {
      ++a.detected;
      latencies.push_back(run->latency_s);
    }
    if (run->missed) ++a.missed;
    if (run->isolated) ++a.isolated;
    if (run->component_right) ++a.component_right;
    if (run->faulty && run->correct_time_fraction) correct.push_back(*run->correct_time_fraction);
    if (run->class_changes_per_minute) changes.push_back(*run->class_changes_per_minute);
    a.wrong_class_episodes += run->wrong_class_episodes;
    a.wrong_class_s += run->wrong_class_s;
    a.normal_lapses += run->normal_lapses;
    a.normal_lapse_s += run->normal_lapse_s;
    a.false_alarms += run->false_alarms;
    nominal_s += run->nominal_s;
    if (run->loop.in_the_loop) {
      ++a.loop_runs;
      a.actions_after_onset += run->loop.actions_after_onset;
      if (run->loop.return_ordered) ++a.returns_ordered;
      if (run->loop.return_reached) ++a.returns_reached;
    }
    for (const TickTime& t : run->tick_times) {
      cpu.push_back(t.cpu);
      wall.push_back(t.wall);
    }
  }
  const auto mean = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  const auto median_of = [](const std::vector<double>& v) { return median(v); };
  if (!latencies.empty()) {
    a.latency_median_s = median(latencies);
    a.latency_max_s = *std::max_element(latencies.begin(), latencies.end());
    a.latency_median_interval = bootstrap_interval(latencies, median_of);
  }
  if (a.faulty_runs > 0) {
    a.detection_rate = static_cast<double>(a.detected) / a.faulty_runs;
    a.detection_interval = wilson_interval(a.detected, a.faulty_runs);
    a.isolation_accuracy = static_cast<double>(a.isolated) / a.faulty_runs;
    a.isolation_interval = wilson_interval(a.isolated, a.faulty_runs);
  }
  if (!correct.empty()) {
    a.correct_time_mean = mean(correct);
    a.correct_time_interval = bootstrap_interval(correct, mean);
  }
  a.class_change_runs = static_cast<int>(changes.size());
  if (!changes.empty()) {
    a.class_changes_per_minute_median = median(changes);
    a.class_changes_per_minute_interval = bootstrap_interval(changes, median_of);
  }
  a.nominal_hours = nominal_s / 3600.0;
  if (nominal_s > 0.0) {
    a.false_alarms_per_hour = a.false_alarms / a.nominal_hours;
    a.false_alarm_interval = poisson_rate_interval(a.false_alarms, a.nominal_hours);
  }
  if (a.returns_ordered > 0) {
    a.return_reached_share = static_cast<double>(a.returns_reached) / a.returns_ordered;
    a.return_reached_interval = wilson_interval(a.returns_reached, a.returns_ordered);
  }
  a.tick_cpu = tick_time_stats(std::move(cpu));
  a.tick_wall = tick_time_stats(std::move(wall));
  return a;
}

std::optional<MultiFaultAggregate> aggregate_multi_fault(const std::vector<const RunScore*>& runs) {
  MultiFaultAggregate m;
  std::map<std::size_t, FaultAggregate> by_index;
  std::map<std::size_t, std::vector<double>> latencies;
  for (const RunScore* run : runs) {
    if (run->faults.size() < 2) continue;
    ++m.runs;
    if (run->detected) ++m.all_detected;
    int first = 0, detected = 0;
    for (const FaultScore& f : run->faults) {
      FaultAggregate& a = by_index[f.index];
      a.index = f.index;
      if (a.fault_class.empty()) a.fault_class = f.fault_class;
      ++a.runs;
      if (f.detected) {
        ++a.detected;
        ++detected;
        latencies[f.index].push_back(f.latency_s);
      }
      if (f.missed) ++a.missed;
      if (f.named_first) {
        ++a.named_first;
        ++first;
      }
    }
    if (first > 1) ++m.named_together;
    if (detected == 0) ++m.none_detected;
  }
  if (m.runs == 0) return std::nullopt;
  m.all_detected_rate = static_cast<double>(m.all_detected) / m.runs;
  m.all_detected_interval = wilson_interval(m.all_detected, m.runs);
  const auto median_of = [](const std::vector<double>& v) { return median(v); };
  for (auto& [index, a] : by_index) {
    a.detection_rate = static_cast<double>(a.detected) / a.runs;
    a.detection_interval = wilson_interval(a.detected, a.runs);
    a.named_first_share = static_cast<double>(a.named_first) / a.runs;
    a.named_first_interval = wilson_interval(a.named_first, a.runs);
    const std::vector<double>& l = latencies[index];
    if (!l.empty()) {
      a.latency_median_s = median(l);
      a.latency_max_s = *std::max_element(l.begin(), l.end());
      a.latency_median_interval = bootstrap_interval(l, median_of);
    }
    m.faults.push_back(std::move(a));
  }
  return m;
}

int ConfusionMatrix::at(std::string_view case_name, std::string_view diagnosed_class) const {
  const auto row = std::find(cases.begin(), cases.end(), case_name);
  auto column = std::find(classes.begin(), classes.end(), diagnosed_class);
  if (row == cases.end() || column == classes.end()) return 0;
  return counts[static_cast<std::size_t>(row - cases.begin())]
               [static_cast<std::size_t>(column - classes.begin())];
}

CampaignScore score_campaign(const std::vector<RunScore>& runs, const PersistenceRule& rule) {
  CampaignScore campaign;
  campaign.rule = rule;
  std::map<std::string, std::vector<const RunScore*>> by_diagnoser;
  for (const RunScore& run : runs) by_diagnoser[run.diagnoser].push_back(&run);
  for (const auto& [name, diagnoser_runs] : by_diagnoser) {
    DiagnoserScore& score = campaign.diagnosers[name];
    score.all = aggregate(diagnoser_runs);
    std::map<std::string, std::vector<const RunScore*>> by_case;
    ConfusionMatrix& confusion = score.confusion;
    confusion.cases = kCaseNames;
    confusion.classes = kDiagnosedClasses;
    for (const RunScore* run : diagnoser_runs) {
      by_case[run->case_name].push_back(run);
      if (std::find(confusion.cases.begin(), confusion.cases.end(), run->case_name) ==
          confusion.cases.end()) {
        confusion.cases.push_back(run->case_name);
      }
    }
    confusion.counts.assign(confusion.cases.size(), std::vector<int>(confusion.classes.size(), 0));
    for (const RunScore* run : diagnoser_runs) {
      const auto row = static_cast<std::size_t>(
          std::find(confusion.cases.begin(), confusion.cases.end(), run->case_name) -
          confusion.cases.begin());
      auto column =
          std::find(confusion.classes.begin(), confusion.classes.end(), run->diagnosed_class);
      if (column == confusion.classes.end()) {
        column = std::find(confusion.classes.begin(), confusion.classes.end(), kOtherClass);
      }
      ++confusion.counts[row][static_cast<std::size_t>(column - confusion.classes.begin())];
    }
    for (const auto& [case_name, case_runs] : by_case) {
      score.cases[case_name] = aggregate(case_runs);
      if (std::optional<MultiFaultAggregate> m = aggregate_multi_fault(case_runs))
        score.multi_fault[case_name] = std::move(*m);
    }
  }
  return campaign;
}

}  // namespace faultbench::diagnosis
