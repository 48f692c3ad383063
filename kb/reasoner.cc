#include "kb/reasoner.h"

#include <unordered_set>
#include <utility>

namespace faultbench::kb {

namespace {

constexpr const char* kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
constexpr const char* kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
constexpr const char* kOwl = "http://www.w3.org/2002/07/owl#";

TermId vocabulary(Store& store, const char* ns, const char* local) {
  return store.intern(Term::iri(std::string(ns).append(local)));
}

}  // namespace

std::string_view rule_name(Rule rule) {
  switch (rule) {
    case Rule::kCaxSco:
      return "cax-sco";
    case Rule::kScmSco:
      return "scm-sco";
    case Rule::kPrpDom:
      return "prp-dom";
    case Rule::kPrpRng:
      return "prp-rng";
    case Rule::kPrpSpo1:
      return "prp-spo1";
    case Rule::kPrpInv1:
      return "prp-inv1";
    case Rule::kPrpInv2:
      return "prp-inv2";
    case Rule::kPrpSymp:
      return "prp-symp";
    case Rule::kPrpTrp:
      return "prp-trp";
    case Rule::kCaxEqc1:
      return "cax-eqc1";
    case Rule::kCaxEqc2:
      return "cax-eqc2";
    case Rule::kScmSpo:
      return "scm-spo";
    case Rule::kScmDom1:
      return "scm-dom1";
    case Rule::kScmDom2:
      return "scm-dom2";
    case Rule::kScmRng1:
      return "scm-rng1";
    case Rule::kScmRng2:
      return "scm-rng2";
  }
  return "?";
}

Reasoner::Reasoner(Store& store)
    : store_(store),
      type_(vocabulary(store, kRdf, "type")),
      sub_class_of_(vocabulary(store, kRdfs, "subClassOf")),
      sub_property_of_(vocabulary(store, kRdfs, "subPropertyOf")),
      domain_(vocabulary(store, kRdfs, "domain")),
      range_(vocabulary(store, kRdfs, "range")),
      inverse_of_(vocabulary(store, kOwl, "inverseOf")),
      equivalent_class_(vocabulary(store, kOwl, "equivalentClass")),
      symmetric_(vocabulary(store, kOwl, "SymmetricProperty")),
      transitive_(vocabulary(store, kOwl, "TransitiveProperty")) {}

bool Reasoner::holds(const Triple& t) const {
  // Conclusions are mostly re-derivations of inferred facts: look there first.
  return store_.contains(Graph::kInferred, t) || store_.contains(Graph::kAsserted, t) ||
         store_.contains(Graph::kLive, t);
}

std::unordered_set<TermId> Reasoner::typed(TermId property_class) const {
  std::unordered_set<TermId> found;
  for_each_fact(TriplePattern{kAnyTerm, type_, property_class},
                [&found](const Triple& m) { found.insert(m.s); });
  return found;
}

template <typename Visit>
void Reasoner::for_each_fact(const TriplePattern& pattern, Visit visit) const {
  for (Graph g : kAllGraphs) store_.for_each_match(g, pattern, visit);
}

void Reasoner::fire(const Triple& t, std::vector<std::pair<Triple, Explanation>>* out) const {
  const auto conclude = [out](Rule rule, Triple conclusion, std::vector<Triple> premises) {
    out->emplace_back(conclusion, Explanation{rule, std::move(premises)});
  };
  const auto objects = [this](TermId s, TermId p) {
    std::vector<TermId> found;
    for_each_fact(TriplePattern{s, p, kAnyTerm},
                  [&found](const Triple& m) { found.push_back(m.o); });
    return found;
  };
  const auto subjects = [this](TermId p, TermId o) {
    std::vector<TermId> found;
    for_each_fact(TriplePattern{kAnyTerm, p, o},
                  [&found](const Triple& m) { found.push_back(m.s); });
    return found;
  };
  const auto uses_of = [this](TermId p) {
    std::vector<Triple> found;
    for_each_fact(TriplePattern{kAnyTerm, p, kAnyTerm},
                  [&found](const Triple& m) { found.push_back(m); });
    return found;
  };

  // Schema triples as the first premise: join with the facts that use the class or property.
  if (t.p == sub_class_of_) {
    for (TermId x : subjects(type_, t.s)) {
      conclude(Rule::kCaxSco, {x, type_, t.o}, {t, {x, type_, t.s}});
    }
    for (TermId c3 : objects(t.o, sub_class_of_)) {
      conclude(Rule::kScmSco, {t.s, sub_class_of_, c3}, {t, {t.o, sub_class_of_, c3}});
    }
    for (TermId c1 : subjects(sub_class_of_, t.s)) {
      conclude(Rule::kScmSco, {c1, sub_class_of_, t.o}, {{c1, sub_class_of_, t.s}, t});
    }
  }
  if (t.p == domain_) {
    for (const Triple& u : uses_of(t.s)) conclude(Rule::kPrpDom, {u.s, type_, t.o}, {t, u});
  }
  if (t.p == range_) {
    for (const Triple& u : uses_of(t.s)) conclude(Rule::kPrpRng, {u.o, type_, t.o}, {t, u});
  }
  if (t.p == sub_property_of_) {
    for (const Triple& u : uses_of(t.s)) conclude(Rule::kPrpSpo1, {u.s, t.o, u.o}, {t, u});
  }
  if (t.p == inverse_of_) {
    for (const Triple& u : uses_of(t.s)) conclude(Rule::kPrpInv1, {u.o, t.o, u.s}, {t, u});
    for (const Triple& u : uses_of(t.o)) conclude(Rule::kPrpInv2, {u.o, t.s, u.s}, {t, u});
  }
  if (t.p == type_ && t.o == symmetric_) {
    for (const Triple& u : uses_of(t.s)) conclude(Rule::kPrpSymp, {u.o, t.s, u.s}, {t, u});
  }
  if (t.p == type_ && t.o == transitive_) {
    for (const Triple& u : uses_of(t.s)) {
      for (TermId z : objects(u.o, t.s)) {
        conclude(Rule::kPrpTrp, {u.s, t.s, z}, {t, u, {u.o, t.s, z}});
      }
    }
  }

  if (t.p == equivalent_class_) {
    for (TermId x : subjects(type_, t.s)) {
      conclude(Rule::kCaxEqc1, {x, type_, t.o}, {t, {x, type_, t.s}});
    }
    for (TermId x : subjects(type_, t.o)) {
      conclude(Rule::kCaxEqc2, {x, type_, t.s}, {t, {x, type_, t.o}});
    }
  }
  // The schema rules: subClassOf and subPropertyOf chains carry domains and ranges along.
  if (t.p == sub_property_of_) {
    for (TermId p3 : objects(t.o, sub_property_of_)) {
      conclude(Rule::kScmSpo, {t.s, sub_property_of_, p3}, {t, {t.o, sub_property_of_, p3}});
    }
    for (TermId p1 : subjects(sub_property_of_, t.s)) {
      conclude(Rule::kScmSpo, {p1, sub_property_of_, t.o}, {{p1, sub_property_of_, t.s}, t});
    }
    for (TermId c : objects(t.o, domain_)) {
      conclude(Rule::kScmDom2, {t.s, domain_, c}, {{t.o, domain_, c}, t});
    }
    for (TermId c : objects(t.o, range_)) {
      conclude(Rule::kScmRng2, {t.s, range_, c}, {{t.o, range_, c}, t});
    }
  }
  if (t.p == domain_ || t.p == range_) {
    const bool dom = t.p == domain_;
    for (TermId c2 : objects(t.o, sub_class_of_)) {
      conclude(dom ? Rule::kScmDom1 : Rule::kScmRng1, {t.s, t.p, c2},
               {t, {t.o, sub_class_of_, c2}});
    }
    for (TermId p1 : subjects(sub_property_of_, t.s)) {
      conclude(dom ? Rule::kScmDom2 : Rule::kScmRng2, {p1, t.p, t.o},
               {t, {p1, sub_property_of_, t.s}});
    }
  }
  if (t.p == sub_class_of_) {
    for (TermId p : subjects(domain_, t.s)) {
      conclude(Rule::kScmDom1, {p, domain_, t.o}, {{p, domain_, t.s}, t});
    }
    for (TermId p : subjects(range_, t.s)) {
      conclude(Rule::kScmRng1, {p, range_, t.o}, {{p, range_, t.s}, t});
    }
  }

  // `t` as the data premise: join with the schema triples about its class or property.
  if (t.p == type_) {
    for (TermId c2 : objects(t.o, sub_class_of_)) {
      conclude(Rule::kCaxSco, {t.s, type_, c2}, {{t.o, sub_class_of_, c2}, t});
    }
    for (TermId c2 : objects(t.o, equivalent_class_)) {
      conclude(Rule::kCaxEqc1, {t.s, type_, c2}, {{t.o, equivalent_class_, c2}, t});
    }
    for (TermId c1 : subjects(equivalent_class_, t.o)) {
      conclude(Rule::kCaxEqc2, {t.s, type_, c1}, {{c1, equivalent_class_, t.o}, t});
    }
  }
  for (TermId c : objects(t.p, domain_)) {
    conclude(Rule::kPrpDom, {t.s, type_, c}, {{t.p, domain_, c}, t});
  }
  for (TermId c : objects(t.p, range_)) {
    conclude(Rule::kPrpRng, {t.o, type_, c}, {{t.p, range_, c}, t});
  }
  for (TermId p2 : objects(t.p, sub_property_of_)) {
    conclude(Rule::kPrpSpo1, {t.s, p2, t.o}, {{t.p, sub_property_of_, p2}, t});
  }
  for (TermId p2 : objects(t.p, inverse_of_)) {
    conclude(Rule::kPrpInv1, {t.o, p2, t.s}, {{t.p, inverse_of_, p2}, t});
  }
  for (TermId p1 : subjects(inverse_of_, t.p)) {
    conclude(Rule::kPrpInv2, {t.o, p1, t.s}, {{p1, inverse_of_, t.p}, t});
  }
  if (symmetric_properties_.count(t.p) != 0) {
    conclude(Rule::kPrpSymp, {t.o, t.p, t.s}, {{t.p, type_, symmetric_}, t});
  }
  if (transitive_properties_.count(t.p) != 0) {
    const Triple transitive{t.p, type_, transitive_};
    for (TermId z : objects(t.o, t.p)) {
      conclude(Rule::kPrpTrp, {t.s, t.p, z}, {transitive, t, {t.o, t.p, z}});
    }
    for (TermId w : subjects(t.p, t.s)) {
      conclude(Rule::kPrpTrp, {w, t.p, t.o}, {transitive, {w, t.p, t.s}, t});
    }
  }
}

MaterialiseStats Reasoner::materialise() {
  store_.clear(Graph::kInferred);
  explanations_.clear();
  MaterialiseStats stats;
  std::vector<Triple> delta = store_.triples(Graph::kAsserted);
  for (const Triple& t : store_.triples(Graph::kLive)) delta.push_back(t);
  std::vector<std::pair<Triple, Explanation>> conclusions;
  while (!delta.empty()) {
    ++stats.rounds;
    // A property typed symmetric or transitive during this round is joined with its uses when
    // that type triple itself fires, next round; so a snapshot per round loses nothing.
    symmetric_properties_ = typed(symmetric_);
    transitive_properties_ = typed(transitive_);
    std::vector<Triple> next;
    for (const Triple& t : delta) {
      conclusions.clear();
      fire(t, &conclusions);
      for (auto& [conclusion, explanation] : conclusions) {
        if (is_literal_id(conclusion.s) || is_literal_id(conclusion.p)) continue;
        if (holds(conclusion)) continue;
        store_.add(Graph::kInferred, conclusion);
        explanations_.emplace(conclusion, std::move(explanation));
        next.push_back(conclusion);
      }
    }
    stats.inferred += next.size();
    delta = std::move(next);
  }
  return stats;
}

const Explanation* Reasoner::explain(const Triple& triple) const {
  const auto it = explanations_.find(triple);
  return it == explanations_.end() ? nullptr : &it->second;
}

}  // namespace faultbench::kb
