// The online two-tier diagnoser (diagnosis/internal/two_tier_diagnoser.h) on runs of the shipped
// scenarios with the fault after two laps, with a J48 trained on other seeds (the regression
// campaign's, by the ctest fixture scenario.DiagnosisRegressionModel): the right class after the
// onset and Normal before (by majority, not exact ticks), the component, the action and an
// explanation naming real rules; ml_only and kb_only alike; a recorded run replayed from its CSVs
// gives the live run's events; broken telemetry is a symptom, not a crash; an intermittent fault
// is reported intermittent; memory stays flat over a long stream.

#include "diagnosis/internal/two_tier_diagnoser.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/dataset.h"
#include "diagnosis/fault_rules.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/nominal_envelope.h"
#include "diagnosis/telemetry_run.h"
#include "kb/internal/owl_rl_rules.h"
#include "kb/rdf_io.h"
#include "kb/swrl.h"
#include "ml/j48.h"
#include "robots/topics.h"
#include "scenarios/internal/training_datasets.h"
#include "scenarios/scenario_loader.h"
#include "tests/scratch.h"

namespace faultbench::diagnosis {

using internal::diagnoser_mode_name;
using internal::DiagnoserMode;
using internal::parse_diagnoser_mode;
using internal::TwoTierDiagnoser;
using internal::TwoTierOptions;

namespace {

namespace fs = std::filesystem;
namespace topics = robots::topics;

// After lap 2 (about 36.3 s): the route residuals then hold two passes of every place ahead.
constexpr double kOnset = 37.0;              // s
constexpr double kDuration = kOnset + 10.0;  // s
constexpr FeatureSetKind kKind = FeatureSetKind::kExtended;

std::string source(const std::string& relative) {
  return std::string(FAULTBENCH_SOURCE_DIR).append("/").append(relative);
}

scenarios::ScenarioSpec shipped(const std::string& name,
                                const scenarios::internal::DatasetRunOptions& options) {
  return scenarios::internal::with_options(
      scenarios::load_scenario(source("scenarios/" + name + ".yaml")), options);
}

scenarios::internal::DatasetRunOptions run_options(std::uint64_t seed) {
  scenarios::internal::DatasetRunOptions options;
  options.seed = seed;
  options.duration = kDuration;
  options.onset_time = kOnset;
  options.kinds = {kKind};
  return options;
}

// The model: J48 on the training rows of the seven scenarios over four seeds, its rules and the
// rows' nominal envelopes (tree_rules.ttl, envelope_rules.ttl), as the fixture
// scenario.DiagnosisRegressionModel trained it; dir is this process's scratch directory.
struct Model {
  std::string dir;
  ModelBundle bundle;
  std::set<std::string> rule_names;  // every rule the KB knows: SWRL labels and OWL 2 RL names
};

const Model& model() {
  static const Model m = [] {
    Model out;
    out.dir = test_scratch::scratch_path("two_tier");
    fs::remove_all(out.dir);
    fs::create_directories(out.dir);
    if (!fs::exists(fs::path(FAULTBENCH_REGRESSION_MODEL_DIR) / "manifest.json")) {
      ADD_FAILURE() << FAULTBENCH_REGRESSION_MODEL_DIR << " is missing: ctest trains it (the "
                    << "fixture scenario.DiagnosisRegressionModel), or run faultbench train "
                    << "tests/scenarios/regression_campaign.yaml --out "
                    << FAULTBENCH_REGRESSION_MODEL_DIR;
      std::abort();
    }
    out.bundle = load_model_bundle(FAULTBENCH_REGRESSION_MODEL_DIR);
    kb::Store store;
    for (const std::string& f : out.bundle.ontology_files) {
      kb::read_rdf_file(store, kb::Graph::kAsserted, f);
    }
    for (const kb::SwrlRule& r : kb::read_swrl_rules(store, kb::Graph::kAsserted)) {
      out.rule_names.insert(r.label);
    }
    for (const kb::DatalogRule& r : kb::internal::owl_rl_rules(store))
      out.rule_names.insert(r.name);
    return out;
  }();
  return m;
}

// One live run diagnosed by the three modes at once; the telemetry recorded when dir is set.
struct LiveRun {
  std::map<DiagnoserMode, std::vector<DiagnosisEvent>> events;
  std::map<DiagnoserMode, std::vector<robots::TopicMessage>> published;
  std::map<DiagnoserMode, std::vector<double>> seconds;
};

LiveRun diagnose_live(const scenarios::ScenarioSpec& spec, const std::string& dir = "") {
  std::map<DiagnoserMode, std::unique_ptr<TwoTierDiagnoser>> diagnosers;
  for (DiagnoserMode m :
       {DiagnoserMode::kTwoTier, DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly}) {
    diagnosers[m] = std::make_unique<TwoTierDiagnoser>(model().bundle, m);
  }
  LiveRun out;
  scenarios::RunOptions options;
  options.output_dir = dir;
  options.observer = [&](const robots::TopicMessage& msg) {
    for (auto& [m, d] : diagnosers) {
      for (DiagnosisEvent& e : d->on_message(msg)) out.events[m].push_back(std::move(e));
    }
  };
  const scenarios::RunSummary summary = scenarios::run_scenario(spec, options);
  (void)summary;
  for (auto& [m, d] : diagnosers) {
    for (DiagnosisEvent& e : d->advance_to(base::nanoseconds(spec.mission.duration))) {
      out.events[m].push_back(std::move(e));
    }
    out.published[m] = d->take_published();
    out.seconds[m].clear();
    for (const base::CpuWallSeconds& t : d->tick_times()) out.seconds[m].push_back(t.wall);
  }
  return out;
}

// Shares of events before the onset that are Normal and of events from `settle` s after it
// that are `fault_class`; and the first class held on three ticks in a row after the onset (the
// scorer's persistence rule) with the time it began.
struct Shares {
  double normal_before = 0.0, fault_after = 0.0;
  std::string first_persistent = kNormal;
  double first_persistent_time = 0.0;
};
Shares shares(const std::vector<DiagnosisEvent>& events, const std::string& fault_class,
              double settle) {
  std::size_t before = 0, normal = 0, after = 0, right = 0;
  for (const DiagnosisEvent& e : events) {
    if (e.time < kOnset - 1e-9) {
      ++before;
      normal += e.fault_class == kNormal;
    } else if (e.time >= kOnset + settle) {
      ++after;
      right += e.fault_class == fault_class;
    }
  }
  Shares out{before ? double(normal) / double(before) : 0.0,
             after ? double(right) / double(after) : 0.0};
  for (std::size_t i = 0; i + 2 < events.size(); ++i) {
    const std::string& c = events[i].fault_class;
    if (events[i].time < kOnset - 1e-9 || c == kNormal) continue;
    if (events[i + 1].fault_class == c && events[i + 2].fault_class == c) {
      out.first_persistent = c;
      out.first_persistent_time = events[i].time;
      break;
    }
  }
  return out;
}

void expect_explained(const DiagnosisEvent& e) {
  EXPECT_FALSE(e.rules.empty()) << e.time;
  EXPECT_FALSE(e.facts.empty()) << e.time;
  for (const std::string& r : e.rules) {
    EXPECT_TRUE(model().rule_names.count(r)) << r << " is not a rule of the KB";
  }
}

// The tyre deflates over 10 s; the knowledge tier confirms it where a feature leaves its
// nominal envelope (at corners, first a few seconds in) and holds it while the ML tier agrees,
// so two_tier and kb_only say it on part of the ticks only. The run lasts 20 s past the onset.
constexpr double kFlatyreDuration = kOnset + 20.0;  // s
constexpr double kFlatyreSettle = 8.0;              // s
constexpr double kFlatyreBound = 10.0;              // s after the onset, first persistent hold

const LiveRun& flatyre_run() {
  static const LiveRun run = [] {
    const std::string dir = model().dir + "/flatyre_live";
    scenarios::internal::DatasetRunOptions options = run_options(7);
    options.duration = kFlatyreDuration;
    return diagnose_live(shipped("flatyre_jackal", options), dir);
  }();
  return run;
}

TEST(TwoTierDiagnoser, AFlatTyreIsDiagnosedOnItsWheelAfterTheOnsetAndNormalBefore) {
  const LiveRun& run = flatyre_run();
  const auto& events = run.events.at(DiagnoserMode::kTwoTier);
  ASSERT_GE(events.size(), std::size_t(kFlatyreDuration * 10));
  for (std::size_t i = 1; i < events.size(); ++i) {
    ASSERT_NEAR(events[i].time - events[i - 1].time, 0.1, 1e-9) << "one event per tick";
  }
  const Shares s = shares(events, "AbNormalFlatyre", kFlatyreSettle);
  EXPECT_GE(s.normal_before, 0.9);
  EXPECT_EQ(s.first_persistent, "AbNormalFlatyre");
  EXPECT_LT(s.first_persistent_time, kOnset + kFlatyreBound);
  EXPECT_GT(s.fault_after, 0.1);
  bool returned = false;
  std::size_t explained = 0;
  for (const DiagnosisEvent& e : events) {
    EXPECT_EQ(e.diagnoser, "two_tier");
    if (e.fault_class != "AbNormalFlatyre") continue;
    EXPECT_EQ(e.component, "front_right_wheel");
    ASSERT_GE(e.cause_chain.size(), 3u);
    EXPECT_EQ(e.cause_chain[0], "deflated_front_right_tyre");
    EXPECT_EQ(e.cause_chain[1], "front_right_wheel_Degraded");
    EXPECT_EQ(e.cause_chain[2], "right_encoder_Degraded");
    // The ML tier backs the confirmation; later it may flicker, the episode holds.
    if (explained == 0) {
      EXPECT_GT(e.confidence, 0.0);
    }
    EXPECT_GE(e.confidence, 0.0);
    EXPECT_LE(e.confidence, 1.0);
    // The episode's action stands for as long as it does: one order, not one per flicker.
    EXPECT_EQ(e.action, Action::kReturnToEmergencyWaypoint) << e.time;
    returned |= e.action == Action::kReturnToEmergencyWaypoint;
    expect_explained(e);
    ++explained;
  }
  EXPECT_GT(explained, 0u);
  EXPECT_TRUE(returned) << "a confirmed flat tyre sends the robot to the emergency waypoint";
}

TEST(TwoTierDiagnoser, PublishesOneDiagnosticArrayPerTickAndRecordsItsTime) {
  const LiveRun& run = flatyre_run();
  const auto& events = run.events.at(DiagnoserMode::kTwoTier);
  const auto& published = run.published.at(DiagnoserMode::kTwoTier);
  ASSERT_EQ(published.size(), events.size());
  ASSERT_EQ(run.seconds.at(DiagnoserMode::kTwoTier).size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(published[i].topic, topics::kDiagnostics);
    const auto& array = std::get<robots::DiagnosticArray>(published[i].message);
    ASSERT_EQ(array.status.size(), 1u);
    const robots::DiagnosticStatus& s = array.status[0];
    EXPECT_EQ(s.hardware_id, events[i].component);
    EXPECT_EQ(s.level == robots::DiagnosticStatus::kOk, events[i].fault_class == kNormal);
    std::map<std::string, std::string> values;
    for (const auto& kv : s.values) values[kv.key] = kv.value;
    EXPECT_EQ(values["class"], events[i].fault_class);
    EXPECT_EQ(values["action"], std::string(action_name(events[i].action)));
    EXPECT_TRUE(values.count("rules") && values.count("confidence"));
  }
  for (double t : run.seconds.at(DiagnoserMode::kTwoTier)) EXPECT_GT(t, 0.0);
}

TEST(TwoTierDiagnoser, MlOnlyAndKbOnlyDiagnoseTheFlatTyreToo) {
  const LiveRun& run = flatyre_run();
  for (DiagnoserMode m : {DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly}) {
    const auto& events = run.events.at(m);
    ASSERT_EQ(events.size(), run.events.at(DiagnoserMode::kTwoTier).size());
    const Shares s = shares(events, "AbNormalFlatyre", kFlatyreSettle);
    EXPECT_GE(s.normal_before, 0.9) << diagnoser_mode_name(m);
    EXPECT_EQ(s.first_persistent, "AbNormalFlatyre") << diagnoser_mode_name(m);
    EXPECT_LT(s.first_persistent_time, kOnset + kFlatyreBound) << diagnoser_mode_name(m);
    // ml_only says the tyre on most ticks once it has deflated; kb_only, like two_tier, where a
    // symptom starts a confirmation and the tree's class carries it.
    EXPECT_GT(s.fault_after, m == DiagnoserMode::kKbOnly ? 0.1 : 0.5) << diagnoser_mode_name(m);
    for (const DiagnosisEvent& e : events) {
      EXPECT_EQ(e.diagnoser, diagnoser_mode_name(m));
      if (e.fault_class == "AbNormalFlatyre") {
        EXPECT_EQ(e.component, "front_right_wheel");
      }
    }
  }
}

TEST(TwoTierDiagnoser, AnImuLossIsDiagnosedOnTheImu) {
  const LiveRun run = diagnose_live(shipped("imuIntercept_jackal", run_options(8)));
  for (DiagnoserMode m : {DiagnoserMode::kTwoTier, DiagnoserMode::kKbOnly}) {
    const auto& events = run.events.at(m);
    const Shares s = shares(events, "AbNormalImuIntercept", 1.0);
    EXPECT_GE(s.normal_before, 0.9) << diagnoser_mode_name(m);
    EXPECT_GE(s.fault_after, 0.8) << diagnoser_mode_name(m);
    bool symptom = false;
    for (const DiagnosisEvent& e : events) {
      if (e.fault_class != "AbNormalImuIntercept") continue;
      EXPECT_EQ(e.component, "imu");
      expect_explained(e);
      for (const std::string& r : e.rules) symptom |= r == "imu_data_lost";
    }
    EXPECT_TRUE(symptom) << "the KB sees the IMU silent";
  }
}

TEST(TwoTierDiagnoser, ARecordedRunReplayedFromItsCsvsGivesTheLiveEvents) {
  const LiveRun& live = flatyre_run();
  for (DiagnoserMode m : {DiagnoserMode::kTwoTier, DiagnoserMode::kKbOnly}) {
    TwoTierDiagnoser d(model().bundle, m);
    std::vector<DiagnosisEvent> replayed;
    replay_recorded_run(model().dir + "/flatyre_live", feature_topics(kKind),
                        [&](const robots::TopicMessage& msg) {
                          for (DiagnosisEvent& e : d.on_message(msg)) replayed.push_back(e);
                        });
    for (DiagnosisEvent& e : d.advance_to(base::nanoseconds(kFlatyreDuration))) {
      replayed.push_back(e);
    }
    const auto& events = live.events.at(m);
    ASSERT_EQ(replayed.size(), events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      EXPECT_EQ(replayed[i].time, events[i].time);
      EXPECT_EQ(replayed[i].fault_class, events[i].fault_class) << events[i].time;
      EXPECT_EQ(replayed[i].component, events[i].component) << events[i].time;
      EXPECT_EQ(replayed[i].action, events[i].action) << events[i].time;
      EXPECT_EQ(replayed[i].confidence, events[i].confidence) << events[i].time;
      EXPECT_EQ(replayed[i].intermittent, events[i].intermittent) << events[i].time;
      EXPECT_EQ(replayed[i].rules, events[i].rules) << events[i].time;
      EXPECT_EQ(replayed[i].facts, events[i].facts) << events[i].time;
    }
  }
}

// The lidar lost for 1 s, back for 0.5 s, again and again: its symptom goes quiet and returns,
// so the episode is intermittent and the mission continues. The same loss left on, and a tyre
// deflating steadily (its symptom showing at corners only), never are.
TEST(TwoTierDiagnoser, AnIntermittentLidarLossIsReportedIntermittentAndASteadyFaultNever) {
  scenarios::ScenarioSpec spec = shipped("lidarIntercept_jackal", run_options(9));
  ASSERT_EQ(spec.world.faults.size(), 1u);
  spec.world.faults[0].intermittent_on = 1.0;
  spec.world.faults[0].intermittent_off = 0.5;
  const LiveRun run = diagnose_live(spec);
  for (DiagnoserMode m : {DiagnoserMode::kTwoTier, DiagnoserMode::kKbOnly}) {
    std::size_t intermittent = 0, lidar = 0;
    for (const DiagnosisEvent& e : run.events.at(m)) {
      if (e.fault_class != "AbNormalLidarIntercept") continue;
      ++lidar;
      EXPECT_EQ(e.component, "lidar");
      if (!e.intermittent) continue;
      ++intermittent;
      EXPECT_EQ(e.action, Action::kContinue) << e.time;
      EXPECT_GE(e.time, kOnset + 1.0);  // it takes an on, an off and an on phase
    }
    EXPECT_GT(lidar, 10u) << diagnoser_mode_name(m);
    EXPECT_GT(intermittent, 0u) << diagnoser_mode_name(m);
  }
  // The same fault left on is not intermittent.
  const LiveRun steady = diagnose_live(shipped("lidarIntercept_jackal", run_options(9)));
  std::size_t lidar = 0;
  for (const DiagnosisEvent& e : steady.events.at(DiagnoserMode::kTwoTier)) {
    if (e.fault_class != "AbNormalLidarIntercept") continue;
    ++lidar;
    EXPECT_FALSE(e.intermittent) << e.time;
  }
  EXPECT_GT(lidar, 10u);
  std::size_t tyre = 0;
  for (const DiagnosisEvent& e : flatyre_run().events.at(DiagnoserMode::kTwoTier)) {
    if (e.fault_class != "AbNormalFlatyre") continue;
    ++tyre;
    EXPECT_FALSE(e.intermittent) << e.time;
  }
  EXPECT_GT(tyre, 10u);
}

// Synthetic telemetry: drive commands, both odometries and the IMU at 20 Hz, the scan at 10 Hz.
std::vector<robots::TopicMessage> synthetic(std::int64_t from_ms, std::int64_t to_ms) {
  std::vector<robots::TopicMessage> out;
  for (std::int64_t t = from_ms; t < to_ms; t += 50) {
    const double w = 0.1 * std::sin(static_cast<double>(t) * 1e-3);
    const std::int64_t ns = t * 1'000'000;
    robots::Drive d;
    d.drivers = {5.0f, 5.0f + static_cast<float>(w)};
    out.push_back({topics::kCmdDrive, ns, d});
    robots::Odometry o;
    o.header.stamp_ns = ns;
    o.twist.twist.linear.x = 0.5 + w;
    o.twist.twist.angular.z = w;
    out.push_back({topics::kOdometryFiltered, ns, o});
    out.push_back({topics::kWheelOdom, ns, o});
    robots::Imu imu;
    imu.header.stamp_ns = ns;
    imu.angular_velocity.z = w;
    out.push_back({topics::kImu, ns, imu});
    if (t % 100 == 0) {
      robots::LaserScan scan;
      scan.header.stamp_ns = ns;
      scan.range_min = 0.1f;
      scan.range_max = 30.0f;
      scan.ranges = {2.0f, 3.0f, static_cast<float>(4.0 + w)};
      out.push_back({topics::kScan, ns, scan});
    }
  }
  return out;
}

TEST(TwoTierDiagnoser, NanValuesAGapAndLateStampsAreSymptomsNotCrashes) {
  std::vector<robots::TopicMessage> stream = synthetic(0, 3000);
  // NaN readings.
  for (std::size_t i = 0; i < stream.size(); i += 7) {
    if (auto* o = std::get_if<robots::Odometry>(&stream[i].message)) {
      o->twist.twist.linear.x = std::numeric_limits<double>::quiet_NaN();
    }
    if (auto* imu = std::get_if<robots::Imu>(&stream[i].message)) {
      imu->angular_velocity.z = std::numeric_limits<double>::infinity();
    }
  }
  // A late stamp: a message 400 ms older than the ones before it.
  robots::TopicMessage late = stream[20];
  stream.insert(stream.begin() + 60, late);
  // A 5 s gap, then the telemetry resumes.
  for (robots::TopicMessage& m : synthetic(8000, 10000)) stream.push_back(std::move(m));
  for (DiagnoserMode m :
       {DiagnoserMode::kTwoTier, DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly}) {
    TwoTierDiagnoser d(model().bundle, m);
    std::vector<DiagnosisEvent> events;
    for (const robots::TopicMessage& msg : stream) {
      for (DiagnosisEvent& e : d.on_message(msg)) events.push_back(std::move(e));
    }
    for (DiagnosisEvent& e : d.advance_to(10'000'000'000)) events.push_back(std::move(e));
    ASSERT_EQ(events.size(), 101u) << diagnoser_mode_name(m);  // every tick 0 .. 10 s, once
    for (std::size_t i = 1; i < events.size(); ++i) EXPECT_GT(events[i].time, events[i - 1].time);
    if (m == DiagnoserMode::kMlOnly) continue;
    // In the gap the KB sees it: the telemetry_gap symptom, and the robot stops.
    const auto published = d.take_published();
    std::size_t gap = 0;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const DiagnosisEvent& e = events[i];
      bool named = false;
      for (const std::string& r : e.rules) named |= r == "telemetry_gap";
      const auto& status = std::get<robots::DiagnosticArray>(published[i].message).status[0];
      if (e.time > 4.2 && e.time < 7.9) {
        EXPECT_TRUE(named) << e.time;
        EXPECT_EQ(e.action, Action::kStop) << e.time;
        EXPECT_EQ(status.level, robots::DiagnosticStatus::kStale) << e.time;
        ++gap;
      } else if (e.time < 2.9) {
        EXPECT_FALSE(named) << e.time;
      }
    }
    EXPECT_GT(gap, 30u);
  }
}

TEST(TwoTierDiagnoser, MemoryStaysFlatOverALongStream) {
  TwoTierOptions options;
  options.rebuild_after_terms = 2000;
  TwoTierDiagnoser d(model().bundle, DiagnoserMode::kTwoTier, options);
  std::size_t live_at_10s = 0, max_live = 0, min_terms = SIZE_MAX, max_terms = 0;
  std::size_t rebuilds = 0, last_terms = 0;
  for (std::int64_t chunk = 0; chunk < 30; ++chunk) {  // 150 s of telemetry, 1500 ticks
    for (const robots::TopicMessage& msg : synthetic(chunk * 5000, (chunk + 1) * 5000)) {
      d.on_message(msg);
      const std::size_t terms = d.dictionary_terms();
      rebuilds += terms < last_terms;
      last_terms = terms;
      min_terms = std::min(min_terms, terms);
      max_terms = std::max(max_terms, terms);
    }
    if (chunk == 1) live_at_10s = d.live_triples();
    if (chunk >= 1) max_live = std::max(max_live, d.live_triples());
    d.take_published();
  }
  EXPECT_GT(live_at_10s, 0u);
  EXPECT_LE(max_live, live_at_10s + 50) << "the window bounds the live graph";
  EXPECT_GE(rebuilds, 2u) << "the KB is rebuilt as its dictionary grows";
  EXPECT_LT(max_terms, min_terms + 2000 + 200) << "so the dictionary stays bounded";
  EXPECT_EQ(d.tick_times().size(), 1500u);
}

TEST(TwoTierDiagnoser, RefusesABundleOfAnotherFeatureSet) {
  ModelBundle bundle;
  bundle.feature_set = FeatureSetKind::kPaper;
  bundle.fingerprint = model().bundle.fingerprint;  // the extended set's
  bundle.ontology_files = model().bundle.ontology_files;
  EXPECT_THROW(TwoTierDiagnoser(bundle, DiagnoserMode::kKbOnly), base::InputError);
  bundle.fingerprint = feature_fingerprint(FeatureSetKind::kPaper, bundle.feature_params);
  EXPECT_THROW(TwoTierDiagnoser(bundle, DiagnoserMode::kTwoTier), base::InputError)
      << "no classifier";
  EXPECT_NO_THROW(TwoTierDiagnoser(bundle, DiagnoserMode::kKbOnly));
  EXPECT_THROW(parse_diagnoser_mode("ros"), base::InputError);
  EXPECT_EQ(parse_diagnoser_mode("kb_only"), DiagnoserMode::kKbOnly);
}

}  // namespace
}  // namespace faultbench::diagnosis

namespace faultbench::diagnosis {
namespace {

// The diagnoser evaluates the tree's rules edge by edge; each tick still gets the class of the
// leaf whose path its features satisfy: the tree's own prediction for the row.
TEST(TwoTierDiagnoser, TheTreeEvaluatedEdgeByEdgeClassifiesEachTickAsTheTree) {
  flatyre_run();  // records the run
  const std::string run_dir = model().dir + "/flatyre_live";
  ModelBundle bundle;
  bundle.feature_set = kKind;
  bundle.fingerprint = model().bundle.fingerprint;
  bundle.ontology_files = model().bundle.ontology_files;
  const auto expert = std::find_if(
      bundle.ontology_files.begin(), bundle.ontology_files.end(),
      [](const std::string& f) { return fs::path(f).filename() == "expert_rules.ttl"; });
  ASSERT_NE(expert, bundle.ontology_files.end());
  bundle.ontology_files.erase(expert);  // no expert rules
  const auto& tree = dynamic_cast<const ml::J48&>(*model().bundle.classifiers.at("j48"));
  std::map<std::string, std::string> class_of_rule;
  std::vector<std::string> lines = tree_rules_protege(tree, kKind);
  for (const std::string& line : lines) {
    const std::string label = line.substr(0, line.find(':'));
    const std::size_t arrow = line.rfind("-> ") + 3;
    class_of_rule[label] = line.substr(arrow, line.find('(', arrow) - arrow);
  }
  // The columns some rule tests: a value missing elsewhere changes no path.
  const std::vector<FeatureDefinition> definitions = feature_definitions(kKind);
  std::vector<std::size_t> tested;
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    const std::string atom = "has_feature_" + definitions[i].name + "(";
    if (std::any_of(lines.begin(), lines.end(),
                    [&](const std::string& l) { return l.find(atom) != std::string::npos; }))
      tested.push_back(i);
  }
  TwoTierDiagnoser d(bundle, DiagnoserMode::kKbOnly);
  std::vector<DiagnosisEvent> events;
  replay_recorded_run(run_dir, feature_topics(kKind), [&](const robots::TopicMessage& msg) {
    for (DiagnosisEvent& e : d.on_message(msg)) events.push_back(std::move(e));
  });
  const LabelledRun rows = labelled_recorded_run(run_dir, kKind);
  std::size_t compared = 0;
  for (const DiagnosisEvent& e : events) {
    const auto row = std::find_if(rows.rows.begin(), rows.rows.end(), [&](const FeatureRow& r) {
      return base::nanoseconds(e.time) == r.time_ns;
    });
    ASSERT_NE(row, rows.rows.end()) << e.time;
    if (std::any_of(tested.begin(), tested.end(),
                    [&](std::size_t i) { return !std::isfinite(row->values[i]); })) {
      continue;  // a missing value: J48 spreads the row over branches, a rule tests nothing
    }
    ASSERT_EQ(e.rules.size(), 1u) << e.time;
    std::vector<double> x = row->values;
    x.push_back(std::nan(""));
    EXPECT_EQ(class_of_rule.at(e.rules[0]), dataset_class_labels()[tree.predict(x)]) << e.time;
    ++compared;
  }
  // At least 10 s of ticks. The route residuals have no value before two laps (about 41 s), so
  // a tree testing one leaves most of the first laps out (135 of 284 ticks compared in the
  // clang build, more in the GCC one).
  EXPECT_GE(compared, 100u);
}

}  // namespace
}  // namespace faultbench::diagnosis
