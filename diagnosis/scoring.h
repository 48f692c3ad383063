#pragma once
// Scoring a diagnoser against the ground truth of its runs. The rules, with every figure's
// definition (docs/diagnosis.md#scoring):
// - A diagnoser emits its events tick by tick; a tick is the set of events of one time. A
//   tick's class is its events' non-Normal classes (Normal when none).
// - A class *holds* over consecutive ticks that each carry it; a hold *persists* once it spans
//   at least PersistenceRule::min_ticks ticks and min_hold_s seconds.
// - The *first declaration* is the first persistent non-Normal hold that starts at or after the
//   onset (and not after the fault's end). The run is *isolated* when its class is the injected
//   one: a run first diagnosed wrongly is not isolated, whatever comes later.
// - A fault is detected when a hold of its class that starts at or after the onset (and not
//   after the fault's end) persists; the latency is onset to the hold's first tick. Holds are
//   cut at the onset, so a diagnosis made before it counts from the first tick after it.
// - After the first declaration (after the onset when there is none) to the fault's end: the
//   share of time whose tick class is the injected one, the class changes per minute, and the
//   wrong-class episodes (maximal runs of ticks naming another fault) and lapses (of Normal).
// - A false alarm is an episode (maximal run of ticks with some non-Normal class) before the
//   onset, or anywhere in a fault-free run, in which some class persists: one per episode.
// - The closed loop: each action the in-the-loop diagnoser sent and whether it did its job.
// - Several faults in one run: each is detected on its own by the rule above, from its own
//   onset; the run's onset is the first fault's, and a tick naming a fault active at its time
//   is no wrong class (docs/diagnosis.md#several-faults-in-one-run).

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/stopwatch.h"
#include "diagnosis/diagnosis_event.h"
#include "diagnosis/intervals.h"
#include "diagnosis/telemetry_run.h"

namespace faultbench::diagnosis {

// When a diagnosis counts: held on at least min_ticks consecutive ticks spanning at least
// min_hold_s seconds (first to last tick). Default: three ticks, which filters single-tick
// flickers at any tick rate.
struct PersistenceRule {
  int min_ticks = 3;
  double min_hold_s = 0.0;  // s
};

// One injected fault of a run that acted on the robot.
struct TruthFault {
  std::size_t index = 0;    // its place in the scenario's fault schedule (faults[index])
  std::string fault_class;  // AbNormal<Label>
  // The components a correct isolation of it may name (the Jackal ontology's local names).
  std::vector<std::string> components;
  double onset_s = 0.0;         // s of simulated time
  std::optional<double> end_s;  // s; none: it lasts to the end of the run

  // Whether it is active at t (s): at or after its onset and not after its end, the bounds
  // within which a hold of its class counts as its detection.
  bool active_at(double t) const { return t >= onset_s && (!end_s || t <= *end_s); }
};

// What was injected in one run, from its fault schedule (run.json).
struct GroundTruth {
  std::string case_name;  // the scenario: flatyre_jackal, baseline_jackal, ...
  // The fields below up to run_start_s are those of the first fault to act (the earliest
  // onset): the run's own onset, the only fault of a run of one.
  std::string fault_class;  // AbNormal<Label>; empty for a fault-free run
  // The components a correct isolation may name (the Jackal ontology's local names).
  std::vector<std::string> components;
  double onset_s = 0.0;         // s of simulated time
  std::optional<double> end_s;  // s; none: the fault lasts to the end of the run
  double run_start_s = 0.0;     // s: when nominal driving starts
  double run_end_s = 0.0;       // s: when the run ends
  // Every injected fault that acted, in schedule order. Empty in a truth written with the
  // fields above alone (case_ground_truth of a case name), which then stand for its one fault.
  std::vector<TruthFault> faults;

  bool faulty() const { return !fault_class.empty(); }
  // s of nominal driving: start to onset, or the whole run when fault-free.
  double nominal_s() const;
  // The faults that acted: `faults`, else the one the fields above name; none when fault-free.
  std::vector<TruthFault> acting_faults() const;
  // Sets `faults` to those that acted (in schedule order) and the first-fault fields from the
  // one of them with the earliest onset (the lower index on a tie); fault-free when empty.
  void set_faults(std::vector<TruthFault> acted);
};

// The seven shipped scenarios, fault-free first, and the classes a run may be diagnosed as.
extern const std::vector<std::string> kCaseNames;
extern const std::vector<std::string> kDiagnosedClasses;  // Normal, the five AbNormal*, Other
inline constexpr const char* kOtherClass = "Other";

// The ground truth of a shipped case: its fault class and the components the Jackal ontology's
// fault mode affects (jackal:affects); odometry drift names the configured encoder side
// ("left" or "right"). Unknown cases are fault-free with an empty class.
GroundTruth case_ground_truth(std::string_view case_name, double onset_s,
                              std::optional<double> end_s, double run_start_s, double run_end_s,
                              std::string_view drift_side = "left");
// The ground truth of a recorded run (its run.json): every fault that acted, each with its class
// and components as run.json records them (else its scenario's case's), onset and end, the run
// from 0 s to its duration; fault-free when no fault acted.
GroundTruth case_ground_truth(const RunGroundTruth& recorded);

// What a diagnoser's ticks cost: thread CPU time (the headline) and wall time, per tick.
using TickTime = base::CpuWallSeconds;

// Percentiles of tick times (s), nearest rank.
struct TickTimeStats {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};
// none when there are no ticks.
std::optional<TickTimeStats> tick_time_stats(std::vector<double> seconds);

// What one action sent to the robot did. Achieved: return_to_emergency_waypoint reached the
// waypoint (move_base SUCCEEDED there); stop held the robot at rest to the end of its span;
// change_plan re-planned the goal and the robot then reached a waypoint; slow_down and continue
// were carried out. The span runs to the next action carried out, or to the run's end.
struct ActionOutcome {
  double time = 0.0;   // s, when the diagnoser gave it
  std::string action;  // diagnosis::action_name
  // The diagnosis episode it was sent in: episodes are maximal runs of ticks of one non-Normal
  // class, numbered from 1 in time order; 0 when sent on a Normal tick.
  int episode = 0;
  bool achieved = false;
  std::optional<double> achieved_at;  // s
};

// The closed loop of one run, for the diagnoser whose actions reached the robot.
struct ClosedLoop {
  bool in_the_loop = false;
  std::vector<ActionOutcome> actions;  // every action sent, in order
  // The mission at the run's end: at_emergency_waypoint, stopped (held by a stop), route
  // (following its waypoints) or off_route (driving to a go-to target not reached).
  std::string end_state;
  int actions_after_onset = 0;
  bool return_ordered = false;  // a return_to_emergency_waypoint was sent after the onset
  bool return_reached = false;  // ... and one of them reached the waypoint
};

// The score of one diagnoser on one fault of a run, each fault scored on its own from its own
// onset (docs/diagnosis.md#several-faults-in-one-run).
struct FaultScore {
  std::size_t index = 0;  // the fault's place in the schedule (TruthFault::index)
  std::string fault_class;
  double onset_s = 0.0;  // s
  bool detected = false;
  bool missed = false;               // not detected
  double latency_s = 0.0;            // its onset to the first tick of its class's persistent hold
  double confirmed_latency_s = 0.0;  // its onset to the tick that hold became persistent
  // Detected, and no other fault of the run was detected at an earlier tick (faults detected at
  // the same tick are all named first).
  bool named_first = false;
};

// The score of one diagnoser on one run.
struct RunScore {
  std::string case_name;
  std::string diagnoser;
  bool faulty = false;
  // With several faults: every one detected, and the largest of their latencies (each from its
  // own onset), so that each fault was found within latency_s.
  bool detected = false;
  bool missed = false;               // faulty and not detected
  double latency_s = 0.0;            // onset to the first tick of the persistent hold (if detected)
  double confirmed_latency_s = 0.0;  // onset to the tick the hold became persistent
  // The first declaration's class is the injected one (with several faults: one active then).
  bool isolated = false;
  bool component_right = false;           // isolated, and its first event names a right component
  std::string diagnosed_class = kNormal;  // the first declaration's class (Normal: none)
  std::string diagnosed_component;
  std::optional<double> declared_s;  // s, the first declaration's first tick
  // Faulty runs, from the first declaration (the onset when none) to the fault's end:
  std::optional<double> correct_time_fraction;  // share of the time the tick class is right
  double scored_s = 0.0;                        // s of that window
  int class_changes = 0;                        // changes of the tick class in the window
  // class_changes per minute of the window, when there was a first declaration.
  std::optional<double> class_changes_per_minute;
  int wrong_class_episodes = 0;      // maximal runs of ticks naming a fault not injected
  double wrong_class_s = 0.0;        // s, their total length
  int normal_lapses = 0;             // maximal runs of Normal ticks after the first declaration
  double normal_lapse_s = 0.0;       // s, their total length
  int false_alarms = 0;              // persistent episodes before onset / in a fault-free run
  int spurious_ticks = 0;            // ticks with a non-Normal class before onset / fault-free
  double nominal_s = 0.0;            // s of nominal driving the false alarms are counted over
  ClosedLoop loop;                   // filled by the campaign for the diagnoser in the loop
  std::vector<TickTime> tick_times;  // what the diagnoser spent on each tick
  std::optional<TickTimeStats> tick_cpu, tick_wall;
  // A sweep's run (as the results database stores it): its variant, severity and whether
  // training saw that severity (trained, inside, outside); empty for a scenario as it is.
  std::string variant;
  std::string severity_param;
  std::optional<double> severity;
  std::string coverage;
  // Each fault that acted, in schedule order; empty for a fault-free run.
  std::vector<FaultScore> faults;
};

// Keeps a run's tick times and sets tick_cpu and tick_wall from them.
void set_tick_times(RunScore& score, std::vector<TickTime> tick_times);

// Scores one run. events: the diagnoser's per-tick output in time order (ties: the same tick).
RunScore score_run(const GroundTruth& truth, std::string_view diagnoser,
                   const std::vector<DiagnosisEvent>& events,
                   const std::vector<TickTime>& tick_times, const PersistenceRule& rule = {});

// The closed loop of a run whose actions (episode left 0) came from `events`' diagnoser:
// numbers each action's episode and sums what the actions did after the onset.
ClosedLoop score_closed_loop(const GroundTruth& truth, const std::vector<DiagnosisEvent>& events,
                             std::vector<ActionOutcome> actions, std::string end_state);

// The nearest-rank percentile (0 < p <= 100) of values; 0 when empty.
double percentile(std::vector<double> values, double p);
// The median (the mean of the two middle values of an even count); 0 when empty.
double median(std::vector<double> values);

// The target for a case's median detection latency (docs/performance.md): 1 s for lidar and
// IMU loss, 3 s for the other faults; none for a fault-free or unknown case.
std::optional<double> latency_target_s(std::string_view case_name);

// A group of runs summarised (one diagnoser, all or one case), each figure with its 95 %
// interval (diagnosis/intervals.h). A figure is absent (nullopt) when no run qualifies for it;
// the counts say how many runs stand behind each.
struct Aggregate {
  int runs = 0;
  int faulty_runs = 0;
  int detected = 0;
  int missed = 0;
  int isolated = 0;
  int component_right = 0;
  std::optional<double> detection_rate;  // detected / faulty runs
  std::optional<Interval> detection_interval;
  std::optional<double> latency_median_s, latency_max_s;  // over detected runs
  std::optional<Interval> latency_median_interval;        // bootstrap
  std::optional<double> isolation_accuracy;               // isolated / faulty runs
  std::optional<Interval> isolation_interval;
  // Mean over faulty runs of the correct-time fraction; bootstrap interval.
  std::optional<double> correct_time_mean;
  std::optional<Interval> correct_time_interval;
  int class_change_runs = 0;  // runs with a first declaration
  std::optional<double> class_changes_per_minute_median;
  std::optional<Interval> class_changes_per_minute_interval;  // bootstrap
  int wrong_class_episodes = 0;
  double wrong_class_s = 0.0;
  int normal_lapses = 0;
  double normal_lapse_s = 0.0;
  int false_alarms = 0;
  double nominal_hours = 0.0;
  std::optional<double> false_alarms_per_hour;   // false_alarms / nominal_hours
  std::optional<Interval> false_alarm_interval;  // Garwood, per hour
  // The closed loop, over the runs whose diagnoser was in the loop.
  int loop_runs = 0;
  int actions_after_onset = 0;
  int returns_ordered = 0;  // runs that sent return_to_emergency_waypoint after the onset
  int returns_reached = 0;  // ... and reached the waypoint
  std::optional<double> return_reached_share;
  std::optional<Interval> return_reached_interval;
  std::optional<TickTimeStats> tick_cpu, tick_wall;  // over every tick of the runs
};

Aggregate aggregate(const std::vector<const RunScore*>& runs);

// One fault of a case's runs in which several faults acted, for one diagnoser, each figure with
// its 95 % interval and the counts behind it (docs/diagnosis.md#several-faults-in-one-run).
struct FaultAggregate {
  std::size_t index = 0;  // its place in the scenario's schedule
  std::string fault_class;
  int runs = 0;  // runs of several faults in which this one acted
  int detected = 0;
  int missed = 0;
  int named_first = 0;
  std::optional<double> detection_rate;  // detected / runs, Wilson
  std::optional<Interval> detection_interval;
  std::optional<double> latency_median_s, latency_max_s;  // over its detections
  std::optional<Interval> latency_median_interval;        // bootstrap
  std::optional<double> named_first_share;                // named_first / runs, Wilson
  std::optional<Interval> named_first_interval;
};

// A case's runs in which several faults acted, for one diagnoser.
struct MultiFaultAggregate {
  int runs = 0;
  int all_detected = 0;  // runs in which every fault was detected
  std::optional<double> all_detected_rate;
  std::optional<Interval> all_detected_interval;  // Wilson
  int named_together = 0;              // runs whose first detections of two faults fell on one tick
  int none_detected = 0;               // runs in which no fault was detected
  std::vector<FaultAggregate> faults;  // by schedule index
};

// The runs of `runs` with at least two faults acting, aggregated per fault (by schedule index);
// none when there are no such runs.
std::optional<MultiFaultAggregate> aggregate_multi_fault(const std::vector<const RunScore*>& runs);

// Rows: cases (kCaseNames first, then others in order of appearance); columns:
// kDiagnosedClasses, a class outside them counting as Other. counts[row][column] = runs.
struct ConfusionMatrix {
  std::vector<std::string> cases;
  std::vector<std::string> classes;
  std::vector<std::vector<int>> counts;
  int at(std::string_view case_name, std::string_view diagnosed_class) const;
};

// Per diagnoser: all its runs, each case, the confusion matrix, and each case whose runs had
// several faults at once.
struct DiagnoserScore {
  Aggregate all;
  std::map<std::string, Aggregate> cases;
  ConfusionMatrix confusion;
  std::map<std::string, MultiFaultAggregate> multi_fault;
};

struct CampaignScore {
  std::map<std::string, DiagnoserScore> diagnosers;
  PersistenceRule rule;
};

// Aggregates scored runs; rule is the one they were scored with, recorded with the results.
CampaignScore score_campaign(const std::vector<RunScore>& runs, const PersistenceRule& rule = {});

}  // namespace faultbench::diagnosis
