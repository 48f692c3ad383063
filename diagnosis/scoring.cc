#include "diagnosis/scoring.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "base/check.h"
#include "base/sim_time.h"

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
  const GroundTruthFault* fault = nullptr;
  if (!recorded.faults.empty() && recorded.faults[0].onset_ns) fault = &recorded.faults[0];
  std::optional<double> end_s;
  if (fault && fault->end_ns) end_s = base::seconds(*fault->end_ns);
  return case_ground_truth(recorded.scenario, fault ? base::seconds(*fault->onset_ns) : 0.0, end_s,
                           0.0, base::seconds(recorded.duration_ns));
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

RunScore score_run(const GroundTruth& truth, std::string_view diagnoser,
                   const std::vector<DiagnosisEvent>& events,
                   const std::vector<double>& tick_seconds, const PersistenceRule& rule) {
  FB_CHECK(rule.min_ticks >= 1);
  RunScore score;
  score.case_name = truth.case_name;
  score.diagnoser = diagnoser;
  score.faulty = truth.faulty();
  score.nominal_s = truth.nominal_s();
  score.tick_seconds = tick_seconds;
  if (!tick_seconds.empty()) {
    score.tick_seconds_mean = std::accumulate(tick_seconds.begin(), tick_seconds.end(), 0.0) /
                              static_cast<double>(tick_seconds.size());
    score.tick_seconds_p99 = percentile(tick_seconds, 99.0);
  }

  const std::vector<Tick> ticks = group_ticks(events);
  // Ticks before the onset are nominal; a fault-free run is nominal throughout.
  const std::size_t onset_tick =
      truth.faulty() ? static_cast<std::size_t>(
                           std::lower_bound(ticks.begin(), ticks.end(), truth.onset_s,
                                            [](const Tick& t, double s) { return t.time < s; }) -
                           ticks.begin())
                     : ticks.size();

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

  // After the onset (or over the whole fault-free run): detection and the diagnosed class.
  const std::size_t from = truth.faulty() ? onset_tick : 0;
  const std::vector<Hold> after = holds(ticks, from, ticks.size(), rule);
  for (const Hold& h : after) {
    if (h.fault_class == kNormal || !h.persistent_at) continue;
    score.diagnosed_class = h.fault_class;
    score.diagnosed_component = h.component;
    break;
  }
  if (!truth.faulty()) return score;
  for (const Hold& h : after) {
    if (h.fault_class != truth.fault_class || !h.persistent_at) continue;
    if (truth.end_s && ticks[h.first].time > *truth.end_s) break;
    score.detected = true;
    score.latency_s = ticks[h.first].time - truth.onset_s;
    score.confirmed_latency_s = ticks[*h.persistent_at].time - truth.onset_s;
    score.isolated = std::find(truth.components.begin(), truth.components.end(), h.component) !=
                     truth.components.end();
    break;
  }
  score.missed = !score.detected;
  return score;
}

Aggregate aggregate(const std::vector<const RunScore*>& runs) {
  Aggregate a;
  std::vector<double> latencies;
  std::vector<double> ticks;
  int isolated = 0;
  double nominal_s = 0.0;
  double tick_total = 0.0;
  for (const RunScore* run : runs) {
    ++a.runs;
    if (run->faulty) ++a.faulty_runs;
    if (run->detected) {
      ++a.detected;
      latencies.push_back(run->latency_s);
    }
    if (run->missed) ++a.missed;
    if (run->isolated) ++isolated;
    a.false_alarms += run->false_alarms;
    nominal_s += run->nominal_s;
    ticks.insert(ticks.end(), run->tick_seconds.begin(), run->tick_seconds.end());
  }
  if (!latencies.empty()) {
    a.latency_median_s = median(latencies);
    a.latency_max_s = *std::max_element(latencies.begin(), latencies.end());
  }
  if (a.faulty_runs > 0) a.isolation_accuracy = static_cast<double>(isolated) / a.faulty_runs;
  a.nominal_hours = nominal_s / 3600.0;
  if (nominal_s > 0.0) a.false_alarms_per_hour = a.false_alarms / a.nominal_hours;
  if (!ticks.empty()) {
    for (double t : ticks) tick_total += t;
    a.tick_seconds_mean = tick_total / static_cast<double>(ticks.size());
    a.tick_seconds_p99 = percentile(std::move(ticks), 99.0);
  }
  return a;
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
    for (const auto& [case_name, case_runs] : by_case)
      score.cases[case_name] = aggregate(case_runs);
  }
  return campaign;
}

}  // namespace faultbench::diagnosis
