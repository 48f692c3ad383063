// Incremental maintenance: after every batch of additions and removals, on the asserted and
// the live graphs, the inferred graph and the inconsistencies equal a fresh materialisation of
// the same asserted and live facts, and every explanation is a valid derivation.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "base/random.h"
#include "kb/internal/builtins.h"
#include "kb/internal/owl_rl_rules.h"
#include "kb/internal/rule_plan.h"
#include "kb/internal/rule_text.h"
#include "kb/reasoner.h"

namespace faultbench::kb {

using internal::owl_rl_list_rules;
using internal::owl_rl_rules;

namespace {

const std::string kEx = "http://example.org/robot#";
const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
const std::string kOwl = "http://www.w3.org/2002/07/owl#";

// A store with the same dictionary (same ids) and the same asserted and live graphs.
Store copy_explicit(const Store& from) {
  Store to;
  from.dictionary().for_each([&to](TermId, const Term& term) { to.intern(term); });
  for (Graph g : {Graph::kAsserted, Graph::kLive}) {
    for (const Triple& t : from.triples(g)) to.add(g, t);
  }
  return to;
}

std::string text(const Store& s, const Triple& t) {
  const Dictionary& d = s.dictionary();
  return to_ntriples(d.term(t.s)) + " " + to_ntriples(d.term(t.p)) + " " + to_ntriples(d.term(t.o));
}

// A graph as N-Triples lines: built-ins may intern literals in a different order in two stores.
std::set<std::string> graph_text(const Store& s, Graph g) {
  std::set<std::string> out;
  for (const Triple& t : s.triples(g)) out.insert(text(s, t));
  return out;
}

std::set<std::pair<std::string, std::set<std::string>>> clash_text(const Store& s,
                                                                   const Reasoner& r) {
  std::set<std::pair<std::string, std::set<std::string>>> out;
  for (const Inconsistency& i : r.inconsistencies()) {
    std::set<std::string> facts;
    for (const Triple& t : i.facts) facts.insert(text(s, t));
    out.insert({i.rule, facts});
  }
  return out;
}

// SWRL-style rules for the random ontologies: a threshold, arithmetic binding a new literal
// into a property no other rule reads (so the rules stay finite), and a rule whose property atom
// needs its subject in a class (as the tree's edge rules do: the reasoner skips a fact whose
// subject lacks the class, and must not skip one whose subject has it in any graph).
std::vector<DatalogRule> swrl_rules(Store& store) {
  return {
      internal::parse_rule(
          store, "hot",
          "?x ex:P0 ?v . swrlb:greaterThan ?v \"2.0\"^^xsd:double -> ?x rdf:type ex:C1"),
      internal::parse_rule(store, "offset",
                           "?x ex:P1 ?v . swrlb:add ?r ?v \"1\"^^xsd:integer -> ?x ex:offset ?r"),
      internal::parse_rule(store, "tagged", "?x rdf:type ex:C2 . ?x ex:P2 ?v -> ?x ex:tagged ?v")};
}

// Whether some rule named `name` derives `fact` from exactly `premises` (in body order), its
// built-ins holding.
bool derives(Store& store, const std::vector<DatalogRule>& rules, const std::string& name,
             const std::vector<Triple>& premises, const Triple& fact) {
  for (const DatalogRule& rule : rules) {
    if (rule.name != name || rule.body.size() != premises.size()) continue;
    std::vector<TermId> bindings(rule.variable_names.size(), kAnyTerm);
    std::vector<std::uint32_t> trail;
    bool ok = true;
    for (std::size_t i = 0; i < premises.size() && ok; ++i) {
      ok = internal::unify(rule.body[i], premises[i], bindings, trail);
    }
    for (std::size_t i = 0; i < rule.builtins.size() && ok; ++i) {
      ok = internal::evaluate_builtin(store, rule.builtins[i], bindings, trail);
    }
    if (!ok) continue;
    for (const TripleAtom& head : rule.head) {
      if (internal::instantiate(head, bindings) == fact) return true;
    }
  }
  return false;
}

// Checks the reasoner's state against a fresh full materialisation.
void expect_equals_recomputation(Store& store, const Reasoner& reasoner, bool with_swrl,
                                 const std::string& when) {
  Store fresh = copy_explicit(store);
  Reasoner full(fresh);
  if (with_swrl) full.add_rules(swrl_rules(fresh));
  full.materialise();
  ASSERT_EQ(graph_text(store, Graph::kInferred), graph_text(fresh, Graph::kInferred)) << when;
  ASSERT_EQ(clash_text(store, reasoner), clash_text(fresh, full)) << when;
  std::vector<DatalogRule> rules = owl_rl_rules(store);
  if (with_swrl) {
    for (DatalogRule& r : swrl_rules(store)) rules.push_back(std::move(r));
  }
  for (DatalogRule& r : owl_rl_list_rules(store)) rules.push_back(std::move(r));
  for (const Triple& t : store.triples(Graph::kInferred)) {
    const Explanation* why = reasoner.explain(t);
    ASSERT_NE(why, nullptr) << when;
    for (const Triple& p : why->premises) {
      ASSERT_TRUE(store.contains(Graph::kAsserted, p) || store.contains(Graph::kLive, p) ||
                  store.contains(Graph::kInferred, p))
          << when << ": a premise of " << why->rule << " does not hold";
    }
    ASSERT_TRUE(derives(store, rules, why->rule, why->premises, t)) << when << ": " << why->rule;
  }
  for (const Triple& t : store.triples(Graph::kAsserted)) {
    ASSERT_EQ(reasoner.explain(t), nullptr) << when;
  }
}

class Vocabulary {
 public:
  explicit Vocabulary(Store& s) : s_(s) {}
  TermId rdf(const std::string& l) { return s_.intern(Term::iri(kRdf + l)); }
  TermId rdfs(const std::string& l) { return s_.intern(Term::iri(kRdfs + l)); }
  TermId owl(const std::string& l) { return s_.intern(Term::iri(kOwl + l)); }
  TermId ex(const std::string& l) { return s_.intern(Term::iri(kEx + l)); }
  TermId ex(const char* prefix, int i) { return ex(std::string(prefix).append(std::to_string(i))); }

 private:
  Store& s_;
};

// Random triples over a small vocabulary: schema (hierarchies, domains, characteristics,
// restrictions, disjointness) and data (types, links, values, sameAs), so rules chain.
class RandomOntology {
 public:
  RandomOntology(Store& s, base::Rng& rng) : v_(s), rng_(rng) {
    for (int i = 0; i < 4; ++i) classes_.push_back(v_.ex("C", i));
    for (int i = 0; i < 4; ++i) properties_.push_back(v_.ex("P", i));
    for (int i = 0; i < 5; ++i) individuals_.push_back(v_.ex("i", i));
    for (int i = 0; i < 2; ++i) restrictions_.push_back(v_.ex("R", i));
    literals_ = {s.intern(Term::literal("1.5", kXsdDouble)),
                 s.intern(Term::literal("2.5", kXsdDouble)),
                 s.intern(Term::literal("1.50", kXsdDouble))};
    ill_typed_ = s.intern(Term::literal("abc", kXsdDouble));
    // A list axiom in some ontologies (changing its type triple forces a recomputation).
    list_ = s.intern(Term::blank("list1"));
    list_tail_ = s.intern(Term::blank("list2"));
    axiom_ = s.intern(Term::blank("axiom1"));
  }

  // The triples of an AllDisjointClasses (C2 C3) axiom.
  std::vector<Triple> list_axiom() {
    return {{axiom_, v_.rdf("type"), v_.owl("AllDisjointClasses")},
            {axiom_, v_.owl("members"), list_},
            {list_, v_.rdf("first"), classes_[2]},
            {list_, v_.rdf("rest"), list_tail_},
            {list_tail_, v_.rdf("first"), classes_[3]},
            {list_tail_, v_.rdf("rest"), v_.rdf("nil")}};
  }

  Triple next() {
    const TermId type = v_.rdf("type");
    switch (rng_.next_u64() % 26) {
      case 0:
      case 1:
        return {pick(classes_), v_.rdfs("subClassOf"), pick(classes_)};
      case 2:
        return {pick(classes_), v_.owl("equivalentClass"), pick(classes_)};
      case 3:
        return {pick(properties_), v_.rdfs("domain"), pick(classes_)};
      case 4:
        return {pick(properties_), v_.rdfs("range"), pick(classes_)};
      case 5:
        return {pick(properties_), v_.rdfs("subPropertyOf"), pick(properties_)};
      case 6:
        return {pick(properties_), v_.owl("inverseOf"), pick(properties_)};
      case 7: {
        static const char* kinds[] = {"SymmetricProperty",   "TransitiveProperty",
                                      "FunctionalProperty",  "InverseFunctionalProperty",
                                      "IrreflexiveProperty", "AsymmetricProperty"};
        return {pick(properties_), type, v_.owl(kinds[rng_.next_u64() % 6])};
      }
      case 8:
        return {pick(classes_), v_.owl("disjointWith"), pick(classes_)};
      case 9:
        return {pick(properties_), v_.owl("propertyDisjointWith"), pick(properties_)};
      case 10:
        return {pick(restrictions_), v_.owl("onProperty"), pick(properties_)};
      case 11: {
        static const char* kinds[] = {"hasValue", "someValuesFrom", "allValuesFrom"};
        const int k = static_cast<int>(rng_.next_u64() % 3);
        const TermId filler = k == 0                     ? pick(individuals_)
                              : rng_.next_u64() % 4 == 0 ? v_.owl("Thing")
                                                         : pick(classes_);
        return {pick(restrictions_), v_.owl(kinds[k]), filler};
      }
      case 12:
        return {pick(individuals_), type, pick(restrictions_)};
      case 13:
        return {pick(individuals_), v_.owl("sameAs"), pick(individuals_)};
      case 14:
        return {pick(individuals_), v_.owl("differentFrom"), pick(individuals_)};
      case 15:
        return {pick(individuals_), type,
                rng_.next_u64() % 8 == 0 ? v_.owl("Nothing") : pick(classes_)};
      case 16:
      case 17:
        return {pick(individuals_), pick(properties_),
                rng_.next_u64() % 10 == 0 ? ill_typed_ : pick(literals_)};
      case 18:
        return {pick(restrictions_), v_.rdfs("subClassOf"), pick(classes_)};
      default:
        return {pick(individuals_), pick(properties_), pick(individuals_)};
    }
  }

 private:
  TermId pick(const std::vector<TermId>& from) { return from[rng_.next_u64() % from.size()]; }

  Vocabulary v_;
  base::Rng& rng_;
  std::vector<TermId> classes_, properties_, individuals_, restrictions_, literals_;
  TermId ill_typed_, list_, list_tail_, axiom_;
};

// A trial's start: the SWRL rules on odd trials, and 4 to 13 random facts, one in three live.
// Returns whether the rules were added.
bool start_random(Store& store, RandomOntology& ontology, Reasoner& reasoner, base::Rng& rng,
                  int trial) {
  const bool with_swrl = trial % 2 == 1;
  if (with_swrl) reasoner.add_rules(swrl_rules(store));
  const int initial = 4 + static_cast<int>(rng.next_u64() % 10);
  for (int k = 0; k < initial; ++k) {
    store.add(k % 3 == 0 ? Graph::kLive : Graph::kAsserted, ontology.next());
  }
  return with_swrl;
}

TEST(Incremental, EqualsFullRecomputationOnRandomUpdateSequences) {
  base::Rng rng(4);
  std::size_t rederived = 0, recomputed = 0, clashes = 0, swrl_conclusions = 0, tagged = 0;
  for (int trial = 0; trial < 250; ++trial) {
    Store store;
    RandomOntology ontology(store, rng);
    Reasoner reasoner(store);
    const bool with_swrl = start_random(store, ontology, reasoner, rng, trial);
    if (trial % 5 == 0) {
      for (const Triple& t : ontology.list_axiom()) store.add(Graph::kAsserted, t);
    }
    reasoner.materialise();
    for (int step = 0; step < 10; ++step) {
      const Graph graph = rng.next_u64() % 2 == 0 ? Graph::kAsserted : Graph::kLive;
      std::vector<Triple> batch;
      const int size = 1 + static_cast<int>(rng.next_u64() % 4);
      const bool adding = rng.next_u64() % 2 == 0;
      for (int k = 0; k < size; ++k) {
        if (adding) {
          // Sometimes state what was inferred: it must move out of the inferred graph.
          const auto inferred = store.triples(Graph::kInferred);
          if (!inferred.empty() && rng.next_u64() % 4 == 0) {
            batch.push_back(inferred[rng.next_u64() % inferred.size()]);
          } else {
            batch.push_back(ontology.next());
          }
        } else {
          const auto held = store.triples(graph);
          if (!held.empty()) batch.push_back(held[rng.next_u64() % held.size()]);
        }
      }
      if (trial % 5 == 0 && step == 5) batch.push_back(ontology.list_axiom()[0]);
      const UpdateStats stats = adding ? reasoner.add(graph, batch) : reasoner.remove(graph, batch);
      rederived += stats.rederived;
      recomputed += stats.recomputed;
      clashes += reasoner.inconsistencies().size();
      for (const Triple& t : store.triples(Graph::kInferred)) {
        const std::string& rule = reasoner.explain(t)->rule;
        swrl_conclusions += rule == "hot" || rule == "offset";
        tagged += rule == "tagged";
      }
      expect_equals_recomputation(store, reasoner, with_swrl,
                                  std::string("trial ")
                                      .append(std::to_string(trial))
                                      .append(" step ")
                                      .append(std::to_string(step)));
      if (testing::Test::HasFatalFailure()) return;
    }
  }
  // The sequences exercised what they are meant to.
  EXPECT_GT(rederived, 50u);
  EXPECT_GT(recomputed, 20u);
  EXPECT_GT(clashes, 100u);
  EXPECT_GT(swrl_conclusions, 100u);
  EXPECT_GT(tagged, 100u);
}

// A reasoner copied onto a copy of its store (a knowledge base reasoned over once and copied per
// diagnoser, diagnosis/parsed_ontology.h) goes on exactly as the original would: after every
// later batch the same closure, explanations and clashes, term ids and all; and what the copy
// does leaves the original as it was.
TEST(Incremental, ACopyOnACopiedStoreGoesOnAsTheOriginal) {
  base::Rng rng(9);
  std::size_t clashes = 0, rederived = 0;
  for (int trial = 0; trial < 80; ++trial) {
    Store store;
    RandomOntology ontology(store, rng);
    Reasoner reasoner(store);
    const bool with_swrl = start_random(store, ontology, reasoner, rng, trial);
    reasoner.materialise();
    Store copied_store = store;
    Reasoner copy(reasoner, copied_store);
    for (int step = 0; step < 10; ++step) {
      const std::string when = "trial " + std::to_string(trial) + " step " + std::to_string(step);
      const Graph graph = rng.next_u64() % 2 == 0 ? Graph::kAsserted : Graph::kLive;
      const bool adding = rng.next_u64() % 2 == 0;
      std::vector<Triple> batch;
      for (int k = 0, size = 1 + static_cast<int>(rng.next_u64() % 4); k < size; ++k) {
        if (adding) {
          batch.push_back(ontology.next());
        } else if (const auto held = store.triples(graph); !held.empty()) {
          batch.push_back(held[rng.next_u64() % held.size()]);
        }
      }
      // Terms new to the original (the vocabulary is interned on first use) get the same ids.
      for (const Triple& t : batch) {
        for (TermId id : {t.s, t.p, t.o}) {
          ASSERT_EQ(copied_store.intern(store.dictionary().term(id)), id) << when;
        }
      }
      const UpdateStats mine = adding ? reasoner.add(graph, batch) : reasoner.remove(graph, batch);
      const UpdateStats theirs = adding ? copy.add(graph, batch) : copy.remove(graph, batch);
      EXPECT_EQ(mine.inferred, theirs.inferred) << when;
      EXPECT_EQ(mine.withdrawn, theirs.withdrawn) << when;
      rederived += mine.rederived;
      clashes += reasoner.inconsistencies().size();
      ASSERT_EQ(copied_store.triples(Graph::kInferred), store.triples(Graph::kInferred)) << when;
      ASSERT_EQ(copy.inconsistencies(), reasoner.inconsistencies()) << when;
      for (const Triple& t : store.triples(Graph::kInferred)) {
        ASSERT_EQ(copy.explain(t)->rule, reasoner.explain(t)->rule) << when;
        ASSERT_EQ(copy.explain(t)->premises, reasoner.explain(t)->premises) << when;
      }
      expect_equals_recomputation(copied_store, copy, with_swrl, when);
      if (testing::Test::HasFatalFailure()) return;
    }
    // The copy withdrawing everything live leaves the original's closure and clashes alone.
    const std::vector<Triple> inferred = store.triples(Graph::kInferred);
    const std::vector<Inconsistency> original_clashes = reasoner.inconsistencies();
    copy.remove(Graph::kLive, copied_store.triples(Graph::kLive));
    EXPECT_EQ(store.triples(Graph::kInferred), inferred);
    EXPECT_EQ(reasoner.inconsistencies(), original_clashes);
  }
  EXPECT_GT(rederived, 10u);
  EXPECT_GT(clashes, 30u);
}

class IncrementalCase : public ::testing::Test {
 protected:
  IncrementalCase() : v_(store_) {}
  Triple type(const std::string& x, const std::string& c) {
    return {v_.ex(x), v_.rdf("type"), v_.ex(c)};
  }
  Triple sco(const std::string& a, const std::string& b) {
    return {v_.ex(a), v_.rdfs("subClassOf"), v_.ex(b)};
  }

  Store store_;
  Vocabulary v_;
  Reasoner reasoner_{store_};
};

TEST_F(IncrementalCase, AddingDerivesOnlyTheNewConsequences) {
  store_.add(Graph::kAsserted, sco("Motor", "Actuator"));
  store_.add(Graph::kAsserted, sco("Actuator", "Device"));
  reasoner_.materialise();
  const UpdateStats stats = reasoner_.add(Graph::kLive, {type("m1", "Motor")});
  EXPECT_EQ(stats.changed, 1u);
  EXPECT_EQ(stats.inferred, 2u);  // m1 an Actuator and a Device
  EXPECT_FALSE(stats.recomputed);
  EXPECT_EQ(reasoner_.explain(type("m1", "Device"))->rule, "cax-sco");
  // Stating an inferred fact moves it out of the inferred graph; removing it brings it back.
  const UpdateStats moved = reasoner_.add(Graph::kAsserted, {type("m1", "Device")});
  EXPECT_EQ(moved.withdrawn, 1u);
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("m1", "Device")));
  EXPECT_EQ(reasoner_.explain(type("m1", "Device")), nullptr);
  reasoner_.remove(Graph::kAsserted, {type("m1", "Device")});
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("m1", "Device")));
  EXPECT_NE(reasoner_.explain(type("m1", "Device")), nullptr);
}

TEST_F(IncrementalCase, RemovingWithdrawsWhatNoLongerFollowsAndKeepsWhatStillDoes) {
  store_.add(Graph::kAsserted, sco("Motor", "Device"));
  store_.add(Graph::kAsserted, sco("Sensor", "Device"));
  store_.add(Graph::kAsserted, type("x", "Motor"));
  store_.add(Graph::kAsserted, type("x", "Sensor"));
  store_.add(Graph::kAsserted, type("y", "Motor"));
  reasoner_.materialise();
  const UpdateStats stats = reasoner_.remove(Graph::kAsserted, {sco("Motor", "Device")});
  EXPECT_EQ(stats.overdeleted, 2u);  // x and y Devices: both had a derivation through Motor
  EXPECT_EQ(stats.rederived, 1u);    // x still is one, through Sensor
  EXPECT_EQ(stats.withdrawn, 1u);
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("x", "Device")));
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("y", "Device")));
  EXPECT_EQ(reasoner_.explain(type("x", "Device"))->premises[0], sco("Sensor", "Device"));
  EXPECT_EQ(reasoner_.explain(type("y", "Device")), nullptr);
}

// More removed facts than the over-deletion scans (it indexes them then).
TEST_F(IncrementalCase, RemovingALargeBatchEqualsRecomputation) {
  store_.add(Graph::kAsserted, sco("Motor", "Device"));
  store_.add(Graph::kAsserted, {v_.ex("next"), v_.rdf("type"), v_.owl("TransitiveProperty")});
  std::vector<Triple> batch;
  for (int i = 0; i < 120; ++i) {
    const TermId x = v_.ex("m", i);
    store_.add(Graph::kLive, {x, v_.rdf("type"), v_.ex("Motor")});
    store_.add(Graph::kLive, {x, v_.ex("next"), v_.ex("m", i + 1)});
    if (i % 3 != 0) batch.push_back({x, v_.ex("next"), v_.ex("m", i + 1)});
    if (i % 2 == 0) batch.push_back({x, v_.rdf("type"), v_.ex("Motor")});
  }
  reasoner_.materialise();
  const UpdateStats stats = reasoner_.remove(Graph::kLive, batch);
  EXPECT_EQ(stats.changed, batch.size());
  EXPECT_GT(stats.withdrawn, 1000u);  // most of the transitive closure goes
  expect_equals_recomputation(store_, reasoner_, false, "large batch");
}

// A tick leaving the window: every fact naming x1 goes. What was concluded about x1 goes (found
// without a join), and so does what x1 gave an individual that stays (found through one).
TEST_F(IncrementalCase, AnIndividualLeavingTakesItsConclusionsAndWhatItGaveOthers) {
  store_.add(Graph::kAsserted, sco("Motor", "Device"));
  store_.add(Graph::kAsserted, {v_.ex("next"), v_.rdf("type"), v_.owl("TransitiveProperty")});
  store_.add(Graph::kAsserted, {v_.ex("drives"), v_.rdfs("range"), v_.ex("Wheel")});
  const Triple x1_next{v_.ex("x1"), v_.ex("next"), v_.ex("x2")};
  const Triple x1_drives{v_.ex("x1"), v_.ex("drives"), v_.ex("w")};
  for (const Triple& t : {type("x1", "Motor"), x1_next, x1_drives, type("x2", "Motor"),
                          Triple{v_.ex("x2"), v_.ex("next"), v_.ex("x3")},
                          Triple{v_.ex("w"), v_.ex("part_of"), v_.ex("robot")}}) {
    store_.add(Graph::kLive, t);
  }
  reasoner_.materialise();
  const Triple x1_next_x3{v_.ex("x1"), v_.ex("next"), v_.ex("x3")};
  ASSERT_TRUE(store_.contains(Graph::kInferred, type("x1", "Device")));
  ASSERT_TRUE(store_.contains(Graph::kInferred, x1_next_x3));
  ASSERT_TRUE(store_.contains(Graph::kInferred, type("w", "Wheel")));
  const UpdateStats stats =
      reasoner_.remove(Graph::kLive, {type("x1", "Motor"), x1_next, x1_drives});
  EXPECT_EQ(stats.withdrawn, 3u);
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("x1", "Device")));
  EXPECT_FALSE(store_.contains(Graph::kInferred, x1_next_x3));
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("w", "Wheel")));
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("x2", "Device")));
  expect_equals_recomputation(store_, reasoner_, false, "x1 left");
}

TEST_F(IncrementalCase, InconsistenciesComeAndGoWithTheirFacts) {
  store_.add(Graph::kAsserted, {v_.ex("Motor"), v_.owl("disjointWith"), v_.ex("Sensor")});
  store_.add(Graph::kAsserted, sco("Encoder", "Sensor"));
  store_.add(Graph::kAsserted, type("m1", "Motor"));
  reasoner_.materialise();
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
  reasoner_.add(Graph::kLive, {type("m1", "Encoder")});
  ASSERT_EQ(reasoner_.inconsistencies().size(), 1u);
  EXPECT_EQ(reasoner_.inconsistencies()[0].rule, "cax-dw");
  reasoner_.remove(Graph::kLive, {type("m1", "Encoder")});
  EXPECT_TRUE(reasoner_.inconsistencies().empty());
}

// The reasoner caches, per predicate (and per class for rdf:type), the schema facts that rules
// with a variable predicate join a fact with. A schema fact arriving or leaving after facts of
// that predicate were fired must reach the facts fired later.
TEST_F(IncrementalCase, ASchemaFactAddedAfterTheDataReachesLaterData) {
  const TermId p = v_.ex("p"), q = v_.ex("q"), domain = v_.rdfs("domain");
  store_.add(Graph::kAsserted, {q, domain, v_.ex("Other")});  // prp-dom is active from the start
  store_.add(Graph::kLive, {v_.ex("x"), p, v_.ex("y")});
  reasoner_.materialise();
  reasoner_.add(Graph::kAsserted, {{p, domain, v_.ex("Device")}});
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("x", "Device")));
  reasoner_.add(Graph::kLive, {{v_.ex("z"), p, v_.ex("w")}});
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("z", "Device")));
  // The same through a class: z's new type meets the subclass axiom stated after x's.
  reasoner_.add(Graph::kLive, {type("x", "Motor")});
  reasoner_.add(Graph::kAsserted, {sco("Motor", "Actuator")});
  reasoner_.add(Graph::kLive, {type("z", "Motor")});
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("z", "Actuator")));
  expect_equals_recomputation(store_, reasoner_, false, "schema after data");
}

TEST_F(IncrementalCase, ASchemaFactRemovedAfterTheDataNoLongerReachesLaterData) {
  const TermId p = v_.ex("p"), domain = v_.rdfs("domain");
  store_.add(Graph::kAsserted, {p, domain, v_.ex("Device")});
  store_.add(Graph::kAsserted, {v_.ex("q"), domain, v_.ex("Other")});
  store_.add(Graph::kAsserted, sco("Motor", "Actuator"));
  store_.add(Graph::kLive, {v_.ex("x"), p, v_.ex("y")});
  store_.add(Graph::kLive, type("x", "Motor"));
  reasoner_.materialise();
  ASSERT_TRUE(store_.contains(Graph::kInferred, type("x", "Device")));
  reasoner_.remove(Graph::kAsserted, {{p, domain, v_.ex("Device")}, sco("Motor", "Actuator")});
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("x", "Device")));
  reasoner_.add(Graph::kLive, {{v_.ex("z"), p, v_.ex("w")}, type("z", "Motor")});
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("z", "Device")));
  EXPECT_FALSE(store_.contains(Graph::kInferred, type("z", "Actuator")));
  expect_equals_recomputation(store_, reasoner_, false, "schema removed");
}

// A rule that had no match for one of its atoms joins the facts fired after that atom's first
// match, though their predicate's rules were cached without it. (No rdf:type fact: the OWL 2 RL
// rules it would meet forget the cache anyway and hide a stale one.)
TEST_F(IncrementalCase, ARuleSwitchedOnByAFactReachesLaterFactsOfCachedPredicates) {
  reasoner_.add_rules({internal::parse_rule(
      store_, "hot-part", "?x ex:temperature ?v . ?x ex:part_of ?m -> ?m ex:has_hot_part ?x")});
  const TermId temperature = v_.ex("temperature"), part_of = v_.ex("part_of");
  const TermId has_hot_part = v_.ex("has_hot_part"), hot = v_.ex("t1");
  reasoner_.materialise();  // nothing is part of anything yet: the rule cannot fire
  reasoner_.add(Graph::kLive, {{v_.ex("p1"), temperature, hot}});  // cached without the rule
  reasoner_.add(Graph::kLive, {{v_.ex("p2"), part_of, v_.ex("motor")}});
  reasoner_.add(Graph::kLive, {{v_.ex("p2"), temperature, hot}});
  EXPECT_TRUE(store_.contains(Graph::kInferred, {v_.ex("motor"), has_hot_part, v_.ex("p2")}));
  EXPECT_FALSE(store_.contains(Graph::kInferred, {v_.ex("motor"), has_hot_part, v_.ex("p1")}));
}

// A rule switched on forgets only the cached rules of its own predicates: the others, with
// the schema facts their prefixes matched (prp-dom's domain here), still fire.
TEST_F(IncrementalCase, ARuleSwitchedOnLeavesTheOtherCachedRulesFiring) {
  reasoner_.add_rules({internal::parse_rule(
      store_, "hot-part", "?x ex:temperature ?v . ?x ex:part_of ?m -> ?m ex:has_hot_part ?x")});
  const TermId noise = v_.ex("noise"), temperature = v_.ex("temperature"), level = v_.ex("n1");
  store_.add(Graph::kAsserted, {noise, v_.rdfs("domain"), v_.ex("Device")});
  reasoner_.materialise();
  reasoner_.add(Graph::kLive, {{v_.ex("p1"), noise, level}, {v_.ex("p1"), temperature, level}});
  reasoner_.add(Graph::kLive, {{v_.ex("p2"), v_.ex("part_of"), v_.ex("motor")}});
  reasoner_.add(Graph::kLive, {{v_.ex("p2"), noise, level}, {v_.ex("p2"), temperature, level}});
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("p1", "Device")));
  EXPECT_TRUE(store_.contains(Graph::kInferred, type("p2", "Device")));
  EXPECT_TRUE(
      store_.contains(Graph::kInferred, {v_.ex("motor"), v_.ex("has_hot_part"), v_.ex("p2")}));
}

}  // namespace
}  // namespace faultbench::kb
