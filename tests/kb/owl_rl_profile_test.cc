// The axioms the reasoner does not apply are each named, with why: OWL constructs outside OWL 2
// RL and the rules left out; an ontology inside the profile gives none.
#include "kb/owl_rl_profile.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "kb/rdf_io.h"

namespace faultbench::kb {
namespace {

const std::string kPrefixes =
    "@prefix ex: <http://example.org/robot#> .\n"
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";

// How many unapplied axioms each reason counts.
std::map<std::string, int> reasons(const std::string& turtle) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, kPrefixes + turtle, RdfSyntax::kTurtle, "t.ttl",
                  "http://example.org/");
  std::map<std::string, int> out;
  for (const UnappliedAxiom& a : unapplied_axioms(store, Graph::kAsserted)) ++out[a.why];
  return out;
}

TEST(OwlRlProfile, NamesEachConstructOutsideTheProfileOrLeftOut) {
  const auto found = reasons(R"(
    ex:Jackal rdfs:subClassOf [ owl:onProperty ex:wheel ; owl:minCardinality "4"^^xsd:nonNegativeInteger ] ,
      [ owl:onProperty ex:wheel ; owl:cardinality "4"^^xsd:nonNegativeInteger ] ,
      [ owl:onProperty ex:wheel ; owl:maxCardinality "4"^^xsd:nonNegativeInteger ] ,
      [ owl:onProperty ex:has_lidar ; owl:someValuesFrom ex:Lidar ] ,
      [ owl:unionOf ( ex:Indoor ex:Outdoor ) ] .
    ex:Robot owl:equivalentClass [ owl:onProperty ex:has_base ; owl:someValuesFrom ex:Base ] .
    ex:touches a owl:ReflexiveProperty .
    ex:Narcissist rdfs:subClassOf [ owl:onProperty ex:likes ; owl:hasSelf true ] .
    ex:Wheel owl:disjointUnionOf ( ex:FrontWheel ex:RearWheel ) .
    ex:Hand rdfs:subClassOf [ owl:oneOf ( ex:left ex:right ) ] .
  )");
  EXPECT_EQ(found, (std::map<std::string, int>{
                       {"a minimum cardinality is outside OWL 2 RL", 1},
                       {"an exact cardinality is outside OWL 2 RL", 1},
                       {"a maximum cardinality other than 0 or 1 is outside OWL 2 RL", 1},
                       {"an existential restriction as a superclass is outside OWL 2 RL", 2},
                       {"a union as a superclass is outside OWL 2 RL", 1},
                       {"a reflexive property is outside OWL 2 RL", 1},
                       {"a self restriction is outside OWL 2 RL", 1},
                       {"a disjoint union is outside OWL 2 RL", 1},
                       {"an enumeration as a superclass is outside OWL 2 RL", 1},
                   }));
}

TEST(OwlRlProfile, AnOntologyInsideTheProfileHasNone) {
  EXPECT_TRUE(reasons(R"(
    ex:Motor rdfs:subClassOf ex:Actuator ,
      [ owl:onProperty ex:mount ; owl:maxCardinality "1"^^xsd:nonNegativeInteger ] ,
      [ owl:onProperty ex:drives ; owl:allValuesFrom ex:Wheel ] .
    [ owl:onProperty ex:drives ; owl:someValuesFrom ex:Wheel ] rdfs:subClassOf ex:Driver .
    [ owl:unionOf ( ex:Motor ex:Servo ) ] rdfs:subClassOf ex:Actuator .
    ex:DriveMotor owl:intersectionOf ( ex:Motor ex:Driver ) .
    ex:part_of a owl:TransitiveProperty .
    ex:Side owl:oneOf ( ex:left ex:right ) .
    [] owl:sourceIndividual ex:a ; owl:assertionProperty ex:p ; owl:targetIndividual ex:b .
    [] a owl:AllDisjointProperties ; owl:members ( ex:left_of ex:right_of ) .
  )")
                  .empty());
  Store store;
  read_rdf_file(store, Graph::kAsserted,
                std::string(FAULTBENCH_SOURCE_DIR) + "/kb/ontologies/jackal.ttl");
  EXPECT_TRUE(unapplied_axioms(store, Graph::kAsserted).empty());
}

}  // namespace
}  // namespace faultbench::kb
