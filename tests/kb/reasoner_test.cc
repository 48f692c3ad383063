#include "kb/reasoner.h"

#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "base/random.h"
#include "kb/internal/rule_text.h"

namespace faultbench::kb {
namespace {

const std::string kEx = "http://example.org/robot#";
const std::string kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
const std::string kOwl = "http://www.w3.org/2002/07/owl#";

// The vocabulary ids of a store, for writing triples by hand.
struct Vocab {
  explicit Vocab(Store& s)
      : type(s.intern(Term::iri(kRdfType))),
        sco(s.intern(Term::iri(kRdfs + "subClassOf"))),
        spo(s.intern(Term::iri(kRdfs + "subPropertyOf"))),
        domain(s.intern(Term::iri(kRdfs + "domain"))),
        range(s.intern(Term::iri(kRdfs + "range"))),
        inverse(s.intern(Term::iri(kOwl + "inverseOf"))),
        eqc(s.intern(Term::iri(kOwl + "equivalentClass"))),
        eqp(s.intern(Term::iri(kOwl + "equivalentProperty"))),
        symmetric(s.intern(Term::iri(kOwl + "SymmetricProperty"))),
        transitive(s.intern(Term::iri(kOwl + "TransitiveProperty"))),
        owl_class(s.intern(Term::iri(kOwl + "Class"))),
        object_property(s.intern(Term::iri(kOwl + "ObjectProperty"))),
        thing(s.intern(Term::iri(kOwl + "Thing"))),
        nothing(s.intern(Term::iri(kOwl + "Nothing"))) {}
  TermId type, sco, spo, domain, range, inverse, eqc, eqp, symmetric, transitive, owl_class,
      object_property, thing, nothing;
};

// The 24 OWL 2 RL rules this file restates by brute force, by their W3C names. The rules with an
// empty body (cls-thing, cls-nothing1, prp-ap, dt-type1) are the oracle's input instead: the
// inferred triples with no premises.
enum class Rule : unsigned char {
  kCaxSco,
  kScmSco,
  kPrpDom,
  kPrpRng,
  kPrpSpo1,
  kPrpInv1,
  kPrpInv2,
  kPrpSymp,
  kPrpTrp,
  kCaxEqc1,
  kCaxEqc2,
  kScmSpo,
  kScmDom1,
  kScmDom2,
  kScmRng1,
  kScmRng2,
  kScmEqc1,
  kScmEqc2,
  kScmEqp1,
  kScmEqp2,
  kScmCls,
  kScmOp,
  kPrpEqp1,
  kPrpEqp2,
};

constexpr Rule kRules[] = {
    Rule::kCaxSco,  Rule::kScmSco,  Rule::kPrpDom,  Rule::kPrpRng,  Rule::kPrpSpo1, Rule::kPrpInv1,
    Rule::kPrpInv2, Rule::kPrpSymp, Rule::kPrpTrp,  Rule::kCaxEqc1, Rule::kCaxEqc2, Rule::kScmSpo,
    Rule::kScmDom1, Rule::kScmDom2, Rule::kScmRng1, Rule::kScmRng2, Rule::kScmEqc1, Rule::kScmEqc2,
    Rule::kScmEqp1, Rule::kScmEqp2, Rule::kScmCls,  Rule::kScmOp,   Rule::kPrpEqp1, Rule::kPrpEqp2};

constexpr const char* kRuleNames[] = {
    "cax-sco",  "scm-sco",  "prp-dom",  "prp-rng",  "prp-spo1", "prp-inv1", "prp-inv2", "prp-symp",
    "prp-trp",  "cax-eqc1", "cax-eqc2", "scm-spo",  "scm-dom1", "scm-dom2", "scm-rng1", "scm-rng2",
    "scm-eqc1", "scm-eqc2", "scm-eqp1", "scm-eqp2", "scm-cls",  "scm-op",   "prp-eqp1", "prp-eqp2"};

// The rules with an empty body: each of their triples holds in every closure.
bool is_axiomatic(const std::string& rule) {
  return rule == "cls-thing" || rule == "cls-nothing1" || rule == "prp-ap" || rule == "dt-type1";
}

// The rule an explanation names; fails the test on a name this file does not know.
Rule rule_named(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kRuleNames); ++i) {
    if (name == kRuleNames[i]) return kRules[i];
  }
  ADD_FAILURE() << "unknown rule " << name;
  return Rule::kCaxSco;
}

TermId ex(Store& s, const std::string& local) { return s.intern(Term::iri(kEx + local)); }

// The inferred triples about terms other than RDF's, RDFS's, OWL's and XML Schema's own: those
// are the axiomatic triples and what scm-cls makes of owl:Thing and owl:Nothing, the same in
// every closure (OwlRlRules.AnEmptyOntologyHoldsTheAxiomaticTriplesOnly).
std::set<Triple> inferred(const Store& s) {
  std::set<Triple> out;
  for (const Triple& t : s.triples(Graph::kInferred)) {
    const std::string& subject = s.dictionary().term(t.s).value;
    bool w3c = false;
    for (const char* ns :
         {"http://www.w3.org/1999/02/22-rdf-syntax-ns#", "http://www.w3.org/2000/01/rdf-schema#",
          "http://www.w3.org/2002/07/owl#", "http://www.w3.org/2001/XMLSchema#"}) {
      w3c = w3c || subject.rfind(ns, 0) == 0;
    }
    if (!w3c) out.insert(t);
  }
  return out;
}

// The axiomatic triples the reasoner stored: those explained with no premises.
std::set<Triple> axiomatic(const Store& s, const Reasoner& reasoner) {
  std::set<Triple> out;
  for (const Triple& t : s.triples(Graph::kInferred)) {
    const Explanation* why = reasoner.explain(t);
    if (why != nullptr && why->premises.empty()) out.insert(t);
  }
  return out;
}

// One step of one rule over a set of facts, by brute force over all pairs (an independent
// restatement of the W3C rule table, not the reasoner's indexed joins).
std::set<Triple> consequences(Rule rule, const std::set<Triple>& facts, const Vocab& v) {
  std::set<Triple> out;
  const auto add = [&out](Triple t) {
    if (!is_literal_id(t.s) && !is_literal_id(t.p)) out.insert(t);
  };
  for (const Triple& a : facts) {
    for (const Triple& b : facts) {
      switch (rule) {
        case Rule::kCaxSco:
          if (a.p == v.sco && b.p == v.type && b.o == a.s) add({b.s, v.type, a.o});
          break;
        case Rule::kScmSco:
          if (a.p == v.sco && b.p == v.sco && a.o == b.s) add({a.s, v.sco, b.o});
          break;
        case Rule::kPrpDom:
          if (a.p == v.domain && b.p == a.s) add({b.s, v.type, a.o});
          break;
        case Rule::kPrpRng:
          if (a.p == v.range && b.p == a.s) add({b.o, v.type, a.o});
          break;
        case Rule::kPrpSpo1:
          if (a.p == v.spo && b.p == a.s) add({b.s, a.o, b.o});
          break;
        case Rule::kPrpInv1:
          if (a.p == v.inverse && b.p == a.s) add({b.o, a.o, b.s});
          break;
        case Rule::kPrpInv2:
          if (a.p == v.inverse && b.p == a.o) add({b.o, a.s, b.s});
          break;
        case Rule::kPrpSymp:
          if (a.p == v.type && a.o == v.symmetric && b.p == a.s) add({b.o, b.p, b.s});
          break;
        case Rule::kCaxEqc1:
          if (a.p == v.eqc && b.p == v.type && b.o == a.s) add({b.s, v.type, a.o});
          break;
        case Rule::kCaxEqc2:
          if (a.p == v.eqc && b.p == v.type && b.o == a.o) add({b.s, v.type, a.s});
          break;
        case Rule::kScmSpo:
          if (a.p == v.spo && b.p == v.spo && a.o == b.s) add({a.s, v.spo, b.o});
          break;
        case Rule::kScmDom1:
          if (a.p == v.domain && b.p == v.sco && b.s == a.o) add({a.s, v.domain, b.o});
          break;
        case Rule::kScmDom2:
          if (a.p == v.domain && b.p == v.spo && b.o == a.s) add({b.s, v.domain, a.o});
          break;
        case Rule::kScmRng1:
          if (a.p == v.range && b.p == v.sco && b.s == a.o) add({a.s, v.range, b.o});
          break;
        case Rule::kScmRng2:
          if (a.p == v.range && b.p == v.spo && b.o == a.s) add({b.s, v.range, a.o});
          break;
        case Rule::kScmEqc1:
          if (a.p == v.eqc) {
            add({a.s, v.sco, a.o});
            add({a.o, v.sco, a.s});
          }
          break;
        case Rule::kScmEqc2:
          if (a.p == v.sco && b.p == v.sco && a.s == b.o && a.o == b.s) add({a.s, v.eqc, a.o});
          break;
        case Rule::kScmEqp1:
          if (a.p == v.eqp) {
            add({a.s, v.spo, a.o});
            add({a.o, v.spo, a.s});
          }
          break;
        case Rule::kScmEqp2:
          if (a.p == v.spo && b.p == v.spo && a.s == b.o && a.o == b.s) add({a.s, v.eqp, a.o});
          break;
        case Rule::kScmCls:
          if (a.p == v.type && a.o == v.owl_class) {
            add({a.s, v.sco, a.s});
            add({a.s, v.eqc, a.s});
            add({a.s, v.sco, v.thing});
            add({v.nothing, v.sco, a.s});
          }
          break;
        case Rule::kScmOp:
          if (a.p == v.type && a.o == v.object_property) {
            add({a.s, v.spo, a.s});
            add({a.s, v.eqp, a.s});
          }
          break;
        case Rule::kPrpEqp1:
          if (a.p == v.eqp && b.p == a.s) add({b.s, a.o, b.o});
          break;
        case Rule::kPrpEqp2:
          if (a.p == v.eqp && b.p == a.o) add({b.s, a.s, b.o});
          break;
        case Rule::kPrpTrp:
          if (a.p == v.type && a.o == v.transitive && b.p == a.s) {
            for (const Triple& c : facts) {
              if (c.p == a.s && c.s == b.o) add({b.s, a.s, c.o});
            }
          }
          break;
      }
    }
  }
  return out;
}

// The naive fixpoint: every rule over every fact until nothing changes.
std::set<Triple> naive_closure(std::set<Triple> facts, const Vocab& v) {
  for (bool changed = true; changed;) {
    changed = false;
    for (Rule rule : kRules) {
      for (const Triple& t : consequences(rule, facts, v)) changed |= facts.insert(t).second;
    }
  }
  return facts;
}

// Every inferred triple's explanation names premises that hold and a rule that yields it.
void expect_sound_explanations(const Store& store, const Reasoner& reasoner, const Vocab& v) {
  for (const Triple& t : store.triples(Graph::kInferred)) {
    const Explanation* why = reasoner.explain(t);
    ASSERT_NE(why, nullptr);
    if (why->premises.empty()) {
      EXPECT_TRUE(is_axiomatic(why->rule)) << why->rule;
      continue;
    }
    const std::set<Triple> premises(why->premises.begin(), why->premises.end());
    for (const Triple& p : premises) {
      EXPECT_TRUE(store.contains(Graph::kAsserted, p) || store.contains(Graph::kInferred, p));
    }
    EXPECT_EQ(consequences(rule_named(why->rule), premises, v).count(t), 1u) << why->rule;
  }
}

TEST(Reasoner, ClosesAClassHierarchy) {
  Store s;
  const Vocab v(s);
  const TermId motor = ex(s, "Motor"), actuator = ex(s, "Actuator"), device = ex(s, "Device");
  const TermId left = ex(s, "left_motor");
  s.add(Graph::kAsserted, {motor, v.sco, actuator});
  s.add(Graph::kAsserted, {actuator, v.sco, device});
  s.add(Graph::kAsserted, {left, v.type, motor});
  Reasoner reasoner(s);
  const MaterialiseStats stats = reasoner.materialise();
  EXPECT_EQ(
      inferred(s),
      (std::set<Triple>{{motor, v.sco, device}, {left, v.type, actuator}, {left, v.type, device}}));
  EXPECT_EQ(stats.inferred, 3u + s.size(Graph::kInferred) - inferred(s).size());
  const Explanation* why = reasoner.explain({left, v.type, actuator});
  ASSERT_NE(why, nullptr);
  EXPECT_EQ(why->rule, "cax-sco");
  EXPECT_EQ(why->premises, (std::vector<Triple>{{motor, v.sco, actuator}, {left, v.type, motor}}));
  EXPECT_EQ(reasoner.explain({left, v.type, motor}), nullptr);  // asserted, not inferred
  expect_sound_explanations(s, reasoner, v);
}

TEST(Reasoner, AppliesDomainRangeSubPropertyInverseAndSymmetry) {
  Store s;
  const Vocab v(s);
  const TermId has_motor = ex(s, "has_motor"), has_part = ex(s, "has_part");
  const TermId part_of = ex(s, "part_of"), linked = ex(s, "is_linked_to");
  const TermId robot = ex(s, "Robot"), motor = ex(s, "Motor");
  const TermId jackal = ex(s, "jackal"), left = ex(s, "left_motor"), driver = ex(s, "driver");
  const TermId temperature = ex(s, "temperature");
  const TermId reading = s.intern(Term::literal("41.5", kXsdDouble));
  s.add(Graph::kAsserted, {has_motor, v.domain, robot});
  s.add(Graph::kAsserted, {has_motor, v.range, motor});
  s.add(Graph::kAsserted, {has_motor, v.spo, has_part});
  s.add(Graph::kAsserted, {part_of, v.inverse, has_part});
  s.add(Graph::kAsserted, {linked, v.type, v.symmetric});
  s.add(Graph::kAsserted, {temperature, v.range, ex(s, "Celsius")});
  s.add(Graph::kAsserted, {jackal, has_motor, left});
  s.add(Graph::kAsserted, {left, linked, driver});
  s.add(Graph::kLive, {left, temperature, reading});  // live facts take part too
  Reasoner reasoner(s);
  reasoner.materialise();
  // prp-rng on the data property would type a literal: RDF has no such triple, so none.
  EXPECT_EQ(inferred(s), (std::set<Triple>{{jackal, v.type, robot},
                                           {left, v.type, motor},
                                           {jackal, has_part, left},
                                           {left, part_of, jackal},
                                           {driver, linked, left}}));
  EXPECT_EQ(reasoner.explain({left, part_of, jackal})->rule, "prp-inv2");
  EXPECT_EQ(reasoner.explain({driver, linked, left})->rule, "prp-symp");
  expect_sound_explanations(s, reasoner, v);
}

TEST(Reasoner, ClosesATransitiveChain) {
  Store s;
  const Vocab v(s);
  const TermId connected = ex(s, "is_connected_to");
  const TermId a = ex(s, "battery"), b = ex(s, "mcu"), c = ex(s, "motor_driver"),
               d = ex(s, "motor");
  s.add(Graph::kAsserted, {connected, v.type, v.transitive});
  s.add(Graph::kAsserted, {a, connected, b});
  s.add(Graph::kAsserted, {b, connected, c});
  s.add(Graph::kAsserted, {c, connected, d});
  Reasoner reasoner(s);
  reasoner.materialise();
  EXPECT_EQ(inferred(s),
            (std::set<Triple>{{a, connected, c}, {b, connected, d}, {a, connected, d}}));
  expect_sound_explanations(s, reasoner, v);
}

// A property that is only inferred to be symmetric or transitive (through cax-sco) still has
// its rule applied to uses that were joined before the type was known.
TEST(Reasoner, AppliesCharacteristicsThatAreThemselvesInferred) {
  Store s;
  const Vocab v(s);
  const TermId wiring = ex(s, "WiringProperty"), chain = ex(s, "ChainProperty");
  const TermId wired = ex(s, "is_wired_to"), feeds = ex(s, "feeds");
  const TermId a = ex(s, "battery"), b = ex(s, "mcu"), c = ex(s, "motor");
  s.add(Graph::kAsserted, {wiring, v.sco, v.symmetric});
  s.add(Graph::kAsserted, {chain, v.sco, v.transitive});
  s.add(Graph::kAsserted, {wired, v.type, wiring});
  s.add(Graph::kAsserted, {feeds, v.type, chain});
  s.add(Graph::kAsserted, {a, wired, b});
  s.add(Graph::kAsserted, {a, feeds, b});
  s.add(Graph::kAsserted, {b, feeds, c});
  Reasoner reasoner(s);
  reasoner.materialise();
  EXPECT_EQ(inferred(s), (std::set<Triple>{{wired, v.type, v.symmetric},
                                           {feeds, v.type, v.transitive},
                                           {b, wired, a},
                                           {a, feeds, c}}));
  expect_sound_explanations(s, reasoner, v);
}

TEST(Reasoner, CarriesDomainsAlongSchemaChainsAndEquivalentClasses) {
  Store s;
  const Vocab v(s);
  const TermId has_motor = ex(s, "has_motor"), has_part = ex(s, "has_part");
  const TermId connected = ex(s, "is_connected_to");
  const TermId device = ex(s, "Device"), thing = ex(s, "Thing");
  const TermId motor = ex(s, "Motor"), engine = ex(s, "Engine"), m = ex(s, "m1");
  s.add(Graph::kAsserted, {has_motor, v.spo, has_part});
  s.add(Graph::kAsserted, {has_part, v.spo, connected});
  s.add(Graph::kAsserted, {connected, v.domain, device});
  s.add(Graph::kAsserted, {device, v.sco, thing});
  s.add(Graph::kAsserted, {motor, v.eqc, engine});
  s.add(Graph::kAsserted, {m, v.type, engine});
  Reasoner reasoner(s);
  reasoner.materialise();
  EXPECT_EQ(inferred(s), (std::set<Triple>{{has_motor, v.spo, connected},
                                           {connected, v.domain, thing},
                                           {has_part, v.domain, device},
                                           {has_part, v.domain, thing},
                                           {has_motor, v.domain, device},
                                           {has_motor, v.domain, thing},
                                           {m, v.type, motor},
                                           // scm-eqc1, then scm-sco and scm-eqc2 on the cycle
                                           {motor, v.sco, engine},
                                           {engine, v.sco, motor},
                                           {engine, v.eqc, motor},
                                           {motor, v.sco, motor},
                                           {engine, v.sco, engine},
                                           {motor, v.eqc, motor},
                                           {engine, v.eqc, engine}}));
  EXPECT_EQ(reasoner.explain({m, v.type, motor})->rule, "cax-eqc2");
  EXPECT_EQ(reasoner.explain({has_motor, v.spo, connected})->rule, "scm-spo");
  expect_sound_explanations(s, reasoner, v);
}

// Rules with a variable predicate join each fact with schema facts cached per predicate; a
// schema fact inferred during materialisation, after facts of its predicate were fired, must
// reach those of its predicate fired later: here a rule concludes (p rdfs:domain C) in round 1,
// after x's fact was fired, and (z p w) only follows rounds later, from a long class chain
// (cls-hv1).
TEST(Reasoner, ASchemaFactInferredAfterTheDataReachesLaterData) {
  Store s;
  const TermId x = ex(s, "x"), p = ex(s, "p"), y = ex(s, "y");  // x's fact fires first
  const Vocab v(s);
  const TermId c = ex(s, "C"), z = ex(s, "z"), w = ex(s, "w"), r = ex(s, "R");
  s.add(Graph::kAsserted, {x, p, y});
  s.add(Graph::kAsserted, {ex(s, "m"), ex(s, "marks"), p});
  s.add(Graph::kAsserted, {ex(s, "q"), v.domain, ex(s, "Other")});  // prp-dom active throughout
  s.add(Graph::kAsserted, {r, s.intern(Term::iri(kOwl + "hasValue")), w});
  s.add(Graph::kAsserted, {r, s.intern(Term::iri(kOwl + "onProperty")), p});
  for (int k = 0; k < 8; ++k) {
    s.add(Graph::kAsserted, {ex(s, std::string("D").append(std::to_string(k))), v.sco,
                             k == 7 ? r : ex(s, std::string("D").append(std::to_string(k + 1)))});
  }
  s.add(Graph::kAsserted, {z, v.type, ex(s, "D0")});
  Reasoner reasoner(s);
  reasoner.add_rules({internal::parse_rule(s, "mark", "?a ex:marks ?p -> ?p rdfs:domain ex:C")});
  const MaterialiseStats stats = reasoner.materialise();
  EXPECT_GT(stats.rounds, 3u);
  EXPECT_TRUE(s.contains(Graph::kInferred, {p, v.domain, c}));
  EXPECT_TRUE(s.contains(Graph::kInferred, {x, v.type, c}));
  EXPECT_TRUE(s.contains(Graph::kInferred, {z, p, w}));
  EXPECT_TRUE(s.contains(Graph::kInferred, {z, v.type, c}));
}

TEST(Reasoner, RematerialisingDropsWhatNoLongerFollows) {
  Store s;
  const Vocab v(s);
  const TermId motor = ex(s, "Motor"), device = ex(s, "Device"), left = ex(s, "left_motor");
  s.add(Graph::kAsserted, {motor, v.sco, device});
  s.add(Graph::kLive, {left, v.type, motor});
  Reasoner reasoner(s);
  reasoner.materialise();
  EXPECT_TRUE(s.contains(Graph::kInferred, {left, v.type, device}));
  s.clear(Graph::kLive);
  reasoner.materialise();
  EXPECT_TRUE(inferred(s).empty());
  EXPECT_EQ(reasoner.explain({left, v.type, device}), nullptr);
}

// Random small ontologies: the semi-naive closure equals the naive fixpoint, exactly.
TEST(Reasoner, EqualsTheNaiveFixpointOnRandomOntologies) {
  base::Rng rng(2026);
  for (int trial = 0; trial < 400; ++trial) {
    Store s;
    const Vocab v(s);
    std::vector<TermId> classes, properties, individuals;
    for (int i = 0; i < 4; ++i) {
      classes.push_back(ex(s, std::string("C").append(std::to_string(i))));
      properties.push_back(ex(s, std::string("P").append(std::to_string(i))));
      individuals.push_back(ex(s, std::string("i").append(std::to_string(i))));
    }
    const TermId literal = s.intern(Term::literal("1.5", kXsdDouble));
    const auto pick = [&rng](const std::vector<TermId>& from) {
      return from[rng.next_u64() % from.size()];
    };
    std::set<Triple> asserted;
    const int facts = 6 + static_cast<int>(rng.next_u64() % 12);
    for (int k = 0; k < facts; ++k) {
      Triple t;
      switch (rng.next_u64() % 13) {
        case 0:
          t = {pick(classes), v.sco, pick(classes)};
          break;
        case 10:
          t = {pick(classes), v.eqc, pick(classes)};
          break;
        case 11:
          t = {pick(classes), v.type, v.owl_class};
          break;
        case 12:
          t = {pick(properties), v.type, v.object_property};
          break;
        case 1:
          t = {pick(properties), v.domain, pick(classes)};
          break;
        case 2:
          t = {pick(properties), v.range, pick(classes)};
          break;
        case 3:
          t = {pick(properties), v.spo, pick(properties)};
          break;
        case 4:
          t = {pick(properties), v.inverse, pick(properties)};
          break;
        case 5:
          t = {pick(properties), v.type, v.symmetric};
          break;
        case 6:
          t = {pick(properties), v.type, v.transitive};
          break;
        case 7:
          t = {pick(individuals), v.type, pick(classes)};
          break;
        case 8:
          t = {pick(individuals), pick(properties), literal};
          break;
        default:
          t = {pick(individuals), pick(properties), pick(individuals)};
          break;
      }
      asserted.insert(t);
      s.add(k % 3 == 0 ? Graph::kLive : Graph::kAsserted, t);
    }
    Reasoner reasoner(s);
    reasoner.materialise();
    std::set<Triple> with_axioms = asserted;
    for (const Triple& t : axiomatic(s, reasoner)) with_axioms.insert(t);
    std::set<Triple> expected;
    const std::set<Triple> closure = naive_closure(with_axioms, v);
    for (const Triple& t : closure) {
      if (!asserted.count(t)) expected.insert(t);
    }
    const std::vector<Triple> stored = s.triples(Graph::kInferred);
    ASSERT_EQ(std::set<Triple>(stored.begin(), stored.end()), expected) << "trial " << trial;
    for (const Triple& t : stored) {
      const Explanation* why = reasoner.explain(t);
      ASSERT_NE(why, nullptr);
      if (why->premises.empty()) {
        EXPECT_TRUE(is_axiomatic(why->rule)) << why->rule;
        continue;
      }
      for (const Triple& p : why->premises) EXPECT_EQ(closure.count(p), 1u);
      const std::set<Triple> premises(why->premises.begin(), why->premises.end());
      EXPECT_EQ(consequences(rule_named(why->rule), premises, v).count(t), 1u) << why->rule;
    }
  }
}

}  // namespace
}  // namespace faultbench::kb
