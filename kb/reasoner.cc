#include "kb/reasoner.h"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "base/check.h"
#include "kb/internal/atom_index.h"
#include "kb/internal/join.h"
#include "kb/internal/owl_rl_rules.h"
#include "kb/internal/rule_plan.h"

namespace faultbench::kb {

using internal::ListVocabulary;
using internal::owl_rl_list_rules;
using internal::owl_rl_rules;

namespace {

// A conclusion waiting to be stored once the walk that found it is over.
struct Conclusion {
  Triple triple;
  std::uint32_t rule;
  std::vector<Triple> premises;
};

}  // namespace

class Reasoner::Engine {
 public:
  explicit Engine(Store& store)
      : store_(store),
        type_(store.intern(Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"))),
        same_as_(store.intern(Term::iri("http://www.w3.org/2002/07/owl#sameAs"))),
        owl_rules_(owl_rl_rules(store)),
        list_vocabulary_(store),
        view_(store),
        prefix_joiner_(store, view_) {}

  // `store` holds what other.store_ does, term ids and all: every member but the views of the
  // store is copied as it is; the clash lists point into this engine's own clashes_.
  Engine(const Engine& other, Store& store)
      : store_(store),
        type_(other.type_),
        same_as_(other.same_as_),
        owl_rules_(other.owl_rules_),
        list_vocabulary_(other.list_vocabulary_),
        extra_rules_(other.extra_rules_),
        rules_(other.rules_),
        compiled_valid_(other.compiled_valid_),
        body_index_(other.body_index_),
        head_index_(other.head_index_),
        materialised_(other.materialised_),
        rule_constants_(other.rule_constants_),
        active_(other.active_),
        atom_matched_(other.atom_matched_),
        unmatched_(other.unmatched_),
        unmatched_index_(other.unmatched_index_),
        prefix_index_(other.prefix_index_),
        view_(store),
        prefix_joiner_(store, view_),
        candidates_(other.candidates_),
        tuples_(other.tuples_),
        stale_tuples_(other.stale_tuples_),
        literal_memo_(other.literal_memo_),
        unbound_(other.unbound_),
        explanations_(other.explanations_),
        clashes_(other.clashes_),
        listed_(other.listed_),
        listed_valid_(other.listed_valid_) {
    for (Graph g : kAllGraphs) FB_CHECK(store.size(g) == other.store_.size(g));
    FB_CHECK(store.dictionary().size() == other.store_.dictionary().size());
    for (const auto& [fact, list] : other.clashes_by_fact_) {
      std::vector<const Inconsistency*>& mine = clashes_by_fact_[fact];
      for (const Inconsistency* c : list) mine.push_back(&*clashes_.find(*c));
    }
  }

  void add_rules(std::vector<DatalogRule> rules) {
    for (const DatalogRule& r : rules) validate_rule(r);
    for (DatalogRule& r : rules) extra_rules_.push_back(std::move(r));
    compiled_valid_ = false;
    materialised_ = false;
  }

  MaterialiseStats materialise() {
    materialised_ = true;
    compiled_valid_ = false;  // the list rules follow the store's lists
    compile();
    store_.clear(Graph::kInferred);
    explanations_.clear();
    clashes_.clear();
    clashes_by_fact_.clear();
    listed_valid_ = false;
    recompute_activity();
    std::vector<Triple> delta = store_.triples(Graph::kAsserted);
    for (const Triple& t : store_.triples(Graph::kLive)) delta.push_back(t);
    MaterialiseStats stats;
    // Rules whose body is all constants have no variable to seed: match them once.
    const internal::FactView view(store_);
    internal::Joiner joiner(store_, view, &literal_memo_);
    std::vector<Conclusion> pending;
    MatchContext ctx{&view, &pending};
    const internal::Joiner::OnMatch on_match = collector(ctx);
    for (std::uint32_t r = 0; r < rules_.size(); ++r) {
      if (has_variables(rules_[r].rule)) continue;
      ctx.rule = r;
      joiner.all(rules_[r], on_match);
    }
    for (Conclusion& c : pending) stats.inferred += store_conclusion(std::move(c), &delta);
    const auto [inferred, rounds] = saturate(std::move(delta));
    stats.inferred += inferred;
    stats.rounds = rounds;
    return stats;
  }

  UpdateStats add(Graph graph, const std::vector<Triple>& triples) {
    FB_CHECK(graph != Graph::kInferred);
    UpdateStats stats;
    bool lists_changed = false;
    std::vector<Triple> delta;
    for (const Triple& t : triples) {
      if (!store_.add(graph, t)) continue;
      ++stats.changed;
      lists_changed |= list_vocabulary_.touches(t);
      if (store_.contains(other(graph), t)) continue;  // held already
      if (store_.remove(Graph::kInferred, t)) {
        // It followed already: now it is stated instead, and its consequences are all there.
        explanations_.erase(t);
        ++stats.withdrawn;
        continue;
      }
      delta.push_back(t);
    }
    if (!materialised_ || lists_changed) return recompute(stats);
    for (const Triple& t : delta) note_fact(t);
    stats.inferred = saturate(std::move(delta)).first;
    return stats;
  }

  UpdateStats remove(Graph graph, const std::vector<Triple>& triples) {
    FB_CHECK(graph != Graph::kInferred);
    UpdateStats stats;
    bool lists_changed = false;
    std::vector<Triple> seeds;
    // Whether a seed may match a signature plan's prefix: then the cached prefix matches (of the
    // store without the seeds) are not those of the state before the removal.
    bool seeds_in_prefixes = false;
    for (const Triple& t : triples) {
      if (!store_.remove(graph, t)) continue;
      ++stats.changed;
      lists_changed |= list_vocabulary_.touches(t);
      if (store_.contains(other(graph), t)) continue;
      seeds.push_back(t);
      seeds_in_prefixes |= prefix_fact_changed(t);
    }
    if (!materialised_ || lists_changed) return recompute(stats);
    if (seeds.empty()) return stats;

    // 1. Over-delete: every inferred triple with a derivation, in the state before the removal,
    // that uses a removed or over-deleted triple.
    removed_.assign(seeds);
    const internal::ExtraFacts& removed = removed_;
    const std::vector<TermId> gone_terms = vanishing(seeds);
    std::vector<Triple> doomed = overdelete(seeds, removed, !seeds_in_prefixes, gone_terms);
    stats.overdeleted = doomed.size();
    for (const Triple& t : doomed) {
      store_.remove(Graph::kInferred, t);
      explanations_.erase(t);
      prefix_fact_changed(t);
    }
    // 2. Re-derive, in one step from what remains, each over-deleted triple (and each removed
    // one, which may still follow) that has another derivation.
    std::vector<Triple> delta;
    for (const Triple& t : seeds) doomed.push_back(t);
    rederive(doomed, gone_terms, &delta);
    stats.rederived = delta.size();
    // 3. Propagate the re-derived triples: what they derive, over-deleted or not, follows again.
    const std::size_t propagated = saturate(delta).first;
    stats.inferred = delta.size() + propagated;
    for (std::size_t i = 0; i < stats.overdeleted; ++i) {
      if (!store_.contains(Graph::kInferred, doomed[i])) ++stats.withdrawn;
    }
    drop_clashes_that_no_longer_hold(doomed);
    return stats;
  }

  const Explanation* explain(const Triple& t) const {
    const auto it = explanations_.find(t);
    return it == explanations_.end() ? nullptr : &it->second;
  }

  const std::vector<Inconsistency>& inconsistencies() const {
    if (!listed_valid_) {
      listed_.assign(clashes_.begin(), clashes_.end());
      listed_valid_ = true;
    }
    return listed_;
  }

 private:
  static Graph other(Graph g) { return g == Graph::kAsserted ? Graph::kLive : Graph::kAsserted; }

  bool holds_explicitly(const Triple& t) const {
    return store_.contains(Graph::kAsserted, t) || store_.contains(Graph::kLive, t);
  }

  UpdateStats recompute(UpdateStats stats) {
    stats.withdrawn = store_.size(Graph::kInferred);
    stats.inferred = materialise().inferred;
    stats.recomputed = true;
    return stats;
  }

  // The IRIs and blank nodes of `seeds` (removed) that no stated fact and no rule names any more:
  // a tick that left the window. An inferred fact naming one has lost every derivation: each
  // position of a head is a constant, a literal a built-in made, or a variable a body atom
  // binds, so some premise would name it too (by induction, none is left).
  std::vector<TermId> vanishing(const std::vector<Triple>& seeds) const {
    std::vector<TermId> out, looked_at;
    const auto stated = [&](const TriplePattern& pattern) {
      return store_.any_match(Graph::kAsserted, pattern) || store_.any_match(Graph::kLive, pattern);
    };
    for (const Triple& t : seeds) {
      for (const TermId term : {t.s, t.o}) {
        if (is_literal_id(term) ||
            std::find(looked_at.begin(), looked_at.end(), term) != looked_at.end()) {
          continue;
        }
        looked_at.push_back(term);
        if (rule_constants_.count(term) != 0 || stated({term, kAnyTerm, kAnyTerm}) ||
            stated({kAnyTerm, kAnyTerm, term}) || stated({kAnyTerm, term, kAnyTerm})) {
          continue;
        }
        out.push_back(term);
      }
    }
    return out;
  }

  // Whether every head atom of `rule` names a vanishing term that `seed`, entering through body
  // atom `atom`, binds: its conclusions are over-deleted already (see vanishing).
  static bool concludes_only_about(const std::vector<TermId>& vanishing,
                                   const internal::CompiledRule& rule, std::uint32_t atom,
                                   const Triple& seed) {
    if (vanishing.empty() || rule.rule.head.empty()) return false;
    const TripleAtom& a = rule.rule.body[atom];
    const auto gone = [&](const RuleTerm& term, TermId value) {
      return term.is_variable &&
             std::find(vanishing.begin(), vanishing.end(), value) != vanishing.end();
    };
    std::uint32_t bound[3];
    std::size_t n = 0;
    if (gone(a.s, seed.s)) bound[n++] = a.s.variable;
    if (gone(a.o, seed.o)) bound[n++] = a.o.variable;
    if (n == 0) return false;
    const auto names = [&](const RuleTerm& term) {
      return term.is_variable && std::find(bound, bound + n, term.variable) != bound + n;
    };
    for (const TripleAtom& h : rule.rule.head) {
      if (!names(h.s) && !names(h.p) && !names(h.o)) return false;
    }
    return true;
  }

  // Whether a match of `rule` may conclude a triple the inferred graph holds, which is all that
  // over-deletion withdraws: not when it has no head, nor when each head atom's predicate is a
  // constant that no inferred triple has (prp-fp's owl:sameAs, where nothing is inferred the
  // same as anything else). The inferred graph does not change while over-deletion looks.
  bool may_withdraw(const internal::CompiledRule& rule) const {
    for (const TripleAtom& h : rule.rule.head) {
      if (h.p.is_variable ||
          store_.any_match(Graph::kInferred, {kAnyTerm, h.p.constant, kAnyTerm})) {
        return true;
      }
    }
    return false;
  }

  // DRed's over-deletion: the inferred triples with a derivation, in the state before the removal
  // (the store plus `removed`), that uses a seed or another over-deleted triple; in the order
  // found. The inferred triples naming a `vanishing` term are taken first, without a join, and
  // no rule is entered whose conclusions could only be such. With `cached_prefixes`, each triple
  // meets only its signature's candidates, with their cached prefix matches (as saturate does):
  // valid while no seed can match a prefix atom, since the over-deleted triples are all still
  // stored.
  std::vector<Triple> overdelete(const std::vector<Triple>& seeds,
                                 const internal::ExtraFacts& removed, bool cached_prefixes,
                                 const std::vector<TermId>& vanishing) {
    const internal::FactView before(store_, &removed);
    internal::Joiner joiner(store_, before, &literal_memo_);
    internal::TripleSet doomed;
    std::vector<Triple> order;
    std::vector<Triple> work = seeds;
    for (const TermId term : vanishing) {
      for (const TriplePattern& pattern :
           {TriplePattern{term, kAnyTerm, kAnyTerm}, TriplePattern{kAnyTerm, kAnyTerm, term},
            TriplePattern{kAnyTerm, term, kAnyTerm}}) {
        store_.for_each_match(Graph::kInferred, pattern, [&](const Triple& t) {
          if (doomed.insert(t).second) {
            order.push_back(t);
            work.push_back(t);
          }
        });
      }
    }
    std::uint32_t rule = 0;
    const internal::Joiner::OnMatch on_match = [&](const std::vector<Triple>&,
                                                   const std::vector<TermId>& bindings) {
      for (const TripleAtom& atom : rules_[rule].rule.head) {
        const Triple h = internal::instantiate(atom, bindings);
        if (store_.contains(Graph::kInferred, h) && doomed.insert(h).second) {
          order.push_back(h);
          work.push_back(h);
        }
      }
      return true;
    };
    for (std::size_t i = 0; i < work.size(); ++i) {
      const Triple t = work[i];
      if (cached_prefixes) {
        // Indexed: a new signature's prefix walk appends to tuples_.
        const std::vector<Candidate>& list = candidates(t);
        for (std::size_t c = 0; c < list.size(); ++c) {
          const Candidate cand = list[c];
          if (!object_fits(cand, t) || !subject_fits(cand, t, before)) continue;
          if (!may_withdraw(rules_[cand.rule])) continue;
          if (concludes_only_about(vanishing, rules_[cand.rule], cand.atom, t)) continue;
          rule = cand.rule;
          if (cand.count == 0) {
            joiner.from_body(rules_[rule], cand.atom, t, on_match);
          } else {
            joiner.from_body_with_prefix(rules_[rule], cand.atom, t, tuples_.data() + cand.first,
                                         cand.count, on_match);
          }
        }
        continue;
      }
      body_index_.for_each(t, type_, [&](const internal::AtomRef& ref) {
        if (!active_[ref.rule] || !may_withdraw(rules_[ref.rule])) return;
        if (concludes_only_about(vanishing, rules_[ref.rule], ref.atom, t)) return;
        rule = ref.rule;
        joiner.from_body(rules_[ref.rule], ref.atom, t, on_match);
      });
    }
    return order;
  }

  // Stores each candidate that has a derivation from the facts stored now; they join `delta`.
  void rederive(const std::vector<Triple>& candidates, const std::vector<TermId>& vanishing,
                std::vector<Triple>* delta) {
    const internal::FactView now(store_);
    internal::Joiner joiner(store_, now, &literal_memo_);
    std::uint32_t rule = 0;
    bool found = false;
    std::vector<Triple> why;
    const internal::Joiner::OnMatch on_match = [&](const std::vector<Triple>& premises,
                                                   const std::vector<TermId>&) {
      found = true;
      why = premises;
      return false;
    };
    // A term no fact names any more (a tick that left the window, with all it derived) cannot
    // come through a head position that a body atom binds: some premise would name it. The
    // answers are kept (candidates share their subjects) until a triple is stored.
    std::vector<std::pair<TermId, bool>> asked;
    const auto named = [&](TermId term) {
      if (is_literal_id(term)) return true;  // literal objects: not worth the walk
      for (const auto& [t, answer] : asked) {
        if (t == term) return answer;
      }
      const bool answer = now.any({term, kAnyTerm, kAnyTerm}) ||
                          now.any({kAnyTerm, kAnyTerm, term}) ||
                          now.any({kAnyTerm, term, kAnyTerm});
      asked.emplace_back(term, answer);
      return answer;
    };
    const auto vanished = [&vanishing](TermId term) {
      return std::find(vanishing.begin(), vanishing.end(), term) != vanishing.end();
    };
    for (const Triple& t : candidates) {
      if (!storable(t) || now.contains(t)) continue;
      // Naming a term that vanished (vanishing()), it has no derivation left.
      if (vanished(t.s) || vanished(t.p) || vanished(t.o)) continue;
      found = false;
      const bool subject_named = named(t.s);
      const bool object_named = named(t.o);
      head_index_.for_each(t, type_, [&](const internal::AtomRef& ref) {
        if (found || !active_[ref.rule]) return;
        const internal::HeadOrigin& origin = rules_[ref.rule].head_origin[ref.atom];
        if ((!subject_named && origin.subject_in_body) ||
            (!object_named && origin.object_in_body)) {
          return;
        }
        rule = ref.rule;
        joiner.from_head(rules_[ref.rule], ref.atom, t, on_match);
        if (found) {
          asked.clear();
          store_.add(Graph::kInferred, t);
          note_fact(t);
          explanations_.insert_or_assign(t, Explanation{rules_[rule].rule.name, why});
          delta->push_back(t);
        }
      });
    }
  }

  // A clash is one match of a headless rule: it stays exactly while all its facts hold. Only
  // the clashes of `gone` (facts that were removed or over-deleted) are looked at, through the
  // index of clashes by fact.
  void drop_clashes_that_no_longer_hold(const std::vector<Triple>& gone) {
    for (const Triple& t : gone) {
      if (store_.contains(Graph::kInferred, t) || holds_explicitly(t)) continue;
      const auto it = clashes_by_fact_.find(t);
      if (it == clashes_by_fact_.end()) continue;
      const std::vector<const Inconsistency*> withdrawn = std::move(it->second);
      clashes_by_fact_.erase(it);
      for (const Inconsistency* clash : withdrawn) {
        for (const Triple& f : clash->facts) {
          if (f == t) continue;
          const auto other = clashes_by_fact_.find(f);
          if (other == clashes_by_fact_.end()) continue;
          std::vector<const Inconsistency*>& list = other->second;
          list.erase(std::remove(list.begin(), list.end(), clash), list.end());
          if (list.empty()) clashes_by_fact_.erase(other);
        }
        clashes_.erase(clashes_.find(*clash));
        listed_valid_ = false;
      }
    }
  }

  static bool has_variables(const DatalogRule& rule) { return !rule.variable_names.empty(); }

  void compile() {
    if (compiled_valid_) return;
    rules_.clear();
    body_index_.clear();
    head_index_.clear();
    prefix_index_.clear();
    for (const DatalogRule& r : owl_rules_) rules_.push_back(internal::compile_rule(r, type_));
    for (DatalogRule& r : owl_rl_list_rules(store_)) {
      rules_.push_back(internal::compile_rule(std::move(r), type_));
    }
    for (const DatalogRule& r : extra_rules_) rules_.push_back(internal::compile_rule(r, type_));
    for (std::uint32_t r = 0; r < rules_.size(); ++r) {
      const DatalogRule& rule = rules_[r].rule;
      for (std::uint32_t a = 0; a < rule.body.size(); ++a) {
        body_index_.add(rule.body[a], internal::AtomRef{r, a}, type_);
        for (const internal::PlanStep& step : rules_[r].from_signature[a].prefix.steps) {
          prefix_index_.add(rule.body[step.atom], internal::AtomRef{r, step.atom}, type_);
        }
      }
      for (std::uint32_t a = 0; a < rule.head.size(); ++a) {
        head_index_.add(rule.head[a], internal::AtomRef{r, a}, type_);
      }
    }
    active_.assign(rules_.size(), 1);
    rule_constants_.clear();
    for (const internal::CompiledRule& compiled : rules_) {
      const DatalogRule& rule = compiled.rule;
      for (const auto* atoms : {&rule.body, &rule.head}) {
        for (const TripleAtom& a : *atoms) {
          for (const RuleTerm* term : {&a.s, &a.p, &a.o}) {
            if (!term->is_variable) rule_constants_.insert(term->constant);
          }
        }
      }
      for (const BuiltinAtom& b : rule.builtins) {
        for (const RuleTerm& term : b.args) {
          if (!term.is_variable) rule_constants_.insert(term.constant);
        }
      }
    }
    forget_signatures();
    compiled_valid_ = true;
  }

  // A rule can only fire once each body atom, read as a pattern of its constants, has a match.
  // The flags are computed at materialisation and then only ever switched on, as facts are
  // stored (note_fact): a stale "active" costs a useless join, never a missed one, and a rule
  // is active by the time the last premise of any of its matches is fired.
  void recompute_activity() {
    const internal::FactView view(store_);
    atom_matched_.resize(rules_.size());
    unmatched_.assign(rules_.size(), 0);
    unmatched_index_.clear();
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      const DatalogRule& rule = rules_[r].rule;
      if (unbound_.size() < rule.variable_names.size()) unbound_.resize(rule.variable_names.size());
      atom_matched_[r].assign(rule.body.size(), 0);
      for (std::size_t a = 0; a < rule.body.size(); ++a) {
        atom_matched_[r][a] = view.any(internal::instantiate(rule.body[a], unbound_));
        if (atom_matched_[r][a]) continue;
        ++unmatched_[r];
        unmatched_index_.add(
            rule.body[a],
            internal::AtomRef{static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(a)}, type_);
      }
      active_[r] = unmatched_[r] == 0;
    }
    forget_signatures();
  }

  // Switches on the atoms (and rules) that `t`, just stored, gives a first match. Only atoms
  // unmatched at materialisation are looked at: usually a few schema patterns.
  void note_fact(const Triple& t) {
    unmatched_index_.for_each(t, type_, [&](const internal::AtomRef& ref) {
      char& matched = atom_matched_[ref.rule][ref.atom];
      if (matched || !constants_match(rules_[ref.rule].rule.body[ref.atom], t)) return;
      matched = 1;
      if (--unmatched_[ref.rule] == 0) {
        active_[ref.rule] = 1;
        forget_signatures_of(ref.rule);  // the rule now belongs among their candidates
      }
    });
    prefix_fact_changed(t);
  }

  // The rule atoms a fact of one signature meets, with their prefix matches: cached per
  // signature, since every reading of one property meets the same few rules and the same
  // schema facts. An atom whose prefix has no match is left out (the rule cannot fire).
  struct Candidate {
    std::uint32_t rule, atom;
    std::uint32_t first, count;  // prefix matches: `count` of them from tuples_[first]
    bool needs_resource_object;  // a literal object makes every conclusion unstorable
    bool needs_literal_object;   // a resource object makes a literal test false
    TermId subject_class;        // a class the fact's subject must have to match, or kAnyTerm
  };

  // A class that another body atom, (?s rdf:type C) with the subject variable of atom `atom`,
  // asks that subject to have: a fact whose subject lacks it matches nothing there. The tree's
  // edge rules (tree_node_<p>(?x) ^ feature(?x, ?v) ^ test(?v) -> ...) each have one: a tick's
  // feature meets every edge testing it, and the tick is at one of their nodes at most.
  TermId subject_class(const DatalogRule& rule, std::uint32_t atom) const {
    const RuleTerm& s = rule.body[atom].s;
    if (!s.is_variable) return kAnyTerm;
    for (std::uint32_t j = 0; j < rule.body.size(); ++j) {
      const TripleAtom& other = rule.body[j];
      if (j != atom && other.s == s && !other.p.is_variable && other.p.constant == type_ &&
          !other.o.is_variable) {
        return other.o.constant;
      }
    }
    return kAnyTerm;
  }

  // Whether the fact may match the candidate's atom as far as its subject's class goes.
  bool subject_fits(const Candidate& c, const Triple& t, const internal::FactView& view) const {
    return c.subject_class == kAnyTerm || view.contains({t.s, type_, c.subject_class});
  }

  // Whether the one head atom of `rule` puts the object of its body atom `atom` in subject or
  // predicate position (prp-rng: ?y rdf:type ?c from ?x ?p ?y), so that a fact with a literal
  // object concludes nothing RDF can hold.
  static bool needs_resource_object(const DatalogRule& rule, std::uint32_t atom) {
    const RuleTerm& o = rule.body[atom].o;
    if (rule.head.size() != 1 || !o.is_variable) return false;
    const TripleAtom& h = rule.head.front();
    return (h.s.is_variable && h.s.variable == o.variable) ||
           (h.p.is_variable && h.p.variable == o.variable);
  }

  // Whether the object of body atom `atom` of `rule` is an argument of a test that only a
  // literal passes (dt-not-type's ill-typed-literal, dt-diff's different-literal-values): then a
  // fact with an IRI or blank node object cannot match through it.
  static bool needs_literal_object(const DatalogRule& rule, std::uint32_t atom) {
    const RuleTerm& o = rule.body[atom].o;
    if (!o.is_variable) return false;
    for (const BuiltinAtom& b : rule.builtins) {
      if (b.op != Builtin::kIllTypedLiteral && b.op != Builtin::kDifferentLiteralValues) continue;
      for (const RuleTerm& arg : b.args) {
        if (arg.is_variable && arg.variable == o.variable) return true;
      }
    }
    return false;
  }

  // Whether, with a prefix match's `bindings`, every head atom of `rule` is its body atom `atom`:
  // then each match concludes the very fact that fired it (cax-sco through (c rdfs:subClassOf c)
  // and prp-spo1 through (p rdfs:subPropertyOf p), which scm-cls and scm-op state for every class
  // and property), and the prefix match is not kept.
  static bool concludes_its_seed(const DatalogRule& rule, std::uint32_t atom,
                                 const std::vector<TermId>& bindings) {
    if (rule.head.empty()) return false;
    const auto value = [&bindings](const RuleTerm& term) -> std::pair<bool, TermId> {
      if (!term.is_variable) return {true, term.constant};
      const TermId bound = bindings[term.variable];
      return bound == kAnyTerm ? std::pair{false, TermId{term.variable}} : std::pair{true, bound};
    };
    const TripleAtom& seed = rule.body[atom];
    for (const TripleAtom& h : rule.head) {
      if (value(h.s) != value(seed.s) || value(h.p) != value(seed.p) ||
          value(h.o) != value(seed.o)) {
        return false;
      }
    }
    return true;
  }

  static bool object_fits(const Candidate& c, const Triple& t) {
    return is_literal_id(t.o) ? !c.needs_resource_object : !c.needs_literal_object;
  }

  const std::vector<Candidate>& candidates(const Triple& t) {
    const Triple signature = internal::signature_of(t, type_);
    const auto [it, fresh] = candidates_.try_emplace(signature_key(signature.p, signature.o));
    if (!fresh) return it->second;
    std::vector<Candidate>& out = it->second;
    body_index_.for_each(signature, type_, [&](const internal::AtomRef& ref) {
      if (!active_[ref.rule]) return;
      const internal::CompiledRule& rule = rules_[ref.rule];
      const TripleAtom& atom = rule.rule.body[ref.atom];
      if (!atom.p.is_variable && atom.p.constant != signature.p) return;
      if (signature.o != kAnyTerm && !atom.o.is_variable && atom.o.constant != signature.o) return;
      const internal::Plan& prefix = rule.from_signature[ref.atom].prefix;
      const bool resource = needs_resource_object(rule.rule, ref.atom);
      const bool literal = needs_literal_object(rule.rule, ref.atom);
      const TermId subject = subject_class(rule.rule, ref.atom);
      if (prefix.steps.empty()) {
        out.push_back(Candidate{ref.rule, ref.atom, 0, 0, resource, literal, subject});
        return;
      }
      const std::size_t first = tuples_.size();
      prefix_joiner_.prefix(
          rule, ref.atom, signature,
          [&](const std::vector<Triple>& premises, const std::vector<TermId>& bindings) {
            if (concludes_its_seed(rule.rule, ref.atom, bindings)) return true;
            for (const internal::PlanStep& s : prefix.steps) {
              tuples_.push_back(premises[s.atom]);
            }
            return true;
          });
      const std::size_t count = (tuples_.size() - first) / prefix.steps.size();
      if (count == 0) return;
      out.push_back(Candidate{ref.rule, ref.atom, static_cast<std::uint32_t>(first),
                              static_cast<std::uint32_t>(count), resource, literal, subject});
    });
    return out;
  }

  void forget_signatures() {
    candidates_.clear();
    tuples_.clear();
    stale_tuples_ = 0;
  }

  // Forgets the cached candidates of the signatures a body atom of rule `r` meets, as `r` has
  // just become active: a tree's rules become active one by one as the ticks first reach their
  // nodes, and forgetting every signature each time cost a run a tenth of its reasoning. The
  // forgotten lists' prefix matches stay in tuples_ until they are half of it.
  void forget_signatures_of(std::uint32_t r) {
    const std::vector<TripleAtom>& body = rules_[r].rule.body;
    for (const TripleAtom& atom : body) {
      // A variable predicate meets every signature, a variable class every rdf:type one.
      if (atom.p.is_variable || (atom.p.constant == type_ && atom.o.is_variable)) {
        forget_signatures();
        return;
      }
    }
    for (const TripleAtom& atom : body) {
      const TermId o = atom.p.constant == type_ ? atom.o.constant : kAnyTerm;
      const auto it = candidates_.find(signature_key(atom.p.constant, o));
      if (it == candidates_.end()) continue;
      for (const Candidate& c : it->second) {
        stale_tuples_ +=
            std::size_t{c.count} * rules_[c.rule].from_signature[c.atom].prefix.steps.size();
      }
      candidates_.erase(it);
    }
    if (2 * stale_tuples_ > tuples_.size()) forget_signatures();
  }

  static std::uint64_t signature_key(TermId p, TermId o) { return (std::uint64_t{p} << 32) | o; }

  // `t` was just stored or withdrawn: when some prefix atom can match it, the cached prefix
  // matches may be stale (and are forgotten). Returns whether they were.
  bool prefix_fact_changed(const Triple& t) {
    bool stale = false;
    prefix_index_.for_each(t, type_, [&](const internal::AtomRef& ref) {
      stale = stale || constants_match(rules_[ref.rule].rule.body[ref.atom], t);
    });
    if (stale) forget_signatures();
    return stale;
  }

  static bool constants_match(const TripleAtom& atom, const Triple& t) {
    return (atom.s.is_variable || atom.s.constant == t.s) &&
           (atom.p.is_variable || atom.p.constant == t.p) &&
           (atom.o.is_variable || atom.o.constant == t.o);
  }

  // Whether a conclusion may be stored: RDF has no literal subjects or predicates, and
  // (x owl:sameAs x) is left implicit (eq-ref).
  bool storable(const Triple& t) const {
    if (is_literal_id(t.s) || is_literal_id(t.p)) return false;
    return !(t.p == same_as_ && t.s == t.o);
  }

  // What a match handler needs: it queues new conclusions of rule `rule` into `pending` and
  // records the clashes of headless rules. One per walk, so the handler is made once.
  struct MatchContext {
    const internal::FactView* view;
    std::vector<Conclusion>* pending;
    std::uint32_t rule = 0;
  };

  internal::Joiner::OnMatch collector(MatchContext& ctx) {
    return [this, &ctx](const std::vector<Triple>& premises, const std::vector<TermId>& bindings) {
      const DatalogRule& rule = rules_[ctx.rule].rule;
      if (rule.head.empty()) {
        std::vector<Triple> facts = premises;
        std::sort(facts.begin(), facts.end());
        facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
        const auto [it, fresh] = clashes_.insert(Inconsistency{rule.name, std::move(facts)});
        if (fresh) {
          for (const Triple& f : it->facts) clashes_by_fact_[f].push_back(&*it);
          listed_valid_ = false;
        }
        return true;
      }
      for (const TripleAtom& atom : rule.head) {
        const Triple h = internal::instantiate(atom, bindings);
        if (!storable(h) || ctx.view->contains(h)) continue;
        ctx.pending->push_back(Conclusion{h, ctx.rule, premises});
      }
      return true;
    };
  }

  // Stores `c` when no graph holds it yet; the stored triple joins `next`. The asserted and live
  // graphs were checked when `c` was queued and do not change while the rules run; only the
  // inferred graph may have gained it since.
  bool store_conclusion(Conclusion&& c, std::vector<Triple>* next) {
    if (!store_.add(Graph::kInferred, c.triple)) return false;
    note_fact(c.triple);
    explanations_.insert_or_assign(c.triple,
                                   Explanation{rules_[c.rule].rule.name, std::move(c.premises)});
    next->push_back(c.triple);
    return true;
  }

  // Fires every fact of `delta` in each body atom it unifies with, the other atoms matched
  // against every fact stored; then the facts that added, until nothing new follows.
  std::pair<std::size_t, std::size_t> saturate(std::vector<Triple> delta) {
    const internal::FactView view(store_);
    internal::Joiner joiner(store_, view, &literal_memo_);
    std::size_t inferred = 0, rounds = 0;
    std::vector<Conclusion> pending;
    MatchContext ctx{&view, &pending};
    const internal::Joiner::OnMatch on_match = collector(ctx);
    joiner.remember_walks();
    std::vector<Triple> next;
    while (!delta.empty()) {
      ++rounds;
      next.clear();
      for (const Triple& t : delta) {
        pending.clear();
        for (const Candidate& c : candidates(t)) {
          if (!object_fits(c, t) || !subject_fits(c, t, view)) continue;
          ctx.rule = c.rule;
          const internal::CompiledRule& rule = rules_[c.rule];
          if (c.count == 0) {
            joiner.from_body(rule, c.atom, t, on_match);
          } else {
            joiner.from_body_with_prefix(rule, c.atom, t, tuples_.data() + c.first, c.count,
                                         on_match);
          }
        }
        if (pending.empty()) continue;
        joiner.forget_walks();
        for (Conclusion& c : pending) store_conclusion(std::move(c), &next);
      }
      inferred += next.size();
      delta.swap(next);
    }
    return {inferred, rounds};
  }

  Store& store_;
  TermId type_, same_as_;
  std::vector<DatalogRule> owl_rules_;
  ListVocabulary list_vocabulary_;
  std::vector<DatalogRule> extra_rules_;
  std::vector<internal::CompiledRule> rules_;
  bool compiled_valid_ = false;
  internal::AtomIndex body_index_;
  internal::AtomIndex head_index_;
  bool materialised_ = false;
  std::unordered_set<TermId> rule_constants_;    // every constant of a rule
  std::vector<char> active_;                     // [rule]
  std::vector<std::vector<char>> atom_matched_;  // [rule][body atom]: some fact matches it
  std::vector<std::uint32_t> unmatched_;         // [rule]: body atoms with no match yet
  internal::AtomIndex unmatched_index_;          // the atoms unmatched at materialisation
  internal::AtomIndex prefix_index_;             // every atom some signature plan's prefix has
  internal::FactView view_;                      // every graph, for the prefix matches
  internal::Joiner prefix_joiner_;
  std::unordered_map<std::uint64_t, std::vector<Candidate>> candidates_;  // by signature
  std::vector<Triple> tuples_;          // the candidates' prefix matches
  std::size_t stale_tuples_ = 0;        // of them, those of forgotten signatures
  internal::LiteralMemo literal_memo_;  // literal ids never change meaning
  internal::ExtraFacts removed_;        // remove()'s seeds, its memory kept between calls
  std::vector<TermId> unbound_;
  std::unordered_map<Triple, Explanation, internal::TripleHash> explanations_;
  std::set<Inconsistency> clashes_;
  // The clashes each fact takes part in (set elements stay where they are).
  std::unordered_map<Triple, std::vector<const Inconsistency*>, internal::TripleHash>
      clashes_by_fact_;
  mutable std::vector<Inconsistency> listed_;
  mutable bool listed_valid_ = true;
};

Reasoner::Reasoner(Store& store) : engine_(std::make_unique<Engine>(store)) {}
Reasoner::Reasoner(const Reasoner& other, Store& store)
    : engine_(std::make_unique<Engine>(*other.engine_, store)) {}
Reasoner::~Reasoner() = default;

void Reasoner::add_rules(std::vector<DatalogRule> rules) { engine_->add_rules(std::move(rules)); }
MaterialiseStats Reasoner::materialise() { return engine_->materialise(); }
const Explanation* Reasoner::explain(const Triple& triple) const {
  return engine_->explain(triple);
}
UpdateStats Reasoner::add(Graph graph, const std::vector<Triple>& triples) {
  return engine_->add(graph, triples);
}
UpdateStats Reasoner::remove(Graph graph, const std::vector<Triple>& triples) {
  return engine_->remove(graph, triples);
}
const std::vector<Inconsistency>& Reasoner::inconsistencies() const {
  return engine_->inconsistencies();
}

}  // namespace faultbench::kb
