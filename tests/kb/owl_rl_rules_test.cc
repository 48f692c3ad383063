// Each family of OWL 2 RL rules beyond the first sixteen (the list rules among them), and each
// kind of inconsistency, on small hand-worked ontologies written as Turtle.
#include "kb/internal/owl_rl_rules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "kb/rdf_io.h"
#include "kb/reasoner.h"

namespace faultbench::kb {

using internal::owl_rl_list_rules;

namespace {

const std::string kPrefixes =
    "@prefix ex: <http://example.org/robot#> .\n"
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";

class OwlRlRules : public ::testing::Test {
 protected:
  // Loads the Turtle (prefixes ex, owl, rdf, rdfs, xsd predeclared) and materialises.
  void reason(const std::string& turtle) {
    read_rdf_string(store_, Graph::kAsserted, kPrefixes + turtle, RdfSyntax::kTurtle, "test.ttl",
                    "http://example.org/");
    reasoner_.materialise();
  }
  // A term written as ex:x, owl:x, rdf:x, rdfs:x.
  TermId id(const std::string& curie) {
    const std::size_t colon = curie.find(':');
    const std::string prefix = curie.substr(0, colon), local = curie.substr(colon + 1);
    std::string ns = "http://example.org/robot#";
    if (prefix == "owl") ns = "http://www.w3.org/2002/07/owl#";
    if (prefix == "rdf") ns = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
    if (prefix == "rdfs") ns = "http://www.w3.org/2000/01/rdf-schema#";
    if (prefix == "xsd") ns = "http://www.w3.org/2001/XMLSchema#";
    return store_.intern(Term::iri(ns + local));
  }
  Triple t(const std::string& s, const std::string& p, const std::string& o) {
    return {id(s), id(p), id(o)};
  }
  bool inferred(const Triple& triple) const { return store_.contains(Graph::kInferred, triple); }
  std::string rule_of(const Triple& triple) const {
    const Explanation* why = reasoner_.explain(triple);
    return why == nullptr ? "(none)" : why->rule;
  }
  // The names of the rules of the inconsistencies found.
  std::multiset<std::string> clashes() const {
    std::multiset<std::string> names;
    for (const Inconsistency& i : reasoner_.inconsistencies()) names.insert(i.rule);
    return names;
  }

  Store store_;
  Reasoner reasoner_{store_};
};

TEST_F(OwlRlRules, FunctionalAndInverseFunctionalPropertiesMakeIndividualsTheSame) {
  reason(R"(
    ex:drives a owl:FunctionalProperty .
    ex:serial a owl:InverseFunctionalProperty .
    ex:driver1 ex:drives ex:left_motor, ex:motor_A .
    ex:imu1 ex:serial ex:s42 . ex:imu_base ex:serial ex:s42 .
  )");
  EXPECT_TRUE(inferred(t("ex:left_motor", "owl:sameAs", "ex:motor_A")));
  EXPECT_TRUE(inferred(t("ex:motor_A", "owl:sameAs", "ex:left_motor")));
  EXPECT_EQ(rule_of(t("ex:left_motor", "owl:sameAs", "ex:motor_A")), "prp-fp");
  EXPECT_TRUE(inferred(t("ex:imu1", "owl:sameAs", "ex:imu_base")));
  EXPECT_EQ(rule_of(t("ex:imu1", "owl:sameAs", "ex:imu_base")), "prp-ifp");
  // eq-ref stays implicit: no (x owl:sameAs x) is stored.
  EXPECT_FALSE(inferred(t("ex:left_motor", "owl:sameAs", "ex:left_motor")));
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
}

TEST_F(OwlRlRules, SameAsIsSymmetricTransitiveAndReplacesInEveryPosition) {
  reason(R"(
    ex:a owl:sameAs ex:b . ex:b owl:sameAs ex:c .
    ex:a ex:feeds ex:mcu .
    ex:robot ex:has_part ex:c .
    ex:feeds owl:sameAs ex:powers .
  )");
  EXPECT_TRUE(inferred(t("ex:b", "owl:sameAs", "ex:a")));
  EXPECT_EQ(rule_of(t("ex:b", "owl:sameAs", "ex:a")), "eq-sym");
  EXPECT_TRUE(inferred(t("ex:a", "owl:sameAs", "ex:c")));
  EXPECT_EQ(rule_of(t("ex:a", "owl:sameAs", "ex:c")), "eq-trans");
  EXPECT_TRUE(inferred(t("ex:c", "ex:feeds", "ex:mcu")));
  EXPECT_TRUE(inferred(t("ex:robot", "ex:has_part", "ex:a")));
  EXPECT_EQ(rule_of(t("ex:robot", "ex:has_part", "ex:a")), "eq-rep-o");
  EXPECT_TRUE(inferred(t("ex:a", "ex:powers", "ex:mcu")));
  EXPECT_EQ(rule_of(t("ex:a", "ex:powers", "ex:mcu")), "eq-rep-p");
  EXPECT_TRUE(inferred(t("ex:b", "ex:powers", "ex:mcu")));
  EXPECT_EQ(rule_of(t("ex:b", "ex:feeds", "ex:mcu")), "eq-rep-s");
  EXPECT_FALSE(inferred(t("ex:a", "owl:sameAs", "ex:a")));
}

TEST_F(OwlRlRules, HasValueRestrictionsWorkBothWays) {
  reason(R"(
    ex:LeftSide owl:hasValue ex:left ; owl:onProperty ex:side .
    ex:m1 a ex:LeftSide .
    ex:m2 ex:side ex:left .
  )");
  EXPECT_TRUE(inferred(t("ex:m1", "ex:side", "ex:left")));
  EXPECT_EQ(rule_of(t("ex:m1", "ex:side", "ex:left")), "cls-hv1");
  EXPECT_TRUE(inferred(t("ex:m2", "rdf:type", "ex:LeftSide")));
  EXPECT_EQ(rule_of(t("ex:m2", "rdf:type", "ex:LeftSide")), "cls-hv2");
}

TEST_F(OwlRlRules, SomeAndAllValuesFromRestrictions) {
  reason(R"(
    ex:HasHotMotor owl:someValuesFrom ex:HotMotor ; owl:onProperty ex:has_motor .
    ex:HasAnyPart owl:someValuesFrom owl:Thing ; owl:onProperty ex:has_part .
    ex:AllWheelsRubber owl:allValuesFrom ex:Rubber ; owl:onProperty ex:has_wheel .
    ex:jackal ex:has_motor ex:m1 . ex:m1 a ex:HotMotor .
    ex:husky ex:has_motor ex:m2 .
    ex:jackal ex:has_part ex:lidar .
    ex:jackal a ex:AllWheelsRubber ; ex:has_wheel ex:w1 .
  )");
  EXPECT_TRUE(inferred(t("ex:jackal", "rdf:type", "ex:HasHotMotor")));
  EXPECT_EQ(rule_of(t("ex:jackal", "rdf:type", "ex:HasHotMotor")), "cls-svf1");
  EXPECT_FALSE(inferred(t("ex:husky", "rdf:type", "ex:HasHotMotor")));  // m2 is not hot
  EXPECT_TRUE(inferred(t("ex:jackal", "rdf:type", "ex:HasAnyPart")));
  EXPECT_EQ(rule_of(t("ex:jackal", "rdf:type", "ex:HasAnyPart")), "cls-svf2");
  EXPECT_TRUE(inferred(t("ex:w1", "rdf:type", "ex:Rubber")));
  EXPECT_EQ(rule_of(t("ex:w1", "rdf:type", "ex:Rubber")), "cls-avf");
}

// Each kind of inconsistency, reported with exactly the facts that cause it.
TEST_F(OwlRlRules, DisjointClassesClash) {
  reason(R"(
    ex:Motor owl:disjointWith ex:Sensor .
    ex:m1 a ex:Motor . ex:Encoder rdfs:subClassOf ex:Sensor . ex:m1 a ex:Encoder .
  )");
  ASSERT_EQ(reasoner_.inconsistencies().size(), 1u);
  const Inconsistency& clash = reasoner_.inconsistencies()[0];
  EXPECT_EQ(clash.rule, "cax-dw");
  EXPECT_EQ(
      std::set<Triple>(clash.facts.begin(), clash.facts.end()),
      (std::set<Triple>{t("ex:Motor", "owl:disjointWith", "ex:Sensor"),
                        t("ex:m1", "rdf:type", "ex:Motor"), t("ex:m1", "rdf:type", "ex:Sensor")}));
  // The inferred fact among them is itself explained.
  EXPECT_EQ(rule_of(t("ex:m1", "rdf:type", "ex:Sensor")), "cax-sco");
}

TEST_F(OwlRlRules, AllDisjointClassesClashPairwise) {
  reason(R"(
    [] a owl:AllDisjointClasses ; owl:members ( ex:Wheel ex:Motor ex:Lidar ) .
    ex:x a ex:Wheel , ex:Lidar .
    ex:y a ex:Motor .
  )");
  ASSERT_EQ(clashes(), (std::multiset<std::string>{"cax-adc"}));
  const Inconsistency& clash = reasoner_.inconsistencies()[0];
  EXPECT_EQ(clash.facts.size(), 4u);  // the axiom's type and members triples, x's two types
  const std::set<Triple> facts(clash.facts.begin(), clash.facts.end());
  EXPECT_EQ(facts.count(t("ex:x", "rdf:type", "ex:Wheel")), 1u);
  EXPECT_EQ(facts.count(t("ex:x", "rdf:type", "ex:Lidar")), 1u);
}

TEST_F(OwlRlRules, PropertyCharacteristicsClash) {
  reason(R"(
    ex:is_connected_to owl:propertyDisjointWith ex:is_isolated_from .
    ex:a ex:is_connected_to ex:b . ex:a ex:is_isolated_from ex:b .
    ex:powers a owl:IrreflexiveProperty . ex:battery ex:powers ex:battery .
    ex:drives a owl:AsymmetricProperty . ex:d1 ex:drives ex:m1 . ex:m1 ex:drives ex:d1 .
  )");
  EXPECT_EQ(clashes(), (std::multiset<std::string>{"prp-asyp", "prp-irp", "prp-pdw"}));
  for (const Inconsistency& clash : reasoner_.inconsistencies()) {
    if (clash.rule == "prp-irp") {
      EXPECT_EQ(std::set<Triple>(clash.facts.begin(), clash.facts.end()),
                (std::set<Triple>{t("ex:battery", "ex:powers", "ex:battery"),
                                  t("ex:powers", "rdf:type", "owl:IrreflexiveProperty")}));
    }
    const std::set<Triple> facts(clash.facts.begin(), clash.facts.end());
    if (clash.rule == "prp-asyp") {
      EXPECT_EQ(facts, (std::set<Triple>{t("ex:drives", "rdf:type", "owl:AsymmetricProperty"),
                                         t("ex:d1", "ex:drives", "ex:m1"),
                                         t("ex:m1", "ex:drives", "ex:d1")}));
    }
    if (clash.rule == "prp-pdw") {
      EXPECT_EQ(facts, (std::set<Triple>{t("ex:is_connected_to", "owl:propertyDisjointWith",
                                           "ex:is_isolated_from"),
                                         t("ex:a", "ex:is_connected_to", "ex:b"),
                                         t("ex:a", "ex:is_isolated_from", "ex:b")}));
    }
  }
}

TEST_F(OwlRlRules, NothingAndDifferentIndividualsClash) {
  reason(R"(
    ex:Broken rdfs:subClassOf owl:Nothing . ex:z a ex:Broken .
    ex:a owl:sameAs ex:b . ex:b owl:differentFrom ex:a .
    ex:c owl:differentFrom ex:c .
    [] a owl:AllDifferent ; owl:members ( ex:p ex:q ) .
    [] a owl:AllDifferent ; owl:distinctMembers ( ex:r ex:s ) .
    ex:p owl:sameAs ex:q . ex:s owl:sameAs ex:r .
  )");
  // eq-diff1 five times: (b sameAs a, b differentFrom a) through eq-sym, (a differentFrom a)
  // and (b differentFrom b) through eq-rep-s/o, each against the implicit (x sameAs x), and c.
  EXPECT_EQ(clashes(),
            (std::multiset<std::string>{"cls-nothing2", "eq-diff1", "eq-diff1", "eq-diff1",
                                        "eq-diff1", "eq-diff1", "eq-diff2", "eq-diff3"}));
  const Inconsistency self{"eq-diff1", {t("ex:c", "owl:differentFrom", "ex:c")}};
  const Inconsistency derived{"eq-diff1", {t("ex:a", "owl:differentFrom", "ex:a")}};
  const auto& all = reasoner_.inconsistencies();
  EXPECT_NE(std::find(all.begin(), all.end(), self), all.end());
  EXPECT_NE(std::find(all.begin(), all.end(), derived), all.end());
  EXPECT_EQ(rule_of(t("ex:a", "owl:differentFrom", "ex:a")).substr(0, 6), "eq-rep");
  for (const Inconsistency& clash : reasoner_.inconsistencies()) {
    if (clash.rule == "cls-nothing2") {
      EXPECT_EQ(clash.facts, (std::vector<Triple>{t("ex:z", "rdf:type", "owl:Nothing")}));
    }
    const std::set<Triple> facts(clash.facts.begin(), clash.facts.end());
    if (clash.rule == "eq-diff2") {
      // The axiom's type and members triples, and the sameAs between two members.
      EXPECT_EQ(facts.size(), 3u);
      EXPECT_EQ(facts.count(t("ex:p", "owl:sameAs", "ex:q")), 1u);
    }
    if (clash.rule == "eq-diff3") {
      EXPECT_EQ(facts.size(), 3u);
      EXPECT_EQ(facts.count(t("ex:r", "owl:sameAs", "ex:s")), 1u);  // by eq-sym
      EXPECT_EQ(rule_of(t("ex:r", "owl:sameAs", "ex:s")), "eq-sym");
    }
  }
}

TEST_F(OwlRlRules, AFunctionalDataPropertyWithTwoValuesClashes) {
  reason(R"(
    ex:has_temperature a owl:FunctionalProperty .
    ex:m1 ex:has_temperature "41.5"^^xsd:double , "41.50"^^xsd:double .
    ex:m2 ex:has_temperature "40.0"^^xsd:double , "42.0"^^xsd:double .
  )");
  // 41.5 and 41.50 are one value: no clash for m1; m2 has two values.
  ASSERT_EQ(clashes(), (std::multiset<std::string>{"dt-diff"}));
  const Inconsistency& clash = reasoner_.inconsistencies()[0];
  const std::set<Triple> facts(clash.facts.begin(), clash.facts.end());
  EXPECT_EQ(facts, (std::set<Triple>{t("ex:has_temperature", "rdf:type", "owl:FunctionalProperty"),
                                     {id("ex:m2"), id("ex:has_temperature"),
                                      store_.intern(Term::literal("40.0", kXsdDouble))},
                                     {id("ex:m2"), id("ex:has_temperature"),
                                      store_.intern(Term::literal("42.0", kXsdDouble))}}));
  // No sameAs between literals is stored.
  for (const Triple& x : store_.triples(Graph::kInferred)) EXPECT_FALSE(is_literal_id(x.s));
}

TEST_F(OwlRlRules, AnIllTypedLiteralClashes) {
  reason(R"(
    ex:m1 ex:has_temperature "abc"^^xsd:double .
    ex:m1 ex:has_speed "1.5"^^xsd:double ; ex:ok "true"^^xsd:boolean ; ex:bad "yes"^^xsd:boolean .
  )");
  ASSERT_EQ(clashes(), (std::multiset<std::string>{"dt-not-type", "dt-not-type"}));
  std::set<TermId> literals;
  for (const Inconsistency& clash : reasoner_.inconsistencies()) {
    ASSERT_EQ(clash.facts.size(), 1u);
    literals.insert(clash.facts[0].o);
  }
  EXPECT_EQ(literals, (std::set<TermId>{store_.intern(Term::literal("abc", kXsdDouble)),
                                        store_.intern(Term::literal("yes", kXsdBoolean))}));
}

// Beyond numbers and booleans: a 29 February of a year that is no leap year, a dateTimeStamp
// without its timezone, an odd number of hex digits, a string with a control character.
TEST_F(OwlRlRules, IllTypedDatesBinariesAndStringsClash) {
  reason(R"(
    ex:r1 ex:at "2024-02-29T10:00:00Z"^^xsd:dateTime , "2023-02-29T10:00:00Z"^^xsd:dateTime ;
          ex:stamped "2024-02-29T10:00:00"^^xsd:dateTimeStamp ;
          ex:raw "0FB7"^^xsd:hexBinary , "0FB"^^xsd:hexBinary ;
          ex:note "tab\tis fine"^^xsd:string , "bell\u0007"^^xsd:string ;
          ex:uri "not checked"^^xsd:anyURI .
  )");
  std::set<std::string> ill;
  for (const Inconsistency& clash : reasoner_.inconsistencies()) {
    ASSERT_EQ(clash.rule, "dt-not-type");
    ill.insert(store_.dictionary().term(clash.facts.at(0).o).value);
  }
  EXPECT_EQ(
      ill, (std::set<std::string>{"2023-02-29T10:00:00Z", "2024-02-29T10:00:00", "0FB", "bell\a"}));
}

TEST_F(OwlRlRules, IntersectionsAndUnionsClassifyBothWays) {
  reason(R"(
    ex:DriveMotor owl:intersectionOf ( ex:Motor ex:Driven ) .
    ex:Actuator owl:unionOf ( ex:Motor ex:Servo ) .
    ex:m1 a ex:Motor , ex:Driven .
    ex:m2 a ex:DriveMotor .
    ex:s1 a ex:Servo .
    ex:m3 a ex:Motor .
  )");
  EXPECT_TRUE(inferred(t("ex:m1", "rdf:type", "ex:DriveMotor")));  // every member's type
  EXPECT_EQ(rule_of(t("ex:m1", "rdf:type", "ex:DriveMotor")), "cls-int1");
  EXPECT_FALSE(inferred(t("ex:m3", "rdf:type", "ex:DriveMotor")));  // one member is not enough
  EXPECT_TRUE(inferred(t("ex:m2", "rdf:type", "ex:Motor")));        // and back to each member
  EXPECT_TRUE(inferred(t("ex:m2", "rdf:type", "ex:Driven")));
  EXPECT_EQ(rule_of(t("ex:m2", "rdf:type", "ex:Driven")), "cls-int2");
  EXPECT_TRUE(inferred(t("ex:s1", "rdf:type", "ex:Actuator")));
  EXPECT_EQ(rule_of(t("ex:s1", "rdf:type", "ex:Actuator")), "cls-uni");
  EXPECT_TRUE(inferred(t("ex:m3", "rdf:type", "ex:Actuator")));
  // The schema: an intersection is a subclass of each member, each member of a union a subclass.
  EXPECT_EQ(rule_of(t("ex:DriveMotor", "rdfs:subClassOf", "ex:Driven")), "scm-int");
  EXPECT_EQ(rule_of(t("ex:Servo", "rdfs:subClassOf", "ex:Actuator")), "scm-uni");
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
}

TEST_F(OwlRlRules, AComplementClashes) {
  reason(R"(
    ex:Healthy owl:complementOf ex:Faulty .
    ex:Overheating rdfs:subClassOf ex:Faulty .
    ex:m1 a ex:Healthy , ex:Overheating .
    ex:m2 a ex:Healthy .
  )");
  ASSERT_EQ(clashes(), (std::multiset<std::string>{"cls-com"}));
  const std::set<Triple> facts(reasoner_.inconsistencies()[0].facts.begin(),
                               reasoner_.inconsistencies()[0].facts.end());
  EXPECT_EQ(facts.count(t("ex:m1", "rdf:type", "ex:Faulty")), 1u);
}

TEST_F(OwlRlRules, AtMostOneValueMakesTwoValuesTheSameAndAtMostNoneClashes) {
  reason(R"(
    ex:OneMount owl:maxCardinality "1"^^xsd:nonNegativeInteger ; owl:onProperty ex:mount .
    ex:NoMount owl:maxCardinality "0"^^xsd:nonNegativeInteger ; owl:onProperty ex:mount .
    ex:OneWheel owl:maxQualifiedCardinality "1"^^xsd:nonNegativeInteger ;
      owl:onProperty ex:part ; owl:onClass ex:Wheel .
    ex:OnePart owl:maxQualifiedCardinality "1"^^xsd:nonNegativeInteger ;
      owl:onProperty ex:holds ; owl:onClass owl:Thing .
    ex:NoLidar owl:maxQualifiedCardinality "0"^^xsd:nonNegativeInteger ;
      owl:onProperty ex:part ; owl:onClass ex:Lidar .
    ex:lidar a ex:OneMount ; ex:mount ex:bracket1 , ex:bracket2 .
    ex:axle a ex:OneWheel ; ex:part ex:w1 , ex:w2 , ex:nut .
    ex:w1 a ex:Wheel . ex:w2 a ex:Wheel .
    ex:box a ex:OnePart ; ex:holds ex:h1 , ex:h2 .
    ex:imu a ex:NoMount ; ex:mount ex:bracket3 .
    ex:base a ex:NoLidar ; ex:part ex:scanner , ex:plate .
    ex:scanner a ex:Lidar .
  )");
  EXPECT_EQ(rule_of(t("ex:bracket1", "owl:sameAs", "ex:bracket2")), "cls-maxc2");
  EXPECT_EQ(rule_of(t("ex:w1", "owl:sameAs", "ex:w2")), "cls-maxqc3");
  EXPECT_FALSE(inferred(t("ex:w1", "owl:sameAs", "ex:nut")));  // the nut is no wheel
  EXPECT_EQ(rule_of(t("ex:h1", "owl:sameAs", "ex:h2")), "cls-maxqc4");
  EXPECT_EQ(clashes(), (std::multiset<std::string>{"cls-maxc1", "cls-maxqc1"}));
}

TEST_F(OwlRlRules, PropertyChainsAndKeys) {
  reason(R"(
    ex:drives_wheel_of owl:propertyChainAxiom ( ex:drives ex:part_of ) .
    ex:three owl:propertyChainAxiom ( ex:a ex:b ex:c ) .
    ex:Wheel owl:hasKey ( ex:side ex:axle ) .
    ex:motor ex:drives ex:w ; ex:a ex:n1 . ex:w ex:part_of ex:jackal .
    ex:n1 ex:b ex:n2 . ex:n2 ex:c ex:n3 .
    ex:fl a ex:Wheel ; ex:side "left" ; ex:axle ex:front .
    ex:front_left a ex:Wheel ; ex:side "left" ; ex:axle ex:front .
    ex:fr a ex:Wheel ; ex:side "right" ; ex:axle ex:front .
  )");
  EXPECT_EQ(rule_of(t("ex:motor", "ex:drives_wheel_of", "ex:jackal")), "prp-spo2");
  EXPECT_EQ(rule_of(t("ex:motor", "ex:three", "ex:n3")), "prp-spo2");
  EXPECT_EQ(rule_of(t("ex:fl", "owl:sameAs", "ex:front_left")), "prp-key");
  EXPECT_FALSE(inferred(t("ex:fl", "owl:sameAs", "ex:fr")));  // one key differs
}

// The list rules are rebuilt when a list axiom comes or goes, and follow incremental updates of
// the facts they read.
TEST_F(OwlRlRules, AnIntersectionFollowsIncrementalUpdates) {
  reason("ex:DriveMotor owl:intersectionOf ( ex:Motor ex:Driven ) .\n");
  const Triple motor = t("ex:m", "rdf:type", "ex:Motor"),
               driven = t("ex:m", "rdf:type", "ex:Driven");
  const Triple both = t("ex:m", "rdf:type", "ex:DriveMotor");
  reasoner_.add(Graph::kLive, {motor});
  EXPECT_FALSE(inferred(both));
  EXPECT_FALSE(reasoner_.add(Graph::kLive, {driven}).recomputed);
  EXPECT_TRUE(inferred(both));
  reasoner_.remove(Graph::kLive, {motor});
  EXPECT_FALSE(inferred(both));
  const Triple axiom = t("ex:DriveMotor", "owl:intersectionOf", "ex:x");
  EXPECT_TRUE(reasoner_.add(Graph::kAsserted, {axiom}).recomputed);
}

TEST_F(OwlRlRules, ListRulesAreBuiltFromTheStoresLists) {
  Store store;
  read_rdf_string(store, Graph::kAsserted,
                  kPrefixes +
                      "[] a owl:AllDisjointClasses ; owl:members ( ex:A ex:B ex:C ) .\n"
                      "[] a owl:AllDifferent ; owl:members ( ex:x ex:y ) .\n"
                      "[] a owl:AllDifferent ; owl:distinctMembers ( ex:x ex:y ) .\n"
                      "[] a owl:AllDisjointClasses ; owl:members ex:not_a_list .\n"
                      "ex:C owl:intersectionOf ( ex:A ex:B ) . ex:U owl:unionOf ( ex:A ) .\n"
                      "ex:p owl:propertyChainAxiom ( ex:q ex:r ) . ex:A owl:hasKey ( ex:k ) .\n"
                      "ex:Side owl:oneOf ( ex:left ex:right ) .\n"
                      "[] a owl:AllDisjointProperties ; owl:members ( ex:p ex:q ex:r ) .\n",
                  RdfSyntax::kTurtle, "lists.ttl", "http://example.org/");
  std::multiset<std::string> names;
  for (const DatalogRule& r : owl_rl_list_rules(store)) names.insert(r.name);
  EXPECT_EQ(names, (std::multiset<std::string>{
                       "cax-adc", "cax-adc", "cax-adc", "eq-diff2", "eq-diff3", "cls-int1",
                       "cls-int2", "cls-int2", "scm-int", "scm-int", "cls-uni", "scm-uni",
                       "prp-spo2", "prp-key", "cls-oo", "prp-adp", "prp-adp", "prp-adp"}));
}

// The rules with an empty body hold in every closure: owl:Thing and owl:Nothing are classes
// (cls-thing, cls-nothing1), the nine built-in annotation properties are annotation properties
// (prp-ap), the 32 datatypes of OWL 2 RL are datatypes (dt-type1); scm-cls adds five triples
// about the two classes. Nothing else.
TEST_F(OwlRlRules, AnEmptyOntologyHoldsTheAxiomaticTriplesOnly) {
  reason("");
  std::map<std::string, int> by_rule;
  for (const Triple& triple : store_.triples(Graph::kInferred)) ++by_rule[rule_of(triple)];
  EXPECT_EQ(
      by_rule,
      (std::map<std::string, int>{
          {"cls-thing", 1}, {"cls-nothing1", 1}, {"prp-ap", 9}, {"dt-type1", 32}, {"scm-cls", 5}}));
  EXPECT_TRUE(inferred(t("owl:Thing", "rdf:type", "owl:Class")));
  EXPECT_TRUE(inferred(t("owl:Nothing", "rdfs:subClassOf", "owl:Thing")));
  EXPECT_TRUE(inferred(t("rdfs:label", "rdf:type", "owl:AnnotationProperty")));
  EXPECT_TRUE(inferred(t("owl:deprecated", "rdf:type", "owl:AnnotationProperty")));
  EXPECT_TRUE(inferred(t("xsd:dateTimeStamp", "rdf:type", "rdfs:Datatype")));
  EXPECT_TRUE(inferred(t("rdf:PlainLiteral", "rdf:type", "rdfs:Datatype")));
  EXPECT_EQ(reasoner_.explain(t("xsd:int", "rdf:type", "rdfs:Datatype"))->premises.size(), 0u);
  // They are never withdrawn: no removal can take away a rule without premises.
  reasoner_.add(Graph::kLive, {t("ex:m", "rdf:type", "ex:Motor")});
  reasoner_.remove(Graph::kLive, {t("ex:m", "rdf:type", "ex:Motor")});
  EXPECT_TRUE(inferred(t("owl:Thing", "rdf:type", "owl:Class")));
  EXPECT_EQ(store_.size(Graph::kInferred), 48u);
}

// scm-cls, scm-op and scm-dp: each declared class is its own subclass and equivalent, a
// subclass of owl:Thing and a superclass of owl:Nothing, so its members are things; each
// declared property is its own sub-property and equivalent.
TEST_F(OwlRlRules, DeclaredClassesAndPropertiesAreReflexiveAndUnderThing) {
  reason(R"(
    ex:Motor a owl:Class .
    ex:drives a owl:ObjectProperty .
    ex:temperature a owl:DatatypeProperty .
    ex:m a ex:Motor ; ex:drives ex:w ; ex:temperature 41.5 .
  )");
  EXPECT_EQ(rule_of(t("ex:Motor", "rdfs:subClassOf", "ex:Motor")), "scm-cls");
  EXPECT_EQ(rule_of(t("ex:Motor", "owl:equivalentClass", "ex:Motor")), "scm-cls");
  EXPECT_EQ(rule_of(t("ex:Motor", "rdfs:subClassOf", "owl:Thing")), "scm-cls");
  EXPECT_EQ(rule_of(t("owl:Nothing", "rdfs:subClassOf", "ex:Motor")), "scm-cls");
  EXPECT_EQ(rule_of(t("ex:m", "rdf:type", "owl:Thing")), "cax-sco");
  EXPECT_EQ(rule_of(t("ex:drives", "rdfs:subPropertyOf", "ex:drives")), "scm-op");
  EXPECT_EQ(rule_of(t("ex:drives", "owl:equivalentProperty", "ex:drives")), "scm-op");
  EXPECT_EQ(rule_of(t("ex:temperature", "rdfs:subPropertyOf", "ex:temperature")), "scm-dp");
  EXPECT_EQ(rule_of(t("ex:temperature", "owl:equivalentProperty", "ex:temperature")), "scm-dp");
  EXPECT_FALSE(inferred(t("ex:w", "rdf:type", "owl:Thing")));  // w's kind is not declared
  // The reflexive schema triples conclude nothing new, and nothing is explained by itself.
  for (const Triple& triple : store_.triples(Graph::kInferred)) {
    const Explanation* why = reasoner_.explain(triple);
    ASSERT_NE(why, nullptr);
    EXPECT_EQ(std::count(why->premises.begin(), why->premises.end(), triple), 0) << why->rule;
  }
}

// scm-hv, scm-svf1/2, scm-avf1/2: restrictions on one property (or a sub-property) with one
// value, or with values from classes in a subclass relation, are subclasses of each other.
TEST_F(OwlRlRules, RestrictionsFollowTheirPropertiesAndFillersIntoTheHierarchy) {
  reason(R"(
    ex:drives_front rdfs:subPropertyOf ex:drives .
    ex:FrontWheel rdfs:subClassOf ex:Wheel .
    ex:HvFront owl:onProperty ex:drives_front ; owl:hasValue ex:w1 .
    ex:HvAny owl:onProperty ex:drives ; owl:hasValue ex:w1 .
    ex:SomeFront owl:onProperty ex:drives ; owl:someValuesFrom ex:FrontWheel .
    ex:SomeWheel owl:onProperty ex:drives ; owl:someValuesFrom ex:Wheel .
    ex:SomeFrontBy owl:onProperty ex:drives_front ; owl:someValuesFrom ex:Wheel .
    ex:AllFront owl:onProperty ex:drives ; owl:allValuesFrom ex:FrontWheel .
    ex:AllWheel owl:onProperty ex:drives ; owl:allValuesFrom ex:Wheel .
    ex:AllWheelBy owl:onProperty ex:drives_front ; owl:allValuesFrom ex:Wheel .
  )");
  EXPECT_EQ(rule_of(t("ex:HvFront", "rdfs:subClassOf", "ex:HvAny")), "scm-hv");
  EXPECT_FALSE(inferred(t("ex:HvAny", "rdfs:subClassOf", "ex:HvFront")));
  EXPECT_EQ(rule_of(t("ex:SomeFront", "rdfs:subClassOf", "ex:SomeWheel")), "scm-svf1");
  EXPECT_FALSE(inferred(t("ex:SomeWheel", "rdfs:subClassOf", "ex:SomeFront")));
  EXPECT_EQ(rule_of(t("ex:SomeFrontBy", "rdfs:subClassOf", "ex:SomeWheel")), "scm-svf2");
  EXPECT_EQ(rule_of(t("ex:AllFront", "rdfs:subClassOf", "ex:AllWheel")), "scm-avf1");
  // allValuesFrom turns the property hierarchy around: all values along drives are in
  // particular all values along drives_front.
  EXPECT_EQ(rule_of(t("ex:AllWheel", "rdfs:subClassOf", "ex:AllWheelBy")), "scm-avf2");
  EXPECT_FALSE(inferred(t("ex:AllWheelBy", "rdfs:subClassOf", "ex:AllWheel")));
}

TEST_F(OwlRlRules, EquivalentPropertiesShareTheirFactsBothWays) {
  reason(R"(
    ex:drives owl:equivalentProperty ex:powers .
    ex:m1 ex:drives ex:w1 . ex:m2 ex:powers ex:w2 .
  )");
  EXPECT_TRUE(inferred(t("ex:m1", "ex:powers", "ex:w1")));
  EXPECT_TRUE(inferred(t("ex:m2", "ex:drives", "ex:w2")));
  const std::string first = rule_of(t("ex:m1", "ex:powers", "ex:w1"));
  EXPECT_TRUE(first == "prp-eqp1" || first == "prp-spo1") << first;
}

// cls-oo: the members of an enumeration are instances of it.
TEST_F(OwlRlRules, AnEnumerationTypesItsMembers) {
  reason("ex:Side owl:oneOf ( ex:left ex:right ) .\n");
  EXPECT_EQ(rule_of(t("ex:left", "rdf:type", "ex:Side")), "cls-oo");
  EXPECT_EQ(rule_of(t("ex:right", "rdf:type", "ex:Side")), "cls-oo");
  // A new enumeration is a list axiom: the rules are rebuilt.
  EXPECT_TRUE(reasoner_.add(Graph::kAsserted, {t("ex:Axle", "owl:oneOf", "rdf:nil")}).recomputed);
  EXPECT_TRUE(inferred(t("ex:left", "rdf:type", "ex:Side")));
}

// prp-npa1/2 (a negative property assertion contradicted) and prp-adp (two of a set of
// disjoint properties relating the same pair) conclude false.
TEST_F(OwlRlRules, NegativeAssertionsAndDisjointPropertiesClash) {
  reason(R"(
    [] owl:sourceIndividual ex:m1 ; owl:assertionProperty ex:drives ;
       owl:targetIndividual ex:w1 .
    [] owl:sourceIndividual ex:m1 ; owl:assertionProperty ex:temperature ;
       owl:targetValue "99.0"^^xsd:double .
    [] owl:sourceIndividual ex:m2 ; owl:assertionProperty ex:drives ;
       owl:targetIndividual ex:w1 .
    [] a owl:AllDisjointProperties ; owl:members ( ex:left_of ex:right_of ex:above ) .
    ex:m1 ex:drives ex:w1 ; ex:temperature "99.0"^^xsd:double .
    ex:m2 ex:drives ex:w2 .
    ex:a ex:left_of ex:b ; ex:above ex:b .
    ex:c ex:left_of ex:d . ex:d ex:right_of ex:c .
  )");
  EXPECT_EQ(clashes(), (std::multiset<std::string>{"prp-npa1", "prp-npa2", "prp-adp"}));
  // Taking the fact away withdraws the clash.
  reasoner_.remove(Graph::kAsserted, {t("ex:m1", "ex:drives", "ex:w1")});
  EXPECT_EQ(clashes(), (std::multiset<std::string>{"prp-npa2", "prp-adp"}));
}

}  // namespace
}  // namespace faultbench::kb
