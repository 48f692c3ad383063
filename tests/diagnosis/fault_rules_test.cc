// The Jackal's rules from a learnt tree (diagnosis/fault_rules.h), the vocabulary of live
// feature values (kb/ontologies/jackal_features.ttl) and the expert rules
// (kb/ontologies/expert_rules.ttl): what each file holds, that the rules load with no unknown
// built-in, and that the reasoner applies them to a tick.

#include "diagnosis/fault_rules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "diagnosis/dataset.h"
#include "diagnosis/diagnosis_event.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/swrl.h"

namespace faultbench::diagnosis {
namespace {

std::string source(const std::string& relative) {
  return std::string(FAULTBENCH_SOURCE_DIR).append("/").append(relative);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t feature_index(FeatureSetKind kind, const std::string& name) {
  const auto defs = feature_definitions(kind);
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (defs[i].name == name) return i;
  }
  ADD_FAILURE() << name;
  return 0;
}

// Hand-made extended rows: the IMU goes stale under its fault, the scan under the lidar's.
std::unique_ptr<ml::J48> small_tree() {
  const FeatureSetKind kind = FeatureSetKind::kExtended;
  ml::Dataset data = empty_feature_dataset(kind, feature_fingerprint(kind, {}));
  const std::size_t imu = feature_index(kind, "imu_age_s"),
                    scan = feature_index(kind, "scan_age_s");
  const auto& labels = dataset_class_labels();
  const auto label = [&](const std::string& l) {
    return static_cast<double>(std::find(labels.begin(), labels.end(), l) - labels.begin());
  };
  for (int i = 0; i < 30; ++i) {
    std::vector<double> row(data.attributes.size(), 0.01 * (i % 7));
    row[imu] = 0.01 + 0.001 * i;
    row[scan] = 0.05 + 0.001 * i;
    std::string l = kNormal;
    if (i % 3 == 1) {
      row[imu] = 1.0 + 0.1 * i;
      l = "AbNormalImuIntercept";
    } else if (i % 3 == 2) {
      row[scan] = 1.5 + 0.1 * i;
      l = "AbNormalLidarIntercept";
    }
    row[data.class_index] = label(l);
    data.rows.push_back(row);
    data.weights.push_back(1.0);
  }
  auto tree = std::make_unique<ml::J48>();
  tree->train(data);
  return tree;
}

TEST(FaultRules, OneRulePerLeafOverTickFeaturesConcludingTheRowClass) {
  const auto tree_ptr = small_tree();
  const ml::J48& tree = *tree_ptr;
  ASSERT_EQ(tree.num_leaves(), 3u);
  kb::Store store;
  const auto rules = fault_rules(store, tree, FeatureSetKind::kExtended);
  ASSERT_EQ(rules.size(), 3u);
  std::set<std::string> heads;
  for (const kb::SwrlRule& r : rules) {
    EXPECT_EQ(r.label.rfind("tree_rule_", 0), 0u) << r.label;
    ASSERT_EQ(r.rule.head.size(), 1u);
    heads.insert(kb::local_name(store.dictionary().term(r.rule.head[0].o.constant).value));
  }
  EXPECT_EQ(heads,
            (std::set<std::string>{"Normal", "AbNormalImuIntercept", "AbNormalLidarIntercept"}));
  const auto lines = tree_rules_protege(tree, FeatureSetKind::kExtended);
  ASSERT_EQ(lines.size(), 3u);
  for (const std::string& line : lines) {
    EXPECT_NE(line.find("has_feature_"), std::string::npos) << line;
    EXPECT_NE(line.find("swrlb:"), std::string::npos) << line;
  }
  EXPECT_NE(lines[0].find("-> "), std::string::npos);
}

TEST(FaultRules, TheTurtleReadsBackAndClassifiesATick) {
  const auto tree_ptr = small_tree();
  const ml::J48& tree = *tree_ptr;
  const std::string turtle = tree_rules_turtle(tree, FeatureSetKind::kExtended);
  kb::Store store;
  kb::read_rdf_file(store, kb::Graph::kAsserted, source("kb/ontologies/jackal.ttl"));
  kb::read_rdf_string(store, kb::Graph::kAsserted, turtle, kb::RdfSyntax::kTurtle, "tree_rules.ttl",
                      "file:///tree_rules.ttl");
  const auto rules = kb::read_swrl_rules(store, kb::Graph::kAsserted);
  ASSERT_EQ(rules.size(), 3u);
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(rules));
  reasoner.materialise();
  const kb::Term tick = kb::Term::iri(std::string(kJackalNs).append("tick_0"));
  const kb::Term type = kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const auto value = [&](const char* feature, double v) {
    return kb::Triple{store.intern(tick),
                      store.intern(kb::Term::iri(feature_property_iri(feature))),
                      store.intern(kb::number_literal(v, kb::kXsdDouble))};
  };
  reasoner.add(kb::Graph::kLive, {value("imu_age_s", 3.0), value("scan_age_s", 0.05)});
  const kb::Triple imu_class{store.intern(tick), store.intern(type),
                             store.intern(kb::Term::iri(row_class_iri("AbNormalImuIntercept")))};
  EXPECT_TRUE(store.contains(kb::Graph::kInferred, imu_class));
  ASSERT_NE(reasoner.explain(imu_class), nullptr);
  EXPECT_EQ(reasoner.explain(imu_class)->rule.rfind("tree_rule_", 0), 0u);
  // The class's restriction links the tick to the fault mode it stands for.
  EXPECT_TRUE(store.contains(kb::Graph::kInferred, tick,
                             kb::Term::iri(std::string(kJackalNs).append("tree_suggests_fault")),
                             kb::Term::iri(std::string(kJackalNs).append("imu_loss"))));
  EXPECT_TRUE(reasoner.inconsistencies().empty());
}

TEST(FaultRules, ATreeOfAnotherFeatureSetIsRefused) {
  const auto tree_ptr = small_tree();
  const ml::J48& tree = *tree_ptr;  // tests imu_age_s, not a paper feature
  kb::Store store;
  EXPECT_THROW(fault_rules(store, tree, FeatureSetKind::kPaper), base::InputError);
}

// The vocabulary file is the generator's output (FAULTBENCH_REGENERATE=1 rewrites it).
TEST(FeatureVocabulary, TheOntologyFileIsGeneratedFromTheFeatureDefinitions) {
  const std::string path = source("kb/ontologies/jackal_features.ttl");
  if (std::getenv("FAULTBENCH_REGENERATE") != nullptr) {
    std::ofstream(path) << feature_vocabulary_turtle();
  }
  EXPECT_EQ(read_text(path), feature_vocabulary_turtle());
  kb::Store store;
  kb::read_rdf_file(store, kb::Graph::kAsserted, path);
  const kb::TermId functional =
      store.intern(kb::Term::iri("http://www.w3.org/2002/07/owl#FunctionalProperty"));
  const kb::TermId type =
      store.intern(kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  for (FeatureSetKind kind : {FeatureSetKind::kPaper, FeatureSetKind::kExtended}) {
    for (const FeatureDefinition& d : feature_definitions(kind)) {
      EXPECT_TRUE(store.contains(
          kb::Graph::kAsserted,
          {store.intern(kb::Term::iri(feature_property_iri(d.name))), type, functional}))
          << d.name;
    }
  }
}

TEST(ExpertRules, LoadWithNoUnknownBuiltInEachLabelledAndCommented) {
  kb::Store store;
  for (const char* f : {"kb/ontologies/jackal.ttl", "kb/ontologies/jackal_features.ttl",
                        "kb/ontologies/expert_rules.ttl"}) {
    kb::read_rdf_file(store, kb::Graph::kAsserted, source(f));
  }
  const auto rules = kb::read_swrl_rules(store, kb::Graph::kAsserted);  // throws on unknown
  ASSERT_GE(rules.size(), 20u);
  std::set<std::string> labels;
  for (const kb::SwrlRule& r : rules) {
    EXPECT_FALSE(r.label.empty());
    EXPECT_FALSE(r.comment.empty()) << r.label;
    EXPECT_TRUE(r.enabled) << r.label;
    labels.insert(r.label);
  }
  EXPECT_EQ(labels.size(), rules.size()) << "labels are unique";
  for (const char* needed :
       {"return_on_confirmed_flat_tyre", "confirmed_on_evidence", "confirmed_holds",
        "intermittent_on_symptom_return", "cleared_after_quiet", "lidar_stale_while_others_agree",
        "continue_through_imu_interruption", "imu_drift", "faulty_component",
        "ml_backed_by_symptom"}) {
    EXPECT_TRUE(labels.count(needed)) << needed;
  }
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(rules));
  reasoner.materialise();
  EXPECT_TRUE(reasoner.inconsistencies().empty());
}

// Yaw rates that disagree for a turn's length (1 s) are no drift; for 1.5 s they are, and the
// plan changes. Twenty ticks linked by follows, the rates disagreeing on the last `n`; each tick
// carries, as the diagnoser asserts it, how many ticks in a row before it disagreed.
std::set<int> imu_drift_ticks(int n) {
  kb::Store store;
  for (const char* f : {"kb/ontologies/jackal.ttl", "kb/ontologies/jackal_features.ttl",
                        "kb/ontologies/expert_rules.ttl"}) {
    kb::read_rdf_file(store, kb::Graph::kAsserted, source(f));
  }
  const auto rules = kb::read_swrl_rules(store, kb::Graph::kAsserted);
  const std::string j = kJackalNs;
  auto tick = [&](int i) { return kb::Term::iri(j + "test_tick_" + std::to_string(i)); };
  const kb::Term follows = kb::Term::iri(j + "follows");
  const kb::Term residual = kb::Term::iri(feature_property_iri("residual_imu_wheel_wz"));
  const kb::Term imu_age = kb::Term::iri(feature_property_iri("imu_age_s"));
  const kb::Term run_before = kb::Term::iri(j + "imu_rates_disagree_ticks_before");
  constexpr int kTicks = 20;
  for (int i = 0; i < kTicks; ++i) {
    if (i > 0) store.add(kb::Graph::kLive, tick(i), follows, tick(i - 1));
    const int first = kTicks - n;
    const double r = i >= first ? 0.3 : 0.01;
    store.add(kb::Graph::kLive, tick(i), residual, kb::number_literal(r, kb::kXsdDouble));
    store.add(kb::Graph::kLive, tick(i), imu_age, kb::number_literal(0.01, kb::kXsdDouble));
    store.add(kb::Graph::kLive, tick(i), run_before,
              kb::Term::literal(std::to_string(std::max(0, i - first)), kb::kXsdInteger));
  }
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(rules));
  reasoner.materialise();
  const kb::Term type = kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const kb::Term drift = kb::Term::iri(j + "ImuDrift");
  const kb::Term recommends = kb::Term::iri(j + "recommends");
  const kb::Term change_plan = kb::Term::iri(j + "action_change_plan");
  std::set<int> out;
  for (int i = 0; i < kTicks; ++i) {
    const bool drifting = store.contains(kb::Graph::kInferred, tick(i), type, drift);
    EXPECT_EQ(drifting, store.contains(kb::Graph::kInferred, tick(i), recommends, change_plan))
        << i;
    if (drifting) out.insert(i);
  }
  return out;
}

TEST(ExpertRules, ImuDriftIsADisagreementLongerThanATurn) {
  EXPECT_TRUE(imu_drift_ticks(10).empty()) << "a 1 s turn";
  EXPECT_EQ(imu_drift_ticks(15), (std::set<int>{19}));
  EXPECT_EQ(imu_drift_ticks(17), (std::set<int>{17, 18, 19}));
}

// Every expert rule prints in Protégé's syntax, the form docs/diagnosis.md lists them in.
TEST(ExpertRules, PrintInProtegeSyntax) {
  kb::Store store;
  for (const char* f : {"kb/ontologies/jackal.ttl", "kb/ontologies/expert_rules.ttl"}) {
    kb::read_rdf_file(store, kb::Graph::kAsserted, source(f));
  }
  std::map<std::string, std::string> text;
  for (const kb::SwrlRule& r : kb::read_swrl_rules(store, kb::Graph::kAsserted)) {
    text[r.label] = kb::to_protege_syntax(r.rule, store.dictionary());
  }
  EXPECT_EQ(text.at("return_on_confirmed_flat_tyre"),
            "in_state(?a, episode_confirmed) ^ assesses_fault(?a, ?f) ^ DeflatedTyreFault(?f) -> "
            "recommends(?a, action_return_to_emergency_waypoint)");
}

// One step of a fault mode's episode (jackal.ttl model 8): a tick's assessment stated as the
// diagnoser states it, with the tick's evidence and symptom asserted directly; the state the
// rules conclude (the highest precedence derived) and the action they recommend.
struct EpisodeStep {
  const char* fault;   // a fault mode individual
  const char* before;  // its EpisodeState before the tick
  bool evidence, symptom, driving;
  int evidence_run, quiet_run, symptom_quiet;
};

std::pair<std::string, std::string> episode_step(const EpisodeStep& step) {
  kb::Store store;
  for (const char* f : {"kb/ontologies/jackal.ttl", "kb/ontologies/jackal_features.ttl",
                        "kb/ontologies/expert_rules.ttl"}) {
    kb::read_rdf_file(store, kb::Graph::kAsserted, source(f));
  }
  const std::string j = kJackalNs;
  const auto iri = [&](const std::string& local) { return kb::Term::iri(j + local); };
  const auto integer = [](int v) { return kb::Term::literal(std::to_string(v), kb::kXsdInteger); };
  const kb::Term type = kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const kb::Term t = iri("test_tick"), a = iri("test_assessment"), f = iri(step.fault);
  store.add(kb::Graph::kLive, t, type, iri("Tick"));
  store.add(kb::Graph::kLive, t, kb::Term::iri(feature_property_iri("cmd_drive_left")),
            kb::number_literal(step.driving ? 5.0 : 0.0, kb::kXsdDouble));
  if (step.evidence) store.add(kb::Graph::kLive, t, iri("confirms_fault"), f);
  if (step.symptom) store.add(kb::Graph::kLive, t, iri("symptom_suggests_fault"), f);
  store.add(kb::Graph::kLive, a, type, iri("FaultAssessment"));
  store.add(kb::Graph::kLive, a, iri("assesses_tick"), t);
  store.add(kb::Graph::kLive, a, iri("assesses_fault"), f);
  store.add(kb::Graph::kLive, a, iri("state_before"), iri(step.before));
  store.add(kb::Graph::kLive, a, iri("evidence_run_before"), integer(step.evidence_run));
  store.add(kb::Graph::kLive, a, iri("quiet_run_before"), integer(step.quiet_run));
  store.add(kb::Graph::kLive, a, iri("symptom_quiet_run_before"), integer(step.symptom_quiet));
  store.add(kb::Graph::kLive, a, iri("open_ticks_before"), integer(0));
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(kb::read_swrl_rules(store, kb::Graph::kAsserted)));
  reasoner.materialise();
  EXPECT_TRUE(reasoner.inconsistencies().empty());
  std::string state = "episode_nominal", action;
  for (const char* s : {"episode_cleared", "episode_suspected", "episode_confirmed",
                        "episode_intermittent"}) {  // by precedence
    if (store.contains(kb::Graph::kInferred, a, iri("in_state"), iri(s))) state = s;
  }
  for (const char* s : {"action_return_to_emergency_waypoint", "action_slow_down",
                        "action_change_plan", "action_continue"}) {
    if (store.contains(kb::Graph::kInferred, a, iri("recommends"), iri(s))) action = s;
  }
  return {state, action};
}

TEST(ExpertRules, AnEpisodeIsSuspectedThenConfirmedAndHoldsUntilItsEvidenceHasGone) {
  using R = std::pair<std::string, std::string>;
  const char* tyre = "deflated_front_right_tyre";
  // Evidence while driving: suspected; the third tick of evidence in a row confirms, and acts.
  EXPECT_EQ(episode_step({tyre, "episode_nominal", true, false, true, 0, 0, 0}),
            R("episode_suspected", ""));
  EXPECT_EQ(episode_step({tyre, "episode_suspected", true, false, true, 1, 0, 0}),
            R("episode_suspected", ""));
  EXPECT_EQ(episode_step({tyre, "episode_suspected", true, false, true, 2, 0, 0}),
            R("episode_confirmed", "action_return_to_emergency_waypoint"));
  // A quiet tick ends the suspicion.
  EXPECT_EQ(episode_step({tyre, "episode_suspected", false, false, true, 2, 0, 0}),
            R("episode_nominal", ""));
  // A tyre shows only under a drive command: standing still it is neither suspected nor cleared.
  EXPECT_EQ(episode_step({tyre, "episode_nominal", true, false, false, 0, 0, 0}),
            R("episode_nominal", ""));
  // Confirmed, it holds through quiet ticks (the same action standing) until the clearing time.
  EXPECT_EQ(episode_step({tyre, "episode_confirmed", false, false, true, 0, 99, 50}),
            R("episode_confirmed", "action_return_to_emergency_waypoint"));
  EXPECT_EQ(episode_step({tyre, "episode_confirmed", false, false, true, 0, 100, 50}),
            R("episode_cleared", ""));
  EXPECT_EQ(episode_step({tyre, "episode_cleared", false, false, true, 0, 101, 51}),
            R("episode_cleared", ""));
  EXPECT_EQ(episode_step({tyre, "episode_cleared", true, false, true, 0, 101, 51}),
            R("episode_suspected", ""));
  // Its symptom going quiet between corners and coming back is no intermittency: a tyre does not
  // reinflate.
  EXPECT_EQ(episode_step({tyre, "episode_confirmed", true, true, true, 5, 0, 10}),
            R("episode_confirmed", "action_return_to_emergency_waypoint"));
}

TEST(ExpertRules, ASensorLossWhoseSymptomGoesQuietAndReturnsIsIntermittent) {
  using R = std::pair<std::string, std::string>;
  const char* lidar = "lidar_loss";
  // A sensor's silence shows with the robot at rest.
  EXPECT_EQ(episode_step({lidar, "episode_nominal", true, true, false, 0, 0, 0}),
            R("episode_suspected", ""));
  EXPECT_EQ(episode_step({lidar, "episode_suspected", true, true, false, 2, 0, 0}),
            R("episode_confirmed", "action_slow_down"));
  // Its symptom back after a quiet spell of 3 ticks: intermittent, and the mission continues;
  // back after 2 ticks it is the same episode still.
  EXPECT_EQ(episode_step({lidar, "episode_confirmed", true, true, true, 0, 3, 3}),
            R("episode_intermittent", "action_continue"));
  EXPECT_EQ(episode_step({lidar, "episode_confirmed", true, true, true, 0, 2, 2}),
            R("episode_confirmed", "action_slow_down"));
  EXPECT_EQ(episode_step({lidar, "episode_intermittent", false, false, true, 0, 29, 29}),
            R("episode_intermittent", "action_continue"));
  EXPECT_EQ(episode_step({lidar, "episode_intermittent", false, false, true, 0, 30, 30}),
            R("episode_cleared", ""));
}

}  // namespace
}  // namespace faultbench::diagnosis
