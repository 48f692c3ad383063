// A model bundle's ontology files are parsed once for all the diagnosers built from it, and the
// copy each starts from holds what a parse of its own would: the same triples, terms and rules.

#include "diagnosis/parsed_ontology.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "base/file_bytes.h"
#include "kb/rdf_io.h"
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

TEST_F(ParsedOntologyTest, ParsesOnceAndHoldsWhatAParseOfItsOwnWould) {
  ParsedOntology cache;
  const ParsedOntology::Parsed first = cache.get({robot_, rule_});
  const ParsedOntology::Parsed again = cache.get({robot_, rule_});
  EXPECT_EQ(first.store.get(), again.store.get());
  EXPECT_EQ(first.rules.get(), again.rules.get());

  kb::Store own;
  kb::read_rdf_file(own, kb::Graph::kAsserted, robot_);
  kb::read_rdf_file(own, kb::Graph::kAsserted, rule_);
  const std::vector<kb::SwrlRule> own_rules = kb::read_swrl_rules(own, kb::Graph::kAsserted);
  const kb::Store copy = *first.store;
  EXPECT_EQ(copy.triples(kb::Graph::kAsserted), own.triples(kb::Graph::kAsserted));
  ASSERT_EQ(copy.dictionary().size(), own.dictionary().size());
  for (const kb::Triple& t : own.triples(kb::Graph::kAsserted)) {
    for (kb::TermId id : {t.s, t.p, t.o}) {
      EXPECT_EQ(copy.dictionary().term(id), own.dictionary().term(id));
    }
  }
  ASSERT_EQ(first.rules->size(), 1u);
  ASSERT_EQ(own_rules.size(), 1u);
  EXPECT_EQ((*first.rules)[0].label, "part_rule");
  EXPECT_EQ((*first.rules)[0].rule.body.size(), own_rules[0].rule.body.size());
  EXPECT_EQ((*first.rules)[0].rule.head[0].o.constant, own_rules[0].rule.head[0].o.constant);
}

TEST_F(ParsedOntologyTest, AnotherListOfFilesIsParsedAgain) {
  ParsedOntology cache;
  const std::size_t both = cache.get({robot_, rule_}).store->size(kb::Graph::kAsserted);
  const ParsedOntology::Parsed robot_only = cache.get({robot_});
  EXPECT_EQ(robot_only.store->size(kb::Graph::kAsserted), 3u);
  EXPECT_LT(robot_only.store->size(kb::Graph::kAsserted), both);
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
  EXPECT_EQ(cache.get({robot_}).store->size(kb::Graph::kAsserted), 3u);
}

TEST_F(ParsedOntologyTest, ThreadsBuildingDiagnosersAtOnceShareOneParse) {
  ParsedOntology cache;
  std::vector<const kb::Store*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    threads.emplace_back([&, i] { seen[i] = cache.get({robot_, rule_}).store.get(); });
  }
  for (std::thread& t : threads) t.join();
  for (const kb::Store* s : seen) EXPECT_EQ(s, seen[0]);
}

}  // namespace
}  // namespace faultbench::diagnosis
