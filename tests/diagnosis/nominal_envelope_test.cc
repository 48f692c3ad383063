// Nominal envelopes and their symptom rules: the range is the Normal rows' alone, a tick outside
// it suggests exactly the fault modes the ontology names for the feature on that side (or on
// either), and the shipped ontology names only features the extended set has.
#include "diagnosis/nominal_envelope.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "diagnosis/fault_rules.h"
#include "diagnosis/features.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "ml/arff.h"

namespace faultbench::diagnosis {
namespace {

namespace fs = std::filesystem;

const std::string kJackal = FAULTBENCH_SOURCE_DIR "/kb/ontologies/jackal.ttl";
const std::string kExpertRules = FAULTBENCH_SOURCE_DIR "/kb/ontologies/expert_rules.ttl";

ml::Dataset rows(const std::string& data) {
  std::istringstream in(
      "@relation r\n@attribute odom_vx numeric\n@attribute imu_age_s numeric\n"
      "@attribute class {Normal,AbNormalOdomDrift}\n@data\n" +
      data);
  return ml::parse_arff(in, "rows.arff");
}

TEST(NominalEnvelope, IsTheRangeOfTheNormalRowsAlone) {
  const auto envelopes =
      nominal_envelopes(rows("0.1,?,Normal\n0.5,0.02,Normal\n-0.2,0.04,Normal\n"
                             "0.9,7.0,AbNormalOdomDrift\n"));
  ASSERT_EQ(envelopes.size(), 2u);
  EXPECT_EQ(envelopes[0].feature, "odom_vx");
  EXPECT_DOUBLE_EQ(envelopes[0].low, -0.2);
  EXPECT_DOUBLE_EQ(envelopes[0].high, 0.5);  // not the drifting row's 0.9
  EXPECT_EQ(envelopes[1].feature, "imu_age_s");
  EXPECT_DOUBLE_EQ(envelopes[1].low, 0.02);  // the missing value is skipped
  EXPECT_DOUBLE_EQ(envelopes[1].high, 0.04);
  EXPECT_THROW(nominal_envelopes(rows("0.9,7.0,AbNormalOdomDrift\n")), base::InputError);
}

TEST(NominalEnvelope, AMarginWidensEachSideByItsShareOfTheWidth) {
  const auto envelopes = nominal_envelopes(rows("0.1,0.02,Normal\n0.5,0.04,Normal\n"), 0.25);
  ASSERT_EQ(envelopes.size(), 2u);
  EXPECT_DOUBLE_EQ(envelopes[0].low, 0.1 - 0.1);  // width 0.4
  EXPECT_DOUBLE_EQ(envelopes[0].high, 0.5 + 0.1);
  EXPECT_DOUBLE_EQ(envelopes[1].low, 0.02 - 0.005);
  EXPECT_DOUBLE_EQ(envelopes[1].high, 0.04 + 0.005);
  EXPECT_THROW(nominal_envelopes(rows("0.1,0.02,Normal\n"), -0.1), base::InputError);
  EXPECT_THROW(nominal_envelopes(rows("0.1,0.02,Normal\n"), std::nan("")), base::InputError);
}

TEST(NominalEnvelope, TheShippedOntologyNamesOnlyExtendedFeaturesForEveryFault) {
  kb::Store store;
  kb::read_rdf_file(store, kb::Graph::kAsserted, kJackal);
  std::set<std::string> features;
  for (const FeatureDefinition& d : feature_definitions(FeatureSetKind::kExtended)) {
    features.insert(d.name);
  }
  std::set<std::string> modes;
  for (const FeatureSymptom& s : feature_symptoms(store, kb::Graph::kAsserted)) {
    EXPECT_TRUE(features.count(s.feature)) << s.feature << " is not an extended feature";
    modes.insert(kb::local_name(s.fault_mode));
  }
  EXPECT_EQ(modes, (std::set<std::string>{"deflated_front_right_tyre", "imu_loss", "lidar_loss",
                                          "odometry_drift", "unseen_low_obstacle"}));
}

// The envelopes of two features and their rules, over the shipped ontology and expert rules,
// reasoned on runs of ticks: odom_vx is a symptom of odometry drift above its envelope only (the
// over-counting encoder reads fast), imu_age_s one of the IMU's loss on either side.
TEST(NominalEnvelope, TwoTicksOutsideOnTheFaultsSideSuggestTheFaultsOfTheFeature) {
  const auto envelopes = nominal_envelopes(rows("0.0,0.02,Normal\n0.5,0.04,Normal\n"));
  const std::string turtle = envelope_rules_turtle(envelopes, kJackal);
  kb::Store store;
  kb::read_rdf_file(store, kb::Graph::kAsserted, kJackal);
  kb::read_rdf_file(store, kb::Graph::kAsserted, kExpertRules);
  kb::read_rdf_string(store, kb::Graph::kAsserted, turtle, kb::RdfSyntax::kTurtle,
                      "envelope_rules.ttl", "file:///envelope_rules.ttl");
  const auto rules = kb::read_swrl_rules(store, kb::Graph::kAsserted);
  std::set<std::string> labels;
  for (const kb::SwrlRule& r : rules) labels.insert(r.label);
  for (const char* label :
       {"envelope_odom_vx_above", "envelope_imu_age_s_above", "envelope_imu_age_s_below"}) {
    EXPECT_TRUE(labels.count(label)) << label;
  }
  EXPECT_FALSE(labels.count("envelope_odom_vx_below")) << "no fault shows below it";

  const std::string j = kJackalNs;
  const kb::Term vx_envelope = kb::Term::iri(envelope_iri("odom_vx"));
  const kb::Term age_envelope = kb::Term::iri(envelope_iri("imu_age_s"));
  EXPECT_TRUE(store.contains(kb::Graph::kAsserted, vx_envelope, kb::Term::iri(j + "has_high"),
                             kb::number_literal(0.5, kb::kXsdDouble)));
  EXPECT_TRUE(store.contains(kb::Graph::kAsserted, vx_envelope,
                             kb::Term::iri(j + "envelope_above_suggests_fault"),
                             kb::Term::iri(j + "odometry_drift")));
  EXPECT_TRUE(store.contains(kb::Graph::kAsserted, age_envelope,
                             kb::Term::iri(j + "envelope_suggests_fault"),
                             kb::Term::iri(j + "imu_loss")));

  const kb::Term follows = kb::Term::iri(j + "follows");
  // A run of ticks of one feature, each following the one before it.
  auto ticks = [&](const std::string& feature, const std::string& name,
                   const std::vector<double>& values) {
    const kb::Term property = kb::Term::iri(feature_property_iri(feature));
    for (std::size_t i = 0; i < values.size(); ++i) {
      const kb::Term t = kb::Term::iri(j + name + std::to_string(i));
      store.add(kb::Graph::kLive, t, property, kb::number_literal(values[i], kb::kXsdDouble));
      if (i > 0) {
        store.add(kb::Graph::kLive, t, follows, kb::Term::iri(j + name + std::to_string(i - 1)));
      }
    }
  };
  ticks("odom_vx", "fast", {0.3, 0.6, 0.7});      // above from fast1 on
  ticks("odom_vx", "reversing", {-0.1, -0.2});    // below: not how drift shows
  ticks("odom_vx", "cruising", {0.3, 0.4, 0.6});  // one tick outside: noise, not a symptom
  ticks("imu_age_s", "stale", {0.03, 0.5, 0.9});  // above from stale1 on
  ticks("imu_age_s", "swinging", {0.5, 0.01});    // above, then below
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(rules));
  reasoner.materialise();
  const kb::Term suggests = kb::Term::iri(j + "symptom_suggests_fault");
  const kb::Term drift = kb::Term::iri(j + "odometry_drift");
  const kb::Term imu = kb::Term::iri(j + "imu_loss");
  auto suggested = [&](const std::string& tick, const kb::Term& mode) {
    return store.contains(kb::Graph::kInferred, kb::Term::iri(j + tick), suggests, mode);
  };
  auto outside = [&](const std::string& tick, const kb::Term& envelope) {
    return store.contains(kb::Graph::kInferred, kb::Term::iri(j + tick),
                          kb::Term::iri(j + "outside_envelope"), envelope);
  };
  EXPECT_TRUE(outside("fast1", vx_envelope)) << "above_envelope is a kind of outside_envelope";
  EXPECT_FALSE(outside("fast0", vx_envelope));
  EXPECT_FALSE(outside("reversing0", vx_envelope)) << "no rule looks below odom_vx's envelope";
  EXPECT_TRUE(suggested("fast2", drift));
  EXPECT_FALSE(suggested("fast1", drift)) << "the tick before was inside";
  EXPECT_FALSE(suggested("reversing1", drift)) << "drift drives odom_vx up, never down";
  for (const char* t : {"cruising0", "cruising1", "cruising2"}) EXPECT_FALSE(suggested(t, drift));
  EXPECT_TRUE(suggested("stale2", imu));
  EXPECT_FALSE(suggested("stale1", imu));
  EXPECT_TRUE(outside("swinging1", age_envelope));
  EXPECT_TRUE(suggested("swinging1", imu)) << "outside at both ticks, on either side";
  EXPECT_FALSE(suggested("fast2", kb::Term::iri(j + "deflated_front_right_tyre")))
      << "odom_vx is no symptom of the tyre";
}

TEST(NominalEnvelope, TheLearnedOntologyIsWrittenBesideTheShippedFiles) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("learned_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const ml::Dataset train = rows(
      "0.0,0.02,Normal\n0.1,0.03,Normal\n0.5,0.04,Normal\n"
      "0.9,1.0,AbNormalOdomDrift\n1.0,1.5,AbNormalOdomDrift\n"
      "0.95,1.2,AbNormalOdomDrift\n");
  ml::J48 tree;
  tree.train(train);
  const auto files = write_learned_ontology(tree, train, FeatureSetKind::kExtended,
                                            FAULTBENCH_SOURCE_DIR "/kb/ontologies", dir.string());
  ASSERT_EQ(files.size(), 5u);
  EXPECT_EQ(fs::path(files[3]).filename(), "tree_rules.ttl");
  EXPECT_EQ(fs::path(files[4]).filename(), "envelope_rules.ttl");
  for (const std::string& f : files) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_THROW(
      write_learned_ontology(tree, train, FeatureSetKind::kExtended,
                             FAULTBENCH_SOURCE_DIR "/kb/ontologies", (dir / "missing").string()),
      base::InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace faultbench::diagnosis
