#include "kb/internal/rule_plan.h"

#include <utility>

namespace faultbench::kb::internal {

namespace {

bool is_bound(const RuleTerm& t, const std::vector<bool>& bound) {
  return !t.is_variable || bound[t.variable];
}

void bind_variables(const TripleAtom& atom, std::vector<bool>& bound) {
  for (const RuleTerm* t : {&atom.s, &atom.p, &atom.o}) {
    if (t->is_variable) bound[t->variable] = true;
  }
}

// How selective the atom is once `bound` holds: bound positions first, and a bound predicate
// only breaks ties (it alone selects whole property extensions).
int selectivity(const TripleAtom& atom, const std::vector<bool>& bound) {
  const int s = is_bound(atom.s, bound), p = is_bound(atom.p, bound), o = is_bound(atom.o, bound);
  return 4 * (s + o) + 2 * p + (s && o ? 4 : 0);
}

// Whether every input of the built-in is bound (a binding built-in's first argument need not be).
bool ready(const BuiltinAtom& b, const std::vector<bool>& bound) {
  const bool binds = builtin_binds_first_argument(b.op);
  for (std::size_t i = binds ? 1 : 0; i < b.args.size(); ++i) {
    if (!is_bound(b.args[i], bound)) return false;
  }
  return true;
}

// Places the built-ins, in their order, as soon as their inputs are bound.
void place_builtins(const DatalogRule& rule, std::vector<bool>& bound, std::size_t& next,
                    std::vector<std::uint32_t>& out) {
  while (next < rule.builtins.size() && ready(rule.builtins[next], bound)) {
    const RuleTerm& first = rule.builtins[next].args.front();
    if (first.is_variable) bound[first.variable] = true;
    out.push_back(static_cast<std::uint32_t>(next++));
  }
}

// The atoms, most selective first (ties in body order); with `first` >= 0, that atom first.
Plan plan(const DatalogRule& rule, std::vector<bool> bound, std::vector<bool> done,
          int first = -1) {
  Plan result;
  std::size_t next_builtin = 0;
  place_builtins(rule, bound, next_builtin, result.first_builtins);
  for (;;) {
    int best = -1, best_score = -1;
    for (std::size_t i = 0; i < rule.body.size(); ++i) {
      if (done[i]) continue;
      const int score = selectivity(rule.body[i], bound);
      if (score > best_score) best = static_cast<int>(i), best_score = score;
    }
    if (first >= 0 && best >= 0) best = std::exchange(first, -1);
    if (best < 0) break;
    done[best] = true;
    bind_variables(rule.body[best], bound);
    PlanStep step;
    step.atom = static_cast<std::uint32_t>(best);
    place_builtins(rule, bound, next_builtin, step.builtins);
    result.steps.push_back(std::move(step));
  }
  return result;
}

// Whether `atom` may join the prefix: a constant predicate (and class, for rdf:type), no variable
// that only the seed fact or a built-in binds, and a link to what is bound (or no variable).
bool prefix_atom(const TripleAtom& atom, TermId type, const std::vector<bool>& bound,
                 const std::vector<bool>& seed_only, const std::vector<bool>& built) {
  if (atom.p.is_variable || (atom.p.constant == type && atom.o.is_variable)) return false;
  bool linked = true;
  for (const RuleTerm* t : {&atom.s, &atom.o}) {
    if (!t->is_variable) continue;
    if (seed_only[t->variable] || built[t->variable]) return false;
    linked = false;
  }
  for (const RuleTerm* t : {&atom.s, &atom.o}) {
    if (t->is_variable && bound[t->variable]) linked = true;
  }
  return linked;
}

// The plan starting with the first atom after `planned`'s first that scores as high, or an
// empty plan when none does.
Plan tied_alternative(const DatalogRule& rule, const std::vector<bool>& bound,
                      const std::vector<bool>& done, const Plan& planned) {
  if (planned.steps.empty()) return {};
  const std::uint32_t chosen = planned.steps[0].atom;
  const int score = selectivity(rule.body[chosen], bound);
  for (std::size_t i = 0; i < rule.body.size(); ++i) {
    if (done[i] || i == chosen || selectivity(rule.body[i], bound) != score) continue;
    return plan(rule, bound, done, static_cast<int>(i));
  }
  return {};
}

SignaturePlan signature_plan(const DatalogRule& rule, std::size_t seed, TermId type) {
  SignaturePlan result;
  const std::size_t n = rule.variable_names.size();
  const TripleAtom& atom = rule.body[seed];
  std::vector<bool> bound(n, false), seed_only(n, false), built(n, false);
  bind_variables(atom, seed_only);
  if (atom.p.is_variable) bound[atom.p.variable] = true;
  result.class_in_signature = !atom.p.is_variable && atom.p.constant == type && atom.o.is_variable;
  if (result.class_in_signature) bound[atom.o.variable] = true;
  for (std::size_t v = 0; v < n; ++v) seed_only[v] = seed_only[v] && !bound[v];
  for (const BuiltinAtom& b : rule.builtins) {
    if (builtin_binds_first_argument(b.op) && b.args.front().is_variable)
      built[b.args.front().variable] = true;
  }
  std::vector<bool> done(rule.body.size(), false);
  done[seed] = true;
  for (;;) {
    int best = -1, best_score = -1;
    for (std::size_t i = 0; i < rule.body.size(); ++i) {
      if (done[i] || !prefix_atom(rule.body[i], type, bound, seed_only, built)) continue;
      const int score = selectivity(rule.body[i], bound);
      if (score > best_score) best = static_cast<int>(i), best_score = score;
    }
    if (best < 0) break;
    done[best] = true;
    bind_variables(rule.body[best], bound);
    PlanStep step;
    step.atom = static_cast<std::uint32_t>(best);
    result.prefix.steps.push_back(std::move(step));
  }
  if (result.prefix.steps.empty()) return result;
  bind_variables(atom, bound);
  result.rest = plan(rule, bound, done);
  return result;
}

}  // namespace

CompiledRule compile_rule(DatalogRule rule, TermId type) {
  CompiledRule compiled;
  const std::size_t n = rule.variable_names.size();
  const std::vector<bool> none(rule.body.size(), false);
  for (std::size_t i = 0; i < rule.body.size(); ++i) {
    std::vector<bool> bound(n, false), done = none;
    bind_variables(rule.body[i], bound);
    done[i] = true;
    compiled.from_body.push_back(plan(rule, bound, done));
    compiled.from_signature.push_back(signature_plan(rule, i, type));
  }
  std::vector<bool> in_body(n, false);
  for (const TripleAtom& atom : rule.body) bind_variables(atom, in_body);
  for (const TripleAtom& head : rule.head) {
    std::vector<bool> bound(n, false);
    bind_variables(head, bound);
    compiled.from_head.push_back(plan(rule, bound, none));
    compiled.from_head_alternative.push_back(
        tied_alternative(rule, bound, none, compiled.from_head.back()));
    compiled.head_origin.push_back({head.s.is_variable && in_body[head.s.variable],
                                    head.o.is_variable && in_body[head.o.variable]});
  }
  compiled.from_nothing = plan(rule, std::vector<bool>(n, false), none);
  compiled.rule = std::move(rule);
  return compiled;
}

}  // namespace faultbench::kb::internal
