// The Jackal ontology (kb/ontologies/jackal.ttl): it loads, declares everything it uses, names
// the bench's topics exactly, and the project's reasoner draws from it what its models promise.
// Its consistency is checked by Konclude (konclude/jackal_konclude_test.sh).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/store.h"
#include "robots/topics.h"

namespace faultbench::kb {
namespace {

const std::string kJackal = "http://faultbench.org/ontology/jackal#";
const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
const std::string kOwl = "http://www.w3.org/2002/07/owl#";

std::string ontology_path() {
  return std::string(FAULTBENCH_SOURCE_DIR).append("/kb/ontologies/jackal.ttl");
}

// The ontology loaded into the asserted graph and materialised, with helpers to ask about it.
class JackalOntology : public ::testing::Test {
 protected:
  void SetUp() override {
    loaded_ = read_rdf_file(store_, Graph::kAsserted, ontology_path());
    reasoner_.materialise();
  }

  TermId id(const std::string& iri) { return store_.intern(Term::iri(iri)); }
  TermId j(const std::string& local) { return id(kJackal + local); }
  TermId rdf(const std::string& local) { return id(kRdf + local); }
  TermId rdfs(const std::string& local) { return id(kRdfs + local); }
  TermId owl(const std::string& local) { return id(kOwl + local); }

  // True when any graph holds the triple.
  bool holds(TermId s, TermId p, TermId o) const {
    for (Graph g : kAllGraphs) {
      if (store_.contains(g, Triple{s, p, o})) return true;
    }
    return false;
  }
  bool holds(const std::string& s, const std::string& p, const std::string& o) {
    return holds(j(s), j(p), j(o));
  }
  bool is_a(const std::string& s, const std::string& cls) {
    return holds(j(s), rdf("type"), j(cls));
  }
  // The objects of (s p ?) in any graph.
  std::set<TermId> objects(TermId s, TermId p) const {
    std::set<TermId> out;
    for (Graph g : kAllGraphs) {
      for (const Triple& t : store_.match(g, TriplePattern{s, p, kAnyTerm})) out.insert(t.o);
    }
    return out;
  }
  // The subjects of (? p o) in any graph.
  std::set<TermId> subjects(TermId p, TermId o) const {
    std::set<TermId> out;
    for (Graph g : kAllGraphs) {
      for (const Triple& t : store_.match(g, TriplePattern{kAnyTerm, p, o})) out.insert(t.s);
    }
    return out;
  }
  // The name of the rule that inferred (s p o), or "" when the triple was not inferred.
  std::string inferred_by(TermId s, TermId p, TermId o) const {
    const Explanation* why = reasoner_.explain(Triple{s, p, o});
    return why ? why->rule : std::string();
  }
  const std::string& text(TermId t) const { return store_.dictionary().term(t).value; }
  // The members of an rdf:List.
  std::vector<TermId> list(TermId head) {
    std::vector<TermId> out;
    while (head != rdf("nil")) {
      const auto first = objects(head, rdf("first"));
      const auto rest = objects(head, rdf("rest"));
      if (first.size() != 1 || rest.size() != 1) {
        ADD_FAILURE() << "malformed rdf:List";
        break;
      }
      out.push_back(*first.begin());
      head = *rest.begin();
    }
    return out;
  }

  Store store_;
  Reasoner reasoner_{store_};
  std::size_t loaded_ = 0;
};

TEST_F(JackalOntology, LoadsWithItsHeaderAndComment) {
  EXPECT_GT(loaded_, 1000u);
  const TermId ontology = id("http://faultbench.org/ontology/jackal");
  EXPECT_TRUE(holds(ontology, rdf("type"), owl("Ontology")));
  const auto comments = objects(ontology, rdfs("comment"));
  ASSERT_EQ(comments.size(), 1u);
  EXPECT_THAT(text(*comments.begin()), ::testing::HasSubstr("Jackal"));
}

// Every IRI of the ontology's namespace is declared, and as exactly one kind of entity (OWL 2
// DL forbids a name that is both a class and an individual, or both an object and a data
// property). Everything used as a class, a property or an individual is declared as such.
TEST_F(JackalOntology, DeclaresEveryEntityItUsesAsOneKind) {
  const std::vector<TermId> kinds = {owl("Class"), owl("ObjectProperty"), owl("DatatypeProperty"),
                                     owl("AnnotationProperty"), owl("NamedIndividual")};
  std::map<TermId, std::set<TermId>> declared;
  std::set<TermId> used;
  const auto in_namespace = [&](TermId t) {
    const Term& term = store_.dictionary().term(t);
    return term.is_iri() && term.value.rfind(kJackal, 0) == 0;
  };
  for (const Triple& t : store_.triples(Graph::kAsserted)) {
    for (TermId x : {t.s, t.p, t.o}) {
      if (in_namespace(x)) used.insert(x);
    }
    if (t.p == rdf("type")) {
      for (TermId kind : kinds) {
        if (t.o == kind) declared[t.s].insert(kind);
      }
    }
  }
  ASSERT_GT(used.size(), 300u);
  for (TermId x : used) {
    ASSERT_EQ(declared[x].size(), 1u)
        << text(x) << " is declared as " << declared[x].size() << " kinds of entity";
  }
  // Each use matches its declaration.
  for (const Triple& t : store_.triples(Graph::kAsserted)) {
    // An annotation (jackal:run_length_property) may annotate any entity with any IRI.
    if (in_namespace(t.p) && !declared[t.p].count(owl("AnnotationProperty"))) {
      EXPECT_TRUE(declared[t.p].count(owl("ObjectProperty")) ||
                  declared[t.p].count(owl("DatatypeProperty")))
          << text(t.p) << " is used as a property";
      if (declared[t.p].count(owl("ObjectProperty"))) {
        EXPECT_TRUE(declared[t.o].count(owl("NamedIndividual")))
            << text(t.o) << " is the object of " << text(t.p);
      } else {
        EXPECT_TRUE(store_.dictionary().term(t.o).is_literal())
            << text(t.p) << " is a data property";
      }
    }
    if (t.p == rdf("type") && in_namespace(t.o)) {
      EXPECT_TRUE(declared[t.o].count(owl("Class"))) << text(t.o) << " is used as a class";
      EXPECT_TRUE(declared[t.s].count(owl("NamedIndividual"))) << text(t.s) << " has a class";
    }
    if ((t.p == rdfs("subClassOf") || t.p == owl("disjointWith")) && in_namespace(t.o)) {
      EXPECT_TRUE(declared[t.s].count(owl("Class")) && declared[t.o].count(owl("Class")))
          << text(t.s) << " and " << text(t.o);
    }
  }
}

// robots/topics.h names the topics the bench records; the ontology has one RosTopic individual
// for each, with exactly that name, one message type and at least one publisher.
TEST_F(JackalOntology, NamesExactlyTheBenchsTopics) {
  namespace topics = robots::topics;
  const std::set<std::string> bench = {topics::kCmdDrive,
                                       topics::kCmdVel,
                                       topics::kVelocityControllerCmdVel,
                                       topics::kWheelOdom,
                                       topics::kOdometryFiltered,
                                       topics::kFeedback,
                                       topics::kStatus,
                                       topics::kImu,
                                       topics::kScan,
                                       topics::kPoints,
                                       topics::kAmclPose,
                                       topics::kMoveBaseStatus,
                                       topics::kMoveBaseCurrentGoal,
                                       topics::kMoveBaseFeedback,
                                       topics::kMoveBaseResult,
                                       topics::kDiagnostics,
                                       topics::kGroundTruth};
  std::set<std::string> named;
  for (TermId topic : subjects(rdf("type"), j("RosTopic"))) {
    const auto names = objects(topic, j("has_topic_name"));
    ASSERT_EQ(names.size(), 1u) << text(topic);
    EXPECT_TRUE(named.insert(text(*names.begin())).second) << "two topics named so";
    EXPECT_EQ(objects(topic, j("has_message_type")).size(), 1u) << text(topic);
    EXPECT_FALSE(objects(topic, j("is_published_by")).empty()) << text(topic);
  }
  EXPECT_EQ(named, bench);
}

TEST_F(JackalOntology, SensorsPublishTheirTopicsByTheInverse) {
  // Asserted as topic is_published_by sensor; publishes follows from owl:inverseOf.
  for (const auto& [sensor, topic] : std::vector<std::pair<std::string, std::string>>{
           {"lidar", "topic_scan"},
           {"imu", "topic_imu_data"},
           {"mcu", "topic_feedback"},
           {"mcu", "topic_status"},
           {"node_ekf_localization", "topic_odometry_filtered"},
           {"node_move_base", "topic_move_base_status"}}) {
    EXPECT_TRUE(holds(sensor, "publishes", topic)) << sensor << " " << topic;
    EXPECT_EQ(inferred_by(j(sensor), j("publishes"), j(topic)), "prp-inv2") << sensor;
  }
  EXPECT_TRUE(is_a("lidar", "Component"));
  EXPECT_TRUE(is_a("topic_scan", "SoftwareArtefact"));
}

TEST_F(JackalOntology, AWheelIsAComponentThroughTheTaxonomy) {
  for (const char* wheel :
       {"front_left_wheel", "front_right_wheel", "rear_left_wheel", "rear_right_wheel"}) {
    EXPECT_TRUE(is_a(wheel, "Wheel")) << wheel;
    EXPECT_TRUE(is_a(wheel, "InternalSystemComponent")) << wheel;
    EXPECT_TRUE(is_a(wheel, "HardwareComponent")) << wheel;
    EXPECT_TRUE(is_a(wheel, "Component")) << wheel;
    EXPECT_FALSE(is_a(wheel, "ExternalDevice")) << wheel;
  }
  EXPECT_EQ(subjects(rdf("type"), j("Wheel")).size(), 4u);
  EXPECT_EQ(inferred_by(j("Wheel"), rdfs("subClassOf"), j("Component")), "scm-sco");
  // A wheel the ontology says nothing else about is a component by the taxonomy alone (the
  // named wheels are also ones by the range of is_connected_to, which may be found first).
  store_.add(Graph::kLive, Triple{j("spare_wheel"), rdf("type"), j("Wheel")});
  reasoner_.materialise();
  EXPECT_TRUE(is_a("spare_wheel", "Component"));
  EXPECT_EQ(inferred_by(j("spare_wheel"), rdf("type"), j("Component")), "cax-sco");
  // Two classifications meet in one class: the lidar is a sensor and an external device.
  EXPECT_TRUE(is_a("lidar", "Sensor"));
  EXPECT_TRUE(is_a("lidar", "ExternalDevice"));
  EXPECT_TRUE(holds(j("Lidar"), rdfs("subClassOf"), j("Component")));
  EXPECT_EQ(inferred_by(j("Lidar"), rdfs("subClassOf"), j("Component")), "scm-sco");
}

TEST_F(JackalOntology, ConnectionsHoldInBothDirections) {
  const auto asserted =
      store_.match(Graph::kAsserted, TriplePattern{kAnyTerm, j("is_connected_to"), kAnyTerm});
  ASSERT_GE(asserted.size(), 20u);
  for (const Triple& t : asserted) {
    EXPECT_TRUE(holds(t.o, t.p, t.s)) << text(t.o) << " -> " << text(t.s);
    EXPECT_NE(t.s, t.o) << "is_connected_to is irreflexive";
    if (!store_.contains(Graph::kAsserted, Triple{t.o, t.p, t.s})) {
      EXPECT_EQ(inferred_by(t.o, t.p, t.s), "prp-symp");
    }
  }
  EXPECT_TRUE(holds("mcu", "is_connected_to", "battery"));
}

TEST_F(JackalOntology, LinksCloseConnectionsTransitively) {
  // front_left_wheel - left_motor - chassis - battery: no direct connection.
  EXPECT_FALSE(holds("front_left_wheel", "is_connected_to", "battery"));
  EXPECT_TRUE(holds("front_left_wheel", "is_linked_to", "battery"));
  EXPECT_TRUE(holds("battery", "is_linked_to", "front_left_wheel"));
  EXPECT_EQ(inferred_by(j("front_left_wheel"), j("is_linked_to"), j("battery")), "prp-trp");
  // Every hardware component of the robot is linked to the battery.
  for (const char* c : {"rear_right_wheel", "right_encoder", "imu", "lidar", "depth_camera",
                        "left_motor_driver", "computer", "tyre_deflating_device"}) {
    EXPECT_TRUE(holds(c, "is_linked_to", "battery")) << c;
  }
  // Mereology is transitive too.
  EXPECT_TRUE(holds("front_right_tyre", "is_part_of", "jackal"));
  EXPECT_TRUE(holds("jackal", "has_part", "front_right_tyre"));
}

TEST_F(JackalOntology, EachWheelIsDrivenByTheMotorOfItsSide) {
  EXPECT_EQ(objects(j("front_left_wheel"), j("is_driven_by")), std::set<TermId>{j("left_motor")});
  EXPECT_EQ(objects(j("rear_left_wheel"), j("is_driven_by")), std::set<TermId>{j("left_motor")});
  EXPECT_EQ(objects(j("front_right_wheel"), j("is_driven_by")), std::set<TermId>{j("right_motor")});
  EXPECT_EQ(objects(j("rear_right_wheel"), j("is_driven_by")), std::set<TermId>{j("right_motor")});
  EXPECT_TRUE(holds(j("is_driven_by"), rdf("type"), owl("FunctionalProperty")));
}

// What a rule concludes from live readings (causes_high_temp_to) brings the abstract relation
// (may_cause_high_temp_to, by sub-property) and the kind of both states (by the may_ property's
// domain and range) with it.
TEST_F(JackalOntology, ARuleConclusionBringsTheMayRelationAndTheStateKinds) {
  EXPECT_FALSE(
      holds("front_right_wheel_Degraded", "may_cause_high_temp_to", "right_motor_Degraded"));
  EXPECT_FALSE(is_a("right_motor_Degraded", "HighTemperatureState"));
  // causes_high_temp_to inherits its domain and range.
  EXPECT_TRUE(holds(j("causes_high_temp_to"), rdfs("domain"), j("HeatCausingState")));
  EXPECT_EQ(inferred_by(j("causes_high_temp_to"), rdfs("domain"), j("HeatCausingState")),
            "scm-dom2");

  store_.add(Graph::kLive, Triple{j("front_right_wheel_Degraded"), j("causes_high_temp_to"),
                                  j("right_motor_Degraded")});
  reasoner_.materialise();

  EXPECT_TRUE(
      holds("front_right_wheel_Degraded", "may_cause_high_temp_to", "right_motor_Degraded"));
  EXPECT_EQ(inferred_by(j("front_right_wheel_Degraded"), j("may_cause_high_temp_to"),
                        j("right_motor_Degraded")),
            "prp-spo1");
  EXPECT_TRUE(holds("front_right_wheel_Degraded", "may_affect_state", "right_motor_Degraded"));
  EXPECT_TRUE(is_a("front_right_wheel_Degraded", "HeatCausingState"));
  EXPECT_TRUE(is_a("right_motor_Degraded", "HighTemperatureState"));
  EXPECT_EQ(inferred_by(j("right_motor_Degraded"), rdf("type"), j("HighTemperatureState")),
            "prp-rng");
  // The states keep their own kinds.
  EXPECT_TRUE(is_a("right_motor_Degraded", "MotorState"));
  EXPECT_TRUE(is_a("right_motor_Degraded", "DegradedState"));
}

TEST_F(JackalOntology, AFailureMaySpreadAlongPowerAndControl) {
  // battery -> mcu -> left motor driver -> left motor -> front left wheel, all asserted one hop
  // at a time as may_cause_failure_of; may_affect_state is their transitive super-property.
  EXPECT_FALSE(holds("battery_Failed", "may_cause_failure_of", "front_left_wheel_Failed"));
  EXPECT_TRUE(holds("battery_Failed", "may_affect_state", "front_left_wheel_Failed"));
  EXPECT_TRUE(holds("battery_Failed", "may_affect_state", "node_move_base_Failed"));
  EXPECT_TRUE(holds("imu_Failed", "may_affect_state", "node_move_base_Degraded"));
  EXPECT_FALSE(holds("lidar_Failed", "may_affect_state", "battery_Failed"));
  EXPECT_TRUE(is_a("mcu_Failed", "FailedState"));
}

TEST_F(JackalOntology, EveryComponentHasOneAutomatonOfThreeStatesAndFourArcs) {
  std::size_t automata = 0;
  for (const char* kind : {"Wheel", "Motor", "MotorDriver", "Encoder", "IMU", "Lidar",
                           "DepthCamera", "Battery", "MCU", "Computer"}) {
    const auto components = subjects(rdf("type"), j(kind));
    ASSERT_FALSE(components.empty()) << kind;
    for (TermId c : components) {
      const auto automaton = objects(c, j("has_diagnosis_automaton"));
      ASSERT_EQ(automaton.size(), 1u) << text(c);
      ++automata;
      const TermId a = *automaton.begin();
      const auto states = objects(a, j("has_state"));
      ASSERT_EQ(states.size(), 3u) << text(c);
      std::set<TermId> kinds;
      for (TermId s : states) {
        EXPECT_EQ(objects(s, j("is_state_of")), std::set<TermId>{a});
        for (const char* k : {"NominalState", "DegradedState", "FailedState"}) {
          if (holds(s, rdf("type"), j(k))) kinds.insert(j(k));
        }
      }
      EXPECT_EQ(kinds.size(), 3u) << text(c) << ": one state of each kind";
      EXPECT_TRUE(
          holds(*objects(a, j("has_initial_state")).begin(), rdf("type"), j("NominalState")));
      const auto arcs = objects(a, j("has_transition"));
      EXPECT_EQ(arcs.size(), 4u) << text(c);
      for (TermId arc : arcs) {
        const auto from = objects(arc, j("from_state"));
        const auto to = objects(arc, j("to_state"));
        ASSERT_EQ(from.size(), 1u);
        ASSERT_EQ(to.size(), 1u);
        EXPECT_TRUE(states.count(*from.begin()) && states.count(*to.begin()))
            << text(arc) << " stays within its automaton";
        EXPECT_NE(*from.begin(), *to.begin());
      }
    }
  }
  EXPECT_EQ(automata, 16u);
}

TEST_F(JackalOntology, TheFiveFaultModesAffectTheirComponentsAndShowOnTopics) {
  // sim/faults.cc names the fault types; each is one fault mode.
  const std::map<std::string, std::pair<std::string, std::string>> faults = {
      {"lidar_loss", {"lidar", "topic_scan"}},
      {"imu_loss", {"imu", "topic_imu_data"}},
      {"odometry_drift", {"left_encoder", "topic_jackal_velocity_controller_odom"}},
      {"deflated_tyre", {"front_right_wheel", "topic_feedback"}},
      {"unseen_obstacle", {"node_move_base", "topic_move_base_status"}}};
  const auto modes = subjects(rdf("type"), j("FaultMode"));
  ASSERT_EQ(modes.size(), 5u);
  std::set<std::string> types;
  for (TermId mode : modes) {
    const auto type = objects(mode, j("has_fault_type"));
    ASSERT_EQ(type.size(), 1u) << text(mode);
    const std::string name = text(*type.begin());
    types.insert(name);
    ASSERT_TRUE(faults.count(name)) << name;
    const auto& [component, topic] = faults.at(name);
    EXPECT_TRUE(holds(mode, j("affects"), j(component))) << name;
    EXPECT_TRUE(holds(j(component), j("is_affected_by"), mode)) << name;
    EXPECT_TRUE(holds(mode, j("is_shown_on"), j(topic))) << name;
    EXPECT_TRUE(holds(j(topic), j("shows"), mode)) << name;
    // The state it leads to belongs to the automaton of the component it affects.
    const auto state = objects(mode, j("leads_to_state"));
    ASSERT_EQ(state.size(), 1u);
    EXPECT_EQ(objects(*state.begin(), j("is_state_of")),
              objects(j(component), j("has_diagnosis_automaton")))
        << name;
  }
  EXPECT_EQ(types.size(), 5u);
}

TEST_F(JackalOntology, TheDeflatedTyreAffectsTheFrontRightWheel) {
  EXPECT_TRUE(is_a("deflated_front_right_tyre", "DeflatedTyreFault"));
  EXPECT_TRUE(is_a("deflated_front_right_tyre", "FaultMode"));
  EXPECT_TRUE(holds("deflated_front_right_tyre", "affects", "front_right_wheel"));
  EXPECT_TRUE(holds("front_right_wheel", "is_affected_by", "deflated_front_right_tyre"));
  EXPECT_EQ(
      inferred_by(j("front_right_wheel"), j("is_affected_by"), j("deflated_front_right_tyre")),
      "prp-inv1");
  EXPECT_FALSE(holds("deflated_front_right_tyre", "affects", "front_left_wheel"));
  EXPECT_TRUE(holds("deflated_front_right_tyre", "is_caused_by", "tyre_deflating_device"));
  EXPECT_TRUE(holds("front_right_wheel_Nominal_to_Degraded", "is_triggered_by",
                    "deflated_front_right_tyre"));
  EXPECT_TRUE(
      holds("deflated_front_right_tyre", "triggers", "front_right_wheel_Nominal_to_Degraded"));
}

// Each live reading property is functional (one value per message) and its domain is a kind of
// Observation, so a reading lives on its own observation individual and a new one never gives
// an old individual a second value. (Each data property is its own sub-property: scm-dp.)
TEST_F(JackalOntology, ReadingsAreFunctionalPropertiesOfObservations) {
  auto readings = subjects(rdfs("subPropertyOf"), j("has_live_value"));
  EXPECT_EQ(readings.erase(j("has_live_value")), 1u);
  ASSERT_GE(readings.size(), 25u);
  EXPECT_TRUE(readings.count(j("has_feedback_l_m_temperature")));
  for (TermId p : readings) {
    EXPECT_TRUE(holds(p, rdf("type"), owl("DatatypeProperty"))) << text(p);
    EXPECT_TRUE(holds(p, rdf("type"), owl("FunctionalProperty"))) << text(p);
    EXPECT_TRUE(holds(p, rdfs("domain"), j("Observation"))) << text(p);
  }
  for (TermId p : subjects(rdfs("subPropertyOf"), j("has_reference_value"))) {
    if (p == j("has_reference_value")) continue;
    EXPECT_TRUE(holds(p, rdf("type"), owl("FunctionalProperty"))) << text(p);
    EXPECT_EQ(text(p).rfind(kJackal + "has_REF_", 0), 0u) << text(p);
  }
  EXPECT_TRUE(
      holds(j("has_REF_left_motor_temperature"), rdfs("subPropertyOf"), j("has_reference_value")));
}

TEST_F(JackalOntology, StreamedReadingsTypeTheirObservations) {
  const Term stamp = Term::iri(kJackal + "has_stamp_ns");
  const Term temperature = Term::iri(kJackal + "has_feedback_r_m_temperature");
  for (int i = 0; i < 3; ++i) {
    const Term obs =
        Term::iri(std::string(kJackal).append("obs_feedback_").append(std::to_string(i)));
    store_.add(Graph::kLive, obs, stamp,
               Term::literal(std::to_string(36000000000LL + 20000000LL * i), kXsdInteger));
    store_.add(Graph::kLive, obs, temperature,
               Term::literal(std::to_string(31 + i).append(".5"), kXsdDouble));
  }
  reasoner_.materialise();
  for (int i = 0; i < 3; ++i) {
    const std::string obs = std::string("obs_feedback_").append(std::to_string(i));
    EXPECT_TRUE(is_a(obs, "FeedbackObservation")) << obs;
    EXPECT_TRUE(is_a(obs, "Observation")) << obs;
    EXPECT_FALSE(is_a(obs, "Component")) << obs;
    EXPECT_EQ(objects(j(obs), j("has_feedback_r_m_temperature")).size(), 1u);
  }
  // Dropping the live graph withdraws what followed from it.
  store_.clear(Graph::kLive);
  reasoner_.materialise();
  EXPECT_FALSE(is_a("obs_feedback_0", "Observation"));
}

TEST_F(JackalOntology, DeclaresTheComponentKindsDisjoint) {
  std::set<TermId> disjoint;
  for (TermId axiom : subjects(rdf("type"), owl("AllDisjointClasses"))) {
    const auto members = objects(axiom, owl("members"));
    ASSERT_EQ(members.size(), 1u);
    const auto classes = list(*members.begin());
    if (std::find(classes.begin(), classes.end(), j("Wheel")) != classes.end()) {
      disjoint.insert(classes.begin(), classes.end());
    }
  }
  for (const char* kind :
       {"Wheel", "Tyre", "Motor", "MotorDriver", "Encoder", "IMU", "Battery", "MCU", "Computer",
        "Lidar", "DepthCamera", "TyreDeflatingDevice", "AddedWeight"}) {
    EXPECT_TRUE(disjoint.count(j(kind))) << kind;
  }
  EXPECT_TRUE(holds(j("LidarLossFault"), owl("disjointWith"), j("ImuLossFault")));
}

// The project's reasoner agrees with Konclude (the kb.JackalOntologyKonclude* tests): the
// ontology and a stream of readings are consistent; a wheel typed as a motor, or one message
// with two temperatures, is not — and the clash names its facts.
TEST_F(JackalOntology, IsConsistentForTheProjectsReasonerAndStaysSoWithReadings) {
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
  const Term temperature = Term::iri(kJackal + "has_feedback_l_m_temperature");
  std::vector<Triple> readings;
  for (int i = 0; i < 50; ++i) {
    const TermId obs = store_.intern(
        Term::iri(std::string(kJackal).append("obs_stream_").append(std::to_string(i))));
    readings.push_back({obs, store_.intern(temperature),
                        store_.intern(Term::literal(std::to_string(30 + i % 7), kXsdDouble))});
  }
  reasoner_.add(Graph::kLive, readings);
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
}

TEST_F(JackalOntology, AWheelTypedAsAMotorIsAClashNamingItsFacts) {
  const Triple motor{j("front_left_wheel"), rdf("type"), j("Motor")};
  reasoner_.add(Graph::kAsserted, {motor});
  ASSERT_FALSE(reasoner_.inconsistencies().empty());
  bool named = false;
  for (const Inconsistency& clash : reasoner_.inconsistencies()) {
    named |= std::find(clash.facts.begin(), clash.facts.end(), motor) != clash.facts.end();
  }
  EXPECT_TRUE(named);
  reasoner_.remove(Graph::kAsserted, {motor});
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
}

TEST_F(JackalOntology, TwoTemperaturesInOneMessageClash) {
  const TermId obs = j("obs_double");
  const TermId temperature = j("has_feedback_l_m_temperature");
  reasoner_.add(Graph::kLive,
                {{obs, temperature, store_.intern(Term::literal("31.5", kXsdDouble))},
                 {obs, temperature, store_.intern(Term::literal("32.5", kXsdDouble))}});
  ASSERT_EQ(reasoner_.inconsistencies().size(), 1u);
  EXPECT_EQ(reasoner_.inconsistencies().front().rule, "dt-diff");
}

}  // namespace
}  // namespace faultbench::kb
