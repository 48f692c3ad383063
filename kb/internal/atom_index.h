#pragma once
// Rule atoms indexed by what a fact must have to unify with them, so that a new or removed fact
// only meets the rules it can match.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kb/rule.h"

namespace faultbench::kb::internal {

// Where a rule atom sits: which rule, which atom (of its body or of its head).
struct AtomRef {
  std::uint32_t rule;
  std::uint32_t atom;
};

// Rule atoms indexed by what a fact must have to unify with them: a constant predicate (and for
// rdf:type a constant class), or nothing (a variable predicate meets every fact).
class AtomIndex {
 public:
  void add(const TripleAtom& atom, AtomRef ref, TermId type) {
    if (atom.p.is_variable) {
      any_predicate_.push_back(ref);
    } else if (atom.p.constant == type && !atom.o.is_variable) {
      by_class_[atom.o.constant].push_back(ref);
    } else {
      by_predicate_[atom.p.constant].push_back(ref);
    }
  }
  void clear() {
    by_predicate_.clear();
    by_class_.clear();
    any_predicate_.clear();
  }
  // Calls `visit` for every atom `t` may unify with (constants still to be checked by unify).
  template <typename Visit>
  void for_each(const Triple& t, TermId type, Visit visit) const {
    if (const auto it = by_predicate_.find(t.p); it != by_predicate_.end()) {
      for (const AtomRef& r : it->second) visit(r);
    }
    if (t.p == type) {
      if (const auto it = by_class_.find(t.o); it != by_class_.end()) {
        for (const AtomRef& r : it->second) visit(r);
      }
    }
    for (const AtomRef& r : any_predicate_) visit(r);
  }

 private:
  std::unordered_map<TermId, std::vector<AtomRef>> by_predicate_;
  std::unordered_map<TermId, std::vector<AtomRef>> by_class_;
  std::vector<AtomRef> any_predicate_;
};

}  // namespace faultbench::kb::internal
