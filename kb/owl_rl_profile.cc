#include "kb/owl_rl_profile.h"

#include <algorithm>
#include <optional>
#include <tuple>
#include <utility>

#include "kb/internal/swrl_vocabulary.h"
#include "kb/xsd_number.h"

namespace faultbench::kb {

namespace {

using internal::kOwlNs;
using internal::kRdfNs;
using internal::kRdfsNs;

// Predicates whose every use states an axiom the reasoner does not apply.
struct Unapplied {
  const char* local;  // in the OWL namespace
  const char* why;
};
constexpr Unapplied kPredicates[] = {
    {"minCardinality", "a minimum cardinality is outside OWL 2 RL"},
    {"minQualifiedCardinality", "a minimum cardinality is outside OWL 2 RL"},
    {"cardinality", "an exact cardinality is outside OWL 2 RL"},
    {"qualifiedCardinality", "an exact cardinality is outside OWL 2 RL"},
    {"hasSelf", "a self restriction is outside OWL 2 RL"},
    {"disjointUnionOf", "a disjoint union is outside OWL 2 RL"},
    {"withRestrictions", "a datatype restriction is outside OWL 2 RL"},
    {"datatypeComplementOf", "a datatype complement is outside OWL 2 RL"},
    {"onProperties", "an n-ary data range is outside OWL 2 RL"},
};

// Types whose every member states an axiom the reasoner does not apply.
constexpr Unapplied kTypes[] = {
    {"ReflexiveProperty", "a reflexive property is outside OWL 2 RL"},
};

// The kinds of class expression that OWL 2 RL allows as a subclass only: as a superclass (or in
// an equivalence, which makes them one) they would make new individuals or choices.
constexpr Unapplied kSubclassOnly[] = {
    {"someValuesFrom", "an existential restriction as a superclass is outside OWL 2 RL"},
    {"unionOf", "a union as a superclass is outside OWL 2 RL"},
    {"oneOf", "an enumeration as a superclass is outside OWL 2 RL"},
};

}  // namespace

std::vector<UnappliedAxiom> unapplied_axioms(const Store& store, Graph graph) {
  const Dictionary& dictionary = store.dictionary();
  const auto id = [&dictionary](const std::string& iri) { return dictionary.find(Term::iri(iri)); };
  std::vector<UnappliedAxiom> out;
  // Every triple of predicate `p` (and object `o`, unless kAnyTerm) as one unapplied axiom.
  const auto every = [&](std::optional<TermId> p, TermId o, const char* why) {
    if (!p) return;
    store.for_each_match(graph, {kAnyTerm, *p, o}, [&](const Triple& t) {
      out.push_back({t, why});
    });
  };
  for (const Unapplied& u : kPredicates) every(id(kOwlNs + u.local), kAnyTerm, u.why);
  const std::optional<TermId> type = id(kRdfNs + "type");
  for (const Unapplied& u : kTypes) {
    if (const std::optional<TermId> cls = id(kOwlNs + u.local)) every(type, *cls, u.why);
  }
  // OWL 2 RL allows maxima of 0 and 1 only (cls-maxc1/2, cls-maxqc1-4).
  for (const char* local : {"maxCardinality", "maxQualifiedCardinality"}) {
    const std::optional<TermId> p = id(kOwlNs + local);
    if (!p) continue;
    store.for_each_match(graph, {kAnyTerm, *p, kAnyTerm}, [&](const Triple& t) {
      const Term& bound = dictionary.term(t.o);
      const std::optional<XsdNumber> n =
          bound.is_literal() ? parse_xsd_number(bound.value, bound.datatype) : std::nullopt;
      if (!n || (n->exact != "0" && n->exact != "1")) {
        out.push_back({t, "a maximum cardinality other than 0 or 1 is outside OWL 2 RL"});
      }
    });
  }
  std::vector<std::pair<TermId, const char*>> subclass_only;  // the kinds this store names
  for (const Unapplied& u : kSubclassOnly) {
    if (const std::optional<TermId> kind = id(kOwlNs + u.local)) {
      subclass_only.emplace_back(*kind, u.why);
    }
  }
  for (const std::optional<TermId> p :
       {id(kRdfsNs + "subClassOf"), id(kOwlNs + "equivalentClass")}) {
    if (!p || subclass_only.empty()) continue;
    store.for_each_match(graph, {kAnyTerm, *p, kAnyTerm}, [&](const Triple& t) {
      for (const auto& [kind, why] : subclass_only) {
        if (store.any_match(graph, {t.o, kind, kAnyTerm})) out.push_back({t, why});
      }
    });
  }
  std::sort(out.begin(), out.end(), [](const UnappliedAxiom& a, const UnappliedAxiom& b) {
    return std::tie(a.triple.s, a.triple.p, a.triple.o, a.why) <
           std::tie(b.triple.s, b.triple.p, b.triple.o, b.why);
  });
  return out;
}

}  // namespace faultbench::kb
