#include "kb/store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "base/random.h"
#include "kb/triple_index.h"

namespace faultbench::kb {
namespace {

TEST(Dictionary, RoundTripsEveryKindOfTerm) {
  const std::vector<Term> terms = {
      Term::iri("http://example.org/robot#Jackal"),
      Term::blank("b0"),
      Term::literal("0.5", kXsdDouble),
      Term::literal("0.5", kXsdFloat),
      Term::literal("42", kXsdInteger),
      Term::literal("true", kXsdBoolean),
      Term::literal("left motor"),
      Term::literal("2026-12-13T17:00:00Z", kXsdDateTime),
      Term::lang_literal("moteur", "FR"),
      Term::literal("P1D", "http://www.w3.org/2001/XMLSchema#duration"),
  };
  Dictionary dictionary;
  std::vector<TermId> ids;
  for (const Term& t : terms) ids.push_back(dictionary.intern(t));
  EXPECT_EQ(dictionary.size(), terms.size());
  EXPECT_EQ(std::set<TermId>(ids.begin(), ids.end()).size(), terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    EXPECT_NE(ids[i], kAnyTerm);
    EXPECT_EQ(dictionary.term(ids[i]), terms[i]);
    EXPECT_EQ(dictionary.intern(terms[i]), ids[i]);
    EXPECT_EQ(dictionary.find(terms[i]), ids[i]);
  }
  EXPECT_EQ(dictionary.term(ids[8]).language, "fr");
  EXPECT_FALSE(dictionary.find(Term::literal("0.50", kXsdDouble)));
  // An IRI and a literal with the same text are different terms.
  EXPECT_NE(dictionary.intern(Term::literal("http://example.org/robot#Jackal")), ids[0]);
}

TEST(Dictionary, FreshBlankNodesAvoidLabelsInUse) {
  Dictionary dictionary;
  const TermId taken = dictionary.intern(Term::blank("g1"));
  const TermId fresh = dictionary.fresh_blank();
  EXPECT_NE(fresh, taken);
  EXPECT_EQ(dictionary.term(fresh), Term::blank("g2"));
}

// The id set looks terms up through the terms it holds, so a copy and a move must each look in
// their own: a copy that looked in the original would find the original's later terms, or
// freed memory once the original is gone.
TEST(Dictionary, CopiesAndMovesKeepTheirIdsAndGoTheirOwnWays) {
  auto original = std::make_unique<Dictionary>();
  std::vector<Term> terms;
  for (int i = 0; i < 500; ++i) {
    terms.push_back(i % 2 ? Term::iri("http://example.org/t" + std::to_string(i))
                          : Term::literal(std::to_string(i) + ".5", kXsdDouble));
    original->intern(terms.back());
  }
  Dictionary copy(*original);
  const TermId only_in_original = original->intern(Term::iri("http://example.org/original"));
  const TermId only_in_copy = copy.intern(Term::iri("http://example.org/copy"));
  EXPECT_EQ(only_in_original, only_in_copy);  // the next id of each, for different terms
  Dictionary moved(std::move(*original));
  original.reset();
  for (const Term& t : terms) {
    EXPECT_EQ(copy.find(t), moved.find(t));
    EXPECT_EQ(copy.term(*copy.find(t)), t);
  }
  EXPECT_FALSE(copy.find(Term::iri("http://example.org/original")));
  EXPECT_EQ(moved.find(Term::iri("http://example.org/original")), only_in_original);
  EXPECT_FALSE(moved.find(Term::iri("http://example.org/copy")));
  // Growing past a rehash, each finds every term it has.
  for (int i = 0; i < 5000; ++i) copy.intern(Term::literal(std::to_string(i), kXsdInteger));
  for (const Term& t : terms) EXPECT_TRUE(copy.find(t)) << to_ntriples(t);

  Dictionary assigned;
  assigned.intern(Term::iri("http://example.org/gone"));
  assigned = moved;
  EXPECT_EQ(assigned.size(), moved.size());
  EXPECT_FALSE(assigned.find(Term::iri("http://example.org/gone")));
  Dictionary source(moved);
  assigned = std::move(source);
  EXPECT_EQ(assigned.find(terms[7]), moved.find(terms[7]));
  EXPECT_EQ(source.size(), 0u);  // a moved-from dictionary is empty and still usable
  const TermId again = source.intern(terms[7]);
  EXPECT_EQ(source.find(terms[7]), again);
  EXPECT_EQ(source.term(again), terms[7]);
}

TEST(Term, ReadsNumericAndBooleanValues) {
  EXPECT_EQ(numeric_value(Term::literal("1.52101", kXsdFloat)), 1.52101);
  EXPECT_EQ(numeric_value(Term::literal("+3", kXsdInteger)), 3.0);
  EXPECT_EQ(numeric_value(Term::literal("-1E3", kXsdDouble)), -1000.0);
  EXPECT_EQ(numeric_value(Term::literal("-INF", kXsdDouble)), -INFINITY);
  EXPECT_TRUE(std::isnan(*numeric_value(Term::literal("NaN", kXsdDouble))));
  EXPECT_FALSE(numeric_value(Term::literal("1.5", kXsdInteger)));
  EXPECT_FALSE(numeric_value(Term::literal("inf", kXsdDouble)));
  EXPECT_FALSE(numeric_value(Term::literal("1e3", kXsdDecimal)));
  EXPECT_FALSE(numeric_value(Term::literal("2")));
  EXPECT_EQ(boolean_value(Term::literal("1", kXsdBoolean)), true);
  EXPECT_EQ(boolean_value(Term::literal("false", kXsdBoolean)), false);
  EXPECT_FALSE(boolean_value(Term::literal("yes", kXsdBoolean)));
}

// A brute-force reference: every triple of the graph, filtered by the pattern.
std::vector<Triple> reference_match(const std::set<Triple>& graph, const TriplePattern& p) {
  std::vector<Triple> out;
  for (const Triple& t : graph) {
    if ((p.s == kAnyTerm || p.s == t.s) && (p.p == kAnyTerm || p.p == t.p) &&
        (p.o == kAnyTerm || p.o == t.o)) {
      out.push_back(t);
    }
  }
  return out;
}

std::vector<Triple> sorted(std::vector<Triple> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Store, EveryPatternMatchesABruteForceReference) {
  base::Rng rng(7);
  Store store;
  std::set<Triple> reference;
  for (int i = 1; i <= 12; ++i)
    store.intern(Term::iri(std::string("urn:t").append(std::to_string(i))));
  const auto draw = [&rng]() { return static_cast<TermId>(1 + rng.next_u64() % 12); };
  for (int i = 0; i < 600; ++i) {
    const Triple t{draw(), draw(), draw()};
    EXPECT_EQ(store.add(Graph::kAsserted, t), reference.insert(t).second);
  }
  // Remove a third, so the lists also hold removed rows that must be skipped.
  for (int i = 0; i < 300; ++i) {
    const Triple t{draw(), draw(), draw()};
    EXPECT_EQ(store.remove(Graph::kAsserted, t), reference.erase(t) == 1);
  }
  ASSERT_EQ(store.size(Graph::kAsserted), reference.size());
  for (int mask = 0; mask < 8; ++mask) {
    for (int trial = 0; trial < 20; ++trial) {
      const TriplePattern p{(mask & 1) ? draw() : kAnyTerm, (mask & 2) ? draw() : kAnyTerm,
                            (mask & 4) ? draw() : kAnyTerm};
      EXPECT_EQ(sorted(store.match(Graph::kAsserted, p)), reference_match(reference, p))
          << "pattern mask " << mask;
    }
  }
  EXPECT_EQ(store.triples(Graph::kAsserted),
            std::vector<Triple>(reference.begin(), reference.end()));
}

// Membership is answered by a hash probe in a small index and, in a large one, by walking a
// subject's short list: both must agree with a reference, removed rows included.
TEST(TripleIndex, MembershipAgreesWithAReferenceInSmallAndLargeIndexes) {
  for (const int terms : {12, 3000}) {
    SCOPED_TRACE(terms);
    base::Rng rng(23);
    TripleIndex index;
    std::set<Triple> reference;
    const auto draw = [&rng, terms]() { return static_cast<TermId>(1 + rng.next_u64() % terms); };
    // About ten triples a subject in the large index: lists short enough to be walked.
    const int adds = terms == 12 ? 600 : 40000;
    for (int i = 0; i < adds; ++i) {
      const Triple t{draw(), static_cast<TermId>(1 + rng.next_u64() % 4), draw()};
      EXPECT_EQ(index.insert(t), reference.insert(t).second);
    }
    std::vector<Triple> present(reference.begin(), reference.end());
    for (int i = 0; i < adds / 3; ++i) {
      const std::size_t k = rng.next_u64() % present.size();
      EXPECT_TRUE(index.erase(present[k]));
      reference.erase(present[k]);
      present[k] = present.back();
      present.pop_back();
    }
    for (int i = 0; i < 4000; ++i) {
      const Triple t{draw(), static_cast<TermId>(1 + rng.next_u64() % 4), draw()};
      EXPECT_EQ(index.contains(t), reference.count(t) == 1);
    }
    for (const Triple& t : reference) ASSERT_TRUE(index.contains(t));
  }
}

// A subject past sixteen triples has its (subject, predicate) lists: walks of a bound subject
// and predicate, any() and walk_bound must agree with a reference as subjects cross that mark
// both ways, through removals, compactions, a copy and a reset.
TEST(TripleIndex, SubjectPredicateWalksAgreeWithAReferenceAcrossCompactions) {
  base::Rng rng(31);
  TripleIndex index;
  std::set<Triple> reference;
  const auto check = [&](const TripleIndex& idx, const char* when) {
    SCOPED_TRACE(when);
    for (TermId s = 1; s <= 60; ++s) {
      for (TermId p = 1; p <= 6; ++p) {
        const TriplePattern pattern{s, p, kAnyTerm};
        std::vector<Triple> walked;
        idx.for_each(pattern, [&walked](const Triple& t) { walked.push_back(t); });
        std::sort(walked.begin(), walked.end());
        const auto lo = reference.lower_bound(Triple{s, p, 0});
        const auto hi = reference.lower_bound(Triple{s, p + 1, 0});
        ASSERT_EQ(walked, std::vector<Triple>(lo, hi)) << s << " " << p;
        EXPECT_EQ(idx.any(pattern), lo != hi);
        EXPECT_GE(idx.walk_bound(pattern), walked.size());
      }
    }
  };
  // Subjects 1-10 get about 100 triples each (paired), 11-60 about 4 (not).
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 1200; ++i) {
      const TermId s =
          static_cast<TermId>(i % 6 == 0 ? 11 + rng.next_u64() % 50 : 1 + rng.next_u64() % 10);
      const Triple t{s, static_cast<TermId>(1 + rng.next_u64() % 6),
                     static_cast<TermId>(1 + rng.next_u64() % 40)};
      EXPECT_EQ(index.insert(t), reference.insert(t).second);
    }
    check(index, "after inserting");
    // Remove most of the rows of half the heavy subjects (below the mark again) and enough in
    // all to force a compaction.
    std::vector<Triple> present(reference.begin(), reference.end());
    for (const Triple& t : present) {
      const bool heavy_dropped = t.s <= 5 && rng.next_u64() % 10 != 0;
      if (heavy_dropped || rng.next_u64() % 3 == 0) {
        EXPECT_TRUE(index.erase(t));
        reference.erase(t);
      }
    }
    check(index, "after removing");
  }
  const TripleIndex copy = index;
  check(copy, "a copy");
  index.reset();
  reference.clear();
  check(index, "after a reset");
  for (TermId o = 1; o <= 30; ++o) {
    index.insert({1, 2, o});
    reference.insert({1, 2, o});
  }
  check(index, "refilled after a reset");
}

// Every pattern's matches, in the order the index gives them.
std::vector<std::vector<Triple>> all_matches(const Store& store, TermId terms) {
  std::vector<std::vector<Triple>> out;
  for (TermId s = 0; s <= terms; ++s) {
    for (TermId p = 0; p <= terms; ++p) {
      out.push_back(
          store.match(Graph::kAsserted, {s == 0 ? kAnyTerm : s, p == 0 ? kAnyTerm : p, kAnyTerm}));
    }
  }
  return out;
}

TEST(Store, ACopyAnswersAsTheOriginalAndGoesItsOwnWay) {
  base::Rng rng(11);
  Store original;
  for (int i = 1; i <= 10; ++i)
    original.intern(Term::iri(std::string("urn:t").append(std::to_string(i))));
  const auto draw = [&rng]() { return static_cast<TermId>(1 + rng.next_u64() % 10); };
  for (int i = 0; i < 5000; ++i) original.add(Graph::kAsserted, {draw(), draw(), draw()});
  for (int i = 0; i < 200; ++i) original.remove(Graph::kAsserted, {draw(), draw(), draw()});
  Store copy = original;
  // The same matches in the same order: a diagnoser built on a copy reasons as on a parse.
  EXPECT_EQ(all_matches(copy, 10), all_matches(original, 10));
  EXPECT_EQ(copy.dictionary().size(), original.dictionary().size());
  const std::vector<Triple> before = original.triples(Graph::kAsserted);
  for (int i = 0; i < 500; ++i) {
    const Triple t{draw(), draw(), draw()};
    if (!copy.remove(Graph::kAsserted, t)) copy.add(Graph::kAsserted, t);
  }
  copy.intern(Term::iri("urn:only_in_the_copy"));
  EXPECT_EQ(original.triples(Graph::kAsserted), before);
  EXPECT_FALSE(original.dictionary().find(Term::iri("urn:only_in_the_copy")).has_value());
}

TEST(TripleIndex, AResetIndexBehavesAsANewOne) {
  // Ids far apart, as a live graph's newest terms are in a large dictionary.
  const std::vector<Triple> first{{5, 900000, 7}, {5, 2, 800001}, {700000, 2, 7}};
  std::vector<Triple> second;
  for (TermId i = 0; i < 100; ++i) second.push_back({1000 + i, 3, kLiteralIdBit | (50 + i)});
  TripleIndex reused;
  for (const Triple& t : first) reused.insert(t);
  reused.reset();
  EXPECT_EQ(reused.size(), 0u);
  for (const Triple& t : first) EXPECT_FALSE(reused.contains(t));
  TripleIndex fresh;
  for (const Triple& t : second) {
    EXPECT_TRUE(reused.insert(t));
    fresh.insert(t);
  }
  const auto listed = [](const TripleIndex& index, const TriplePattern& pattern) {
    std::vector<Triple> out;
    index.for_each(pattern, [&out](const Triple& t) { out.push_back(t); });
    return out;
  };
  for (const TriplePattern& pattern :
       {TriplePattern{}, TriplePattern{kAnyTerm, 3, kAnyTerm}, TriplePattern{5, kAnyTerm, kAnyTerm},
        TriplePattern{1042, kAnyTerm, kAnyTerm}, TriplePattern{kAnyTerm, 2, 7},
        TriplePattern{kAnyTerm, kAnyTerm, kLiteralIdBit | 60}}) {
    EXPECT_EQ(listed(reused, pattern), listed(fresh, pattern));
  }
  // Removed rows no longer name their terms: a reset after a removal starts from nothing.
  EXPECT_TRUE(reused.erase(second[4]));
  reused.reset();
  EXPECT_EQ(reused.size(), 0u);
  EXPECT_TRUE(listed(reused, TriplePattern{kAnyTerm, 3, kAnyTerm}).empty());
}

TEST(Store, KeepsTheThreeGraphsApart) {
  Store store;
  const Term jackal = Term::iri("urn:jackal");
  const Term type = Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const Term robot = Term::iri("urn:Robot");
  const Term temperature = Term::iri("urn:motor_temperature");
  EXPECT_TRUE(store.add(Graph::kAsserted, jackal, type, robot));
  EXPECT_TRUE(store.add(Graph::kInferred, jackal, type, Term::iri("urn:Thing")));
  EXPECT_TRUE(store.add(Graph::kLive, jackal, temperature, Term::literal("41.5", kXsdDouble)));
  // The same fact may sit in two graphs; each keeps its own copy.
  EXPECT_TRUE(store.add(Graph::kInferred, jackal, type, robot));
  EXPECT_FALSE(store.add(Graph::kAsserted, jackal, type, robot));

  EXPECT_EQ(store.size(Graph::kAsserted), 1u);
  EXPECT_EQ(store.size(Graph::kInferred), 2u);
  EXPECT_EQ(store.size(Graph::kLive), 1u);
  EXPECT_FALSE(
      store.contains(Graph::kAsserted, jackal, temperature, Term::literal("41.5", kXsdDouble)));
  EXPECT_TRUE(store.contains(Graph::kLive, jackal, temperature, Term::literal("41.5", kXsdDouble)));

  store.clear(Graph::kInferred);
  EXPECT_EQ(store.size(Graph::kInferred), 0u);
  EXPECT_TRUE(store.match(Graph::kInferred, TriplePattern{}).empty());
  EXPECT_TRUE(store.contains(Graph::kAsserted, jackal, type, robot));
  EXPECT_EQ(store.size(Graph::kLive), 1u);
  // Dropping a graph keeps the dictionary: ids stay valid.
  EXPECT_EQ(store.dictionary().term(*store.dictionary().find(robot)), robot);
}

TEST(Store, RemovalWithdrawsExactlyTheFactAndSurvivesCompaction) {
  Store store;
  const TermId p = store.intern(Term::iri("urn:has_value"));
  std::vector<Triple> all;
  for (TermId i = 0; i < 5000; ++i) {
    const Triple t{store.intern(Term::iri(std::string("urn:obs").append(std::to_string(i)))), p,
                   store.intern(Term::literal(std::to_string(i), kXsdInteger))};
    ASSERT_TRUE(store.add(Graph::kLive, t));
    all.push_back(t);
  }
  // A sliding window: the oldest 4000 leave, which compacts the rows on the way.
  for (std::size_t i = 0; i < 4000; ++i) {
    ASSERT_TRUE(store.remove(Graph::kLive, all[i]));
    ASSERT_FALSE(store.remove(Graph::kLive, all[i]));
    ASSERT_FALSE(store.contains(Graph::kLive, all[i]));
  }
  EXPECT_EQ(store.size(Graph::kLive), 1000u);
  EXPECT_EQ(store.triples(Graph::kLive), std::vector<Triple>(all.begin() + 4000, all.end()));
  EXPECT_EQ(store.match(Graph::kLive, TriplePattern{kAnyTerm, p, kAnyTerm}).size(), 1000u);
  EXPECT_TRUE(store.match(Graph::kLive, TriplePattern{all[10].s, kAnyTerm, kAnyTerm}).empty());
  EXPECT_EQ(store.match(Graph::kLive, TriplePattern{kAnyTerm, kAnyTerm, all[4100].o}),
            std::vector<Triple>{all[4100]});
  // A removed fact can come back.
  EXPECT_TRUE(store.add(Graph::kLive, all[10]));
  EXPECT_TRUE(store.contains(Graph::kLive, all[10]));
}

// Telemetry-shaped data (one observation, ten readings, each a distinct literal) stays within
// the 40 bytes a triple that the knowledge tier aims for (RDFox: 36.9), dictionary excluded.
TEST(Store, IndexesTelemetryInAtMostFortyBytesATriple) {
  for (const int observations : {5000, 30000}) {
    Store store;
    std::vector<TermId> predicates;
    for (int k = 0; k < 10; ++k) {
      predicates.push_back(store.intern(Term::iri(std::string("urn:p").append(std::to_string(k)))));
    }
    for (int i = 0; i < observations; ++i) {
      const TermId obs = store.intern(Term::iri(std::string("urn:obs").append(std::to_string(i))));
      for (int k = 0; k < 10; ++k) {
        const TermId value = store.intern(Term::literal(std::to_string(i * 10 + k), kXsdDouble));
        store.add(Graph::kLive, Triple{obs, predicates[k], value});
      }
    }
    const double bytes_per_triple = static_cast<double>(store.index_bytes(Graph::kLive)) /
                                    static_cast<double>(store.size(Graph::kLive));
    std::printf("%zu triples: %.1f index bytes per triple\n", store.size(Graph::kLive),
                bytes_per_triple);
    EXPECT_LE(bytes_per_triple, 40.0) << observations << " observations";
  }
}

TEST(Store, KeepsLiteralsOutOfSubjectAndPredicateIds) {
  Store store;
  const TermId iri = store.intern(Term::iri("urn:a"));
  const TermId literal = store.intern(Term::literal("urn:a"));
  EXPECT_FALSE(is_literal_id(iri));
  EXPECT_TRUE(is_literal_id(literal));
  store.add(Graph::kAsserted, Triple{iri, iri, literal});
  store.add(Graph::kAsserted, Triple{iri, iri, iri});
  EXPECT_EQ(store.match(Graph::kAsserted, TriplePattern{kAnyTerm, kAnyTerm, literal}),
            std::vector<Triple>{(Triple{iri, iri, literal})});
  EXPECT_EQ(store.match(Graph::kAsserted, TriplePattern{kAnyTerm, kAnyTerm, iri}),
            std::vector<Triple>{(Triple{iri, iri, iri})});
  std::vector<TermId> visited;
  store.dictionary().for_each([&](TermId id, const Term& t) {
    visited.push_back(id);
    EXPECT_EQ(store.dictionary().term(id), t);
  });
  EXPECT_EQ(visited, (std::vector<TermId>{iri, literal}));
}

}  // namespace
}  // namespace faultbench::kb
