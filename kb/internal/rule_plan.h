#pragma once
// A rule compiled for evaluation: for each way a fact can enter it (as one body atom, when new;
// as one head atom, when it must be re-derived) the order in which to match the other atoms,
// most-bound first, and the point after which each built-in has its inputs.

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "kb/rule.h"

namespace faultbench::kb::internal {

struct TripleHash {
  std::size_t operator()(const Triple& t) const {
    std::uint64_t h = t.s * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + t.p * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + t.o * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};
using TripleSet = std::unordered_set<Triple, TripleHash>;

// One body atom to match, then the built-ins (indexes into rule.builtins) it makes evaluable.
struct PlanStep {
  std::uint32_t atom = 0;
  std::vector<std::uint32_t> builtins;
};

// Built-ins evaluable from the seed bindings alone, then the atoms in matching order.
struct Plan {
  std::vector<std::uint32_t> first_builtins;
  std::vector<PlanStep> steps;
};

// Entering a rule through one body atom when part of the match depends on the fact's signature
// alone: its predicate, and for an atom (?x rdf:type ?c) its class. The prefix atoms (schema
// atoms such as prp-dom's (?p rdfs:domain ?c) or cax-sco's (?c1 rdfs:subClassOf ?c2)) read
// only the signature's variables and each other's, so their matches can be found once per
// signature and reused for every fact that has it; `rest` matches the other atoms per fact.
// A prefix atom has a constant predicate (and, for rdf:type, a constant class), so the facts
// that can change its matches are found through an atom index; it reads no variable a binding
// built-in binds.
struct SignaturePlan {
  Plan prefix;                      // steps with no built-ins; none: no such plan
  bool class_in_signature = false;  // the seed is (?x rdf:type ?c): ?c comes with the signature
  Plan rest;                        // after the seed and the prefix are bound
};

// Where a head atom's subject and object come from: a variable that some body atom binds puts
// there a term that every match's premises name.
struct HeadOrigin {
  bool subject_in_body = false;
  bool object_in_body = false;
};

struct CompiledRule {
  DatalogRule rule;
  std::vector<Plan> from_body;  // [i]: body atom i is the seed (the new or removed fact)
  std::vector<SignaturePlan> from_signature;  // [i]: the same, with the prefix cached
  std::vector<Plan> from_head;                // [k]: head atom k is bound to the fact to re-derive
  // [k]: when another atom tied with from_head[k]'s first (cax-sco re-deriving (x rdf:type C):
  // C's subclasses or x's types), the plan that starts with it; the joiner takes the one whose
  // first walk is shorter in the facts at hand. No steps: no tie.
  std::vector<Plan> from_head_alternative;
  std::vector<HeadOrigin> head_origin;  // [k]
  Plan from_nothing;                    // no seed: every atom (a rule whose body is all constants)
};

// Plans the rule, which validate_rule accepts; `type` is rdf:type's id.
CompiledRule compile_rule(DatalogRule rule, TermId type);

// The signature of fact `t`: its predicate, and its class when the predicate is `type`
// (kAnyTerm elsewhere). Facts with one signature share the prefix matches of a SignaturePlan.
inline Triple signature_of(const Triple& t, TermId type) {
  return Triple{kAnyTerm, t.p, t.p == type ? t.o : kAnyTerm};
}

// Binds the variables of `atom` to the positions of `t`; false when a constant or an already
// bound variable disagrees. Variables it binds are appended to `trail`.
inline bool unify(const TripleAtom& atom, const Triple& t, std::vector<TermId>& bindings,
                  std::vector<std::uint32_t>& trail) {
  const RuleTerm* terms[3] = {&atom.s, &atom.p, &atom.o};
  const TermId values[3] = {t.s, t.p, t.o};
  for (int i = 0; i < 3; ++i) {
    const RuleTerm& term = *terms[i];
    if (!term.is_variable) {
      if (term.constant != values[i]) return false;
    } else if (bindings[term.variable] == kAnyTerm) {
      bindings[term.variable] = values[i];
      trail.push_back(term.variable);
    } else if (bindings[term.variable] != values[i]) {
      return false;
    }
  }
  return true;
}

// The atom with bound variables replaced by their terms and unbound ones by kAnyTerm.
inline Triple instantiate(const TripleAtom& atom, const std::vector<TermId>& bindings) {
  const auto value = [&bindings](const RuleTerm& t) {
    return t.is_variable ? bindings[t.variable] : t.constant;
  };
  return Triple{value(atom.s), value(atom.p), value(atom.o)};
}

}  // namespace faultbench::kb::internal
