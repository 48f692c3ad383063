// A model bundle's ontology files are parsed and reasoned over once for all the diagnosers built
// from it, and the copy each starts from holds what a parse and a materialisation of its own
// would: the same triples, terms, rules and closure, and it reasons on as a fresh one does.

#include "diagnosis/parsed_ontology.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "base/file_bytes.h"
#include "diagnosis/internal/chained_tree_rules.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/store.h"

namespace faultbench::diagnosis {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRobot = R"ttl(@prefix j: <http://example.org/j#> .
j:jackal a j:Robot ; j:has_part j:lidar , j:imu .
)ttl";

// One SWRL rule, with blank-node atom lists as Protégé writes them.
constexpr const char* kRule = R"ttl(@prefix j: <http://example.org/j#> .
@prefix swrl: <http://www.w3.org/2003/11/swrl#> .
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
j:x a swrl:Variable .
j:part_rule a swrl:Imp ; rdfs:label "part_rule" ;
  swrl:body [ a swrl:AtomList ;
    rdf:first [ a swrl:IndividualPropertyAtom ; swrl:propertyPredicate j:has_part ;
                swrl:argument1 j:x ; swrl:argument2 j:y ] ;
    rdf:rest rdf:nil ] ;
  swrl:head [ a swrl:AtomList ;
    rdf:first [ a swrl:ClassAtom ; swrl:classPredicate j:Assembly ; swrl:argument1 j:x ] ;
    rdf:rest rdf:nil ] .
j:y a swrl:Variable .
j:Assembly a <http://www.w3.org/2002/07/owl#Class> .
)ttl";

class ParsedOntologyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("faultbench_parsed_ontology_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    robot_ = (root_ / "robot.ttl").string();
    rule_ = (root_ / "rule.ttl").string();
    base::write_file_bytes(robot_, kRobot);
    base::write_file_bytes(rule_, kRule);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_;
  std::string robot_, rule_;
};

// Triples as N-Triples lines, to compare graphs of two dictionaries.
std::set<std::string> text(const kb::Store& store, const std::vector<kb::Triple>& triples) {
  std::set<std::string> out;
  const kb::Dictionary& d = store.dictionary();
  for (const kb::Triple& t : triples) {
    out.insert(kb::to_ntriples(d.term(t.s)) + " " + kb::to_ntriples(d.term(t.p)) + " " +
               kb::to_ntriples(d.term(t.o)));
  }
  return out;
}

TEST_F(ParsedOntologyTest, ParsesOnceAndHoldsWhatAParseOfItsOwnWouldButTheRulesEncoding) {
  ParsedOntology cache;
  const ParsedOntology::Parsed first = cache.get({robot_, rule_});
  const ParsedOntology::Parsed again = cache.get({robot_, rule_});
  EXPECT_EQ(first.knowledge.get(), again.knowledge.get());
  EXPECT_EQ(first.rules.get(), again.rules.get());

  kb::Store own;
  kb::read_rdf_file(own, kb::Graph::kAsserted, robot_);
  kb::read_rdf_file(own, kb::Graph::kAsserted, rule_);
  const std::vector<kb::SwrlRule> own_rules = kb::read_swrl_rules(own, kb::Graph::kAsserted);
  kb::Reasoner own_reasoner(own);
  own_reasoner.add_rules(internal::chained_tree_rules(kb::enabled_rules(own_rules), own));
  own_reasoner.materialise();
  const kb::Store& kept = first.knowledge->store;
  // The ontology's four triples stay; the rule's thirteen are read into `rules` and left out.
  std::set<std::string> ontology = text(own, own.triples(kb::Graph::kAsserted));
  for (const std::string& line : text(own, kb::swrl_rule_encoding(own, kb::Graph::kAsserted))) {
    ontology.erase(line);
  }
  EXPECT_EQ(ontology.size(), 4u);
  EXPECT_EQ(text(kept, kept.triples(kb::Graph::kAsserted)), ontology);
  EXPECT_EQ(text(kept, kept.triples(kb::Graph::kInferred)),
            text(own, own.triples(kb::Graph::kInferred)));
  // Only the ontology's terms and those the rules and the reasoner name are in the dictionary.
  EXPECT_LT(kept.dictionary().size(), own.dictionary().size());
  // The rule's conclusion is in the closure, explained by the rule.
  const auto assembly_of = [](const kb::Dictionary& in) {
    return kb::Triple{in.find(kb::Term::iri("http://example.org/j#jackal")).value(),
                      in.find(kb::Term::iri(kb::kRdfType)).value(),
                      in.find(kb::Term::iri("http://example.org/j#Assembly")).value()};
  };
  const kb::Dictionary& d = kept.dictionary();
  const kb::Triple assembly = assembly_of(d);
  EXPECT_TRUE(kept.contains(kb::Graph::kInferred, assembly));
  const kb::Explanation* why = first.knowledge->reasoner->explain(assembly);
  ASSERT_NE(why, nullptr);
  EXPECT_EQ(why->rule, "part_rule");
  EXPECT_EQ(text(kept, why->premises),
            text(own, own_reasoner.explain(assembly_of(own.dictionary()))->premises));
  ASSERT_EQ(first.rules->size(), 1u);
  ASSERT_EQ(own_rules.size(), 1u);
  EXPECT_EQ((*first.rules)[0].label, "part_rule");
  EXPECT_EQ(kb::to_protege_syntax((*first.rules)[0].rule, d),
            kb::to_protege_syntax(own_rules[0].rule, own.dictionary()));
  EXPECT_EQ(d.term((*first.rules)[0].rule.head[0].o.constant),
            kb::Term::iri("http://example.org/j#Assembly"));
}

// A tree rule as `faultbench train` writes one: Weka's leaf counts in its comment.
constexpr const char* kTreeRule = R"ttl(@prefix j: <http://example.org/j#> .
@prefix swrl: <http://www.w3.org/2003/11/swrl#> .
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
j:t a swrl:Variable .
j:v a swrl:Variable .
j:tree_rule_7 a swrl:Imp ; rdfs:label "tree_rule_7" ; rdfs:comment "(12.0/3.0)" ;
  swrl:body [ a swrl:AtomList ;
    rdf:first [ a swrl:DatavaluedPropertyAtom ; swrl:propertyPredicate j:has_current ;
                swrl:argument1 j:t ; swrl:argument2 j:v ] ;
    rdf:rest rdf:nil ] ;
  swrl:head [ a swrl:AtomList ;
    rdf:first [ a swrl:ClassAtom ; swrl:classPredicate j:Loaded ; swrl:argument1 j:t ] ;
    rdf:rest rdf:nil ] .
)ttl";

// What the diagnosers read of the rules once, not at every build: the predicates the bodies
// name, and a tree rule's share of correct rows at its leaf (a rule of another kind has none).
TEST_F(ParsedOntologyTest, KnowsThePredicatesTheRulesReadAndEachTreeLeafsAccuracy) {
  const std::string tree = (root_ / "tree.ttl").string();
  base::write_file_bytes(tree, kTreeRule);
  ParsedOntology cache;
  const ParsedOntology::Parsed parsed = cache.get({robot_, rule_, tree});
  const kb::Dictionary& d = parsed.knowledge->store.dictionary();
  std::set<std::string> read;
  for (kb::TermId p : parsed.knowledge->read_by_rules) read.insert(d.term(p).value);
  EXPECT_EQ(read, (std::set<std::string>{"http://example.org/j#has_part",
                                         "http://example.org/j#has_current"}));
  ASSERT_EQ(parsed.knowledge->leaf_accuracy.size(), 1u);
  EXPECT_DOUBLE_EQ(parsed.knowledge->leaf_accuracy.at("tree_rule_7"), 0.75);
}

// What a diagnoser does with it: copy the store, then the reasoner onto the copy, and reason on.
TEST_F(ParsedOntologyTest, ACopyReasonsOnAndLeavesTheSharedKnowledgeAsItWas) {
  ParsedOntology cache;
  const ParsedOntology::Parsed parsed = cache.get({robot_, rule_});
  const kb::Store& shared = parsed.knowledge->store;
  const std::vector<kb::Triple> shared_inferred = shared.triples(kb::Graph::kInferred);
  kb::Store store = shared;
  kb::Reasoner reasoner(*parsed.knowledge->reasoner, store);
  const kb::Term j_has_part = kb::Term::iri("http://example.org/j#has_part");
  const kb::Triple part{store.intern(kb::Term::iri("http://example.org/j#rover")),
                        store.intern(j_has_part),
                        store.intern(kb::Term::iri("http://example.org/j#wheel"))};
  const kb::Triple assembly{part.s, store.intern(kb::Term::iri(kb::kRdfType)),
                            store.intern(kb::Term::iri("http://example.org/j#Assembly"))};
  // The rule's conclusion, and OWL 2 RL's that the rover is an owl:Thing.
  EXPECT_EQ(reasoner.add(kb::Graph::kLive, {part}).inferred, 2u);
  EXPECT_TRUE(store.contains(kb::Graph::kInferred, assembly));
  ASSERT_NE(reasoner.explain(assembly), nullptr);
  EXPECT_EQ(reasoner.explain(assembly)->premises, std::vector<kb::Triple>{part});
  EXPECT_EQ(reasoner.remove(kb::Graph::kLive, {part}).withdrawn, 2u);
  EXPECT_FALSE(store.contains(kb::Graph::kInferred, assembly));
  EXPECT_EQ(store.triples(kb::Graph::kInferred), shared_inferred);
  EXPECT_EQ(shared.triples(kb::Graph::kInferred), shared_inferred);
  EXPECT_EQ(shared.size(kb::Graph::kLive), 0u);
}

TEST_F(ParsedOntologyTest, AnotherListOfFilesIsParsedAgain) {
  ParsedOntology cache;
  const std::size_t both = cache.get({robot_, rule_}).knowledge->store.size(kb::Graph::kAsserted);
  const ParsedOntology::Parsed robot_only = cache.get({robot_});
  EXPECT_EQ(robot_only.knowledge->store.size(kb::Graph::kAsserted), 3u);
  EXPECT_EQ(both, 4u);
  EXPECT_LT(robot_only.knowledge->store.size(kb::Graph::kAsserted), both);
  EXPECT_TRUE(robot_only.rules->empty());
}

TEST_F(ParsedOntologyTest, AFileThatFailsIsNamedAndTheNextCallParsesAgain) {
  ParsedOntology cache;
  const std::string broken = (root_ / "broken.ttl").string();
  base::write_file_bytes(broken, "@prefix j: <http://example.org/j#> .\nj:a j:b .\n");
  try {
    cache.get({robot_, broken});
    FAIL() << "a broken file parsed";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.ttl"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cache.get({robot_}).knowledge->store.size(kb::Graph::kAsserted), 3u);
}

TEST_F(ParsedOntologyTest, ThreadsBuildingDiagnosersAtOnceShareOneParse) {
  ParsedOntology cache;
  std::vector<const kb::Store*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    threads.emplace_back([&, i] { seen[i] = &cache.get({robot_, rule_}).knowledge->store; });
  }
  for (std::thread& t : threads) t.join();
  for (const kb::Store* s : seen) EXPECT_EQ(s, seen[0]);
}

}  // namespace
}  // namespace faultbench::diagnosis
