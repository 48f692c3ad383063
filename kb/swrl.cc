// Reading SWRL rules from a store: swrl:Imp nodes, their body and head rdf:Lists, their atoms.

#include "kb/swrl.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "base/error.h"
#include "kb/internal/swrl_vocabulary.h"

namespace faultbench::kb {

using internal::kOwlNs;
using internal::kRdfNs;
using internal::kRdfsNs;
using internal::kSwrlbNs;
using internal::kSwrlNs;

namespace {

enum class AtomKind {
  kClass,
  kIndividualProperty,
  kDatavaluedProperty,
  kBuiltin,
  kSame,
  kDifferent
};

// Reads the rules of one graph; one instance per call of read_swrl_rules.
class RuleReader {
 public:
  RuleReader(Store& store, Graph graph)
      : store_(store),
        graph_(graph),
        type_(id(kRdfNs + "type")),
        first_(id(kRdfNs + "first")),
        rest_(id(kRdfNs + "rest")),
        nil_(id(kRdfNs + "nil")),
        label_(id(kRdfsNs + "label")),
        comment_(id(kRdfsNs + "comment")),
        same_as_(id(kOwlNs + "sameAs")),
        different_from_(id(kOwlNs + "differentFrom")),
        imp_(id(kSwrlNs + "Imp")),
        variable_(id(kSwrlNs + "Variable")),
        body_(id(kSwrlNs + "body")),
        head_(id(kSwrlNs + "head")),
        class_predicate_(id(kSwrlNs + "classPredicate")),
        property_predicate_(id(kSwrlNs + "propertyPredicate")),
        argument1_(id(kSwrlNs + "argument1")),
        argument2_(id(kSwrlNs + "argument2")),
        builtin_(id(kSwrlNs + "builtin")),
        arguments_(id(kSwrlNs + "arguments")),
        enabled_(id(internal::kIsRuleEnabled)),
        atom_kinds_{{id(kSwrlNs + "ClassAtom"), AtomKind::kClass},
                    {id(kSwrlNs + "IndividualPropertyAtom"), AtomKind::kIndividualProperty},
                    {id(kSwrlNs + "DatavaluedPropertyAtom"), AtomKind::kDatavaluedProperty},
                    {id(kSwrlNs + "BuiltinAtom"), AtomKind::kBuiltin},
                    {id(kSwrlNs + "SameIndividualAtom"), AtomKind::kSame},
                    {id(kSwrlNs + "DifferentIndividualsAtom"), AtomKind::kDifferent}} {}

  std::vector<SwrlRule> read_all(std::vector<std::string>* left_out) {
    std::vector<TermId> imps;
    for (const Triple& t : store_.match(graph_, {kAnyTerm, type_, imp_})) imps.push_back(t.s);
    std::sort(imps.begin(), imps.end());
    std::vector<SwrlRule> rules;
    rules.reserve(imps.size());
    for (TermId imp : imps) {
      if (left_out == nullptr) {
        rules.push_back(read_rule(imp));
        continue;
      }
      try {
        rules.push_back(read_rule(imp));
      } catch (const base::InputError& e) {
        left_out->push_back(e.what());
      }
    }
    return rules;
  }

 private:
  TermId id(const std::string& iri) { return store_.intern(Term::iri(iri)); }
  const Term& term_of(TermId t) const { return store_.dictionary().term(t); }

  [[noreturn]] void fail(const std::string& why) const {
    throw base::InputError("SWRL rule '" + rule_.name + "': " + why);
  }

  std::vector<TermId> objects(TermId s, TermId p) const {
    std::vector<TermId> out;
    for (const Triple& t : store_.match(graph_, {s, p, kAnyTerm})) out.push_back(t.o);
    std::sort(out.begin(), out.end());
    return out;
  }

  // The one object of (s p ?), nullopt when there is none; more than one is malformed.
  std::optional<TermId> optional_object(TermId s, TermId p) const {
    const std::vector<TermId> all = objects(s, p);
    if (all.size() > 1) {
      fail(to_ntriples(term_of(s)) + " has " + std::to_string(all.size()) + " " +
           to_ntriples(term_of(p)) + " values, not one");
    }
    if (all.empty()) return std::nullopt;
    return all.front();
  }

  TermId required_object(TermId s, TermId p, const std::string& where) const {
    const std::optional<TermId> o = optional_object(s, p);
    if (!o) fail(where + ": " + to_ntriples(term_of(s)) + " has no " + to_ntriples(term_of(p)));
    return *o;
  }

  // The members of the rdf:List starting at `node`, following rdf:first / rdf:rest only.
  std::vector<TermId> list(TermId node, const std::string& where) const {
    std::vector<TermId> items;
    std::set<TermId> seen;
    while (node != nil_) {
      if (is_literal_id(node)) fail(where + ": a literal where a list node should be");
      if (!seen.insert(node).second) fail(where + ": the list is circular");
      items.push_back(required_object(node, first_, where));
      node = required_object(node, rest_, where);
    }
    return items;
  }

  std::string literal_text(TermId s, TermId p) const {
    const std::optional<TermId> o = optional_object(s, p);
    if (!o) return {};
    if (!is_literal_id(*o)) fail(to_ntriples(term_of(p)) + " is not a literal");
    return term_of(*o).value;
  }

  // A variable (an IRI or blank node typed swrl:Variable) or a constant.
  RuleTerm rule_term(TermId t) {
    if (is_literal_id(t) || !store_.contains(graph_, {t, type_, variable_})) {
      return RuleTerm::term(t);
    }
    const auto known = variables_.find(t);
    if (known != variables_.end()) return RuleTerm::var(known->second);
    const Term& v = term_of(t);
    std::string name = v.is_iri() ? local_name(v.value) : v.value;
    for (int n = 2; std::find(rule_.variable_names.begin(), rule_.variable_names.end(), name) !=
                    rule_.variable_names.end();
         ++n) {
      name = (v.is_iri() ? local_name(v.value) : v.value) + "_" + std::to_string(n);
    }
    const auto index = static_cast<std::uint32_t>(rule_.variable_names.size());
    rule_.variable_names.push_back(name);
    variables_.emplace(t, index);
    return RuleTerm::var(index);
  }

  AtomKind kind_of(TermId atom, const std::string& where) const {
    for (TermId type : objects(atom, type_)) {
      const auto kind = atom_kinds_.find(type);
      if (kind != atom_kinds_.end()) return kind->second;
    }
    // Untyped atoms: their predicates still tell most kinds apart.
    if (optional_object(atom, class_predicate_)) return AtomKind::kClass;
    if (optional_object(atom, builtin_)) return AtomKind::kBuiltin;
    // Individual and data-valued property atoms compile alike.
    if (optional_object(atom, property_predicate_)) return AtomKind::kIndividualProperty;
    fail(where + ": " + to_ntriples(term_of(atom)) + " is not a SWRL atom this reader knows");
  }

  TermId predicate(TermId atom, TermId p, const std::string& where) const {
    const TermId pred = required_object(atom, p, where);
    if (is_literal_id(pred) || store_.contains(graph_, {pred, type_, variable_})) {
      fail(where + ": the predicate " + to_ntriples(term_of(pred)) + " is not a class or property");
    }
    return pred;
  }

  void read_atom(TermId atom, bool in_head, std::size_t position) {
    const std::string where =
        std::string(in_head ? "head" : "body") + " atom " + std::to_string(position + 1);
    if (is_literal_id(atom)) fail(where + " is a literal");
    std::vector<TripleAtom>& out = in_head ? rule_.head : rule_.body;
    const AtomKind kind = kind_of(atom, where);
    switch (kind) {
      case AtomKind::kClass: {
        const TermId c = predicate(atom, class_predicate_, where);
        out.push_back({rule_term(required_object(atom, argument1_, where)), RuleTerm::term(type_),
                       RuleTerm::term(c)});
        return;
      }
      case AtomKind::kIndividualProperty:
      case AtomKind::kDatavaluedProperty: {
        const TermId p = predicate(atom, property_predicate_, where);
        const RuleTerm s = rule_term(required_object(atom, argument1_, where));
        out.push_back({s, RuleTerm::term(p), rule_term(required_object(atom, argument2_, where))});
        return;
      }
      case AtomKind::kSame:
      case AtomKind::kDifferent: {
        const bool same = kind == AtomKind::kSame;
        const RuleTerm s = rule_term(required_object(atom, argument1_, where));
        out.push_back({s, RuleTerm::term(same ? same_as_ : different_from_),
                       rule_term(required_object(atom, argument2_, where))});
        return;
      }
      case AtomKind::kBuiltin:
        break;
    }
    if (in_head) fail(where + ": a built-in cannot be a conclusion");
    const Term& iri = term_of(required_object(atom, builtin_, where));
    const bool in_swrlb = iri.is_iri() && iri.value.rfind(kSwrlbNs, 0) == 0;
    const std::optional<Builtin> known =
        in_swrlb ? builtin_named("swrlb:" + iri.value.substr(kSwrlbNs.size())) : std::nullopt;
    if (!known) fail(where + ": unknown built-in " + to_ntriples(iri));
    BuiltinAtom builtin{*known, {}};
    const std::optional<TermId> args = optional_object(atom, arguments_);
    if (args) {
      for (TermId arg : list(*args, where + " swrl:arguments")) {
        builtin.args.push_back(rule_term(arg));
      }
    }
    rule_.builtins.push_back(std::move(builtin));
  }

  SwrlRule read_rule(TermId imp) {
    SwrlRule out;
    rule_ = DatalogRule{};
    variables_.clear();
    const Term& node = term_of(imp);
    if (node.is_iri()) out.iri = node.value;
    out.label = literal_text(imp, label_);
    rule_.name = !out.label.empty() ? out.label : node.is_iri() ? node.value : "_:" + node.value;
    out.comment = literal_text(imp, comment_);
    if (const std::optional<TermId> enabled = optional_object(imp, enabled_)) {
      const std::optional<bool> value = boolean_value(term_of(*enabled));
      if (!value) fail("swrla:isRuleEnabled is not an xsd:boolean");
      out.enabled = *value;
    }
    if (const std::optional<TermId> body = optional_object(imp, body_)) {
      const std::vector<TermId> atoms = list(*body, "swrl:body");
      for (std::size_t i = 0; i < atoms.size(); ++i) read_atom(atoms[i], false, i);
    }
    const std::vector<TermId> head = list(required_object(imp, head_, "swrl:Imp"), "swrl:head");
    for (std::size_t i = 0; i < head.size(); ++i) read_atom(head[i], true, i);
    validate_rule(rule_);
    out.rule = std::move(rule_);
    return out;
  }

  Store& store_;
  Graph graph_;
  TermId type_, first_, rest_, nil_, label_, comment_, same_as_, different_from_;
  TermId imp_, variable_, body_, head_, class_predicate_, property_predicate_, argument1_,
      argument2_, builtin_, arguments_, enabled_;
  std::map<TermId, AtomKind> atom_kinds_;
  DatalogRule rule_;                           // the rule being read
  std::map<TermId, std::uint32_t> variables_;  // its variables so far
};

}  // namespace

std::vector<SwrlRule> read_swrl_rules(Store& store, Graph graph,
                                      std::vector<std::string>* left_out) {
  return RuleReader(store, graph).read_all(left_out);
}

std::vector<Triple> swrl_rule_encoding(const Store& store, Graph graph) {
  const Dictionary& d = store.dictionary();
  auto id = [&d](const std::string& iri) { return d.find(Term::iri(iri)).value_or(kAnyTerm); };
  const TermId type = id(kRdfNs + "type"), first = id(kRdfNs + "first"), rest = id(kRdfNs + "rest"),
               nil = id(kRdfNs + "nil"), body = id(kSwrlNs + "body"), head = id(kSwrlNs + "head"),
               arguments = id(kSwrlNs + "arguments");
  std::vector<Triple> out;
  const TermId imp = id(kSwrlNs + "Imp"), variable = id(kSwrlNs + "Variable");
  if (type == kAnyTerm || imp == kAnyTerm) return out;
  // Each node with the part it plays, so that a built-in's arguments (rdf:first of its list)
  // stay: they are the ontology's terms.
  enum class Part { kRule, kAtomList, kAtom, kArgumentList };
  std::vector<std::pair<TermId, Part>> todo;
  for (const Triple& t : store.match(graph, {kAnyTerm, type, imp}))
    todo.emplace_back(t.s, Part::kRule);
  std::set<TermId> seen;
  while (!todo.empty()) {
    const auto [node, part] = todo.back();
    todo.pop_back();
    if (!seen.insert(node).second) continue;
    for (const Triple& t : store.match(graph, {node, kAnyTerm, kAnyTerm})) {
      out.push_back(t);
      if (is_literal_id(t.o) || t.o == nil) continue;
      if (part == Part::kRule && (t.p == body || t.p == head)) {
        todo.emplace_back(t.o, Part::kAtomList);
      } else if (part == Part::kAtomList && t.p == first) {
        todo.emplace_back(t.o, Part::kAtom);
      } else if (t.p == rest && (part == Part::kAtomList || part == Part::kArgumentList)) {
        todo.emplace_back(t.o, part);
      } else if (part == Part::kAtom && t.p == arguments) {
        todo.emplace_back(t.o, Part::kArgumentList);
      }
    }
  }
  if (variable != kAnyTerm) {
    for (const Triple& t : store.match(graph, {kAnyTerm, type, variable})) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<DatalogRule> enabled_rules(const std::vector<SwrlRule>& rules) {
  std::vector<DatalogRule> out;
  for (const SwrlRule& r : rules) {
    if (r.enabled) out.push_back(r.rule);
  }
  return out;
}

std::string local_name(const std::string& iri) {
  for (char separator : {'#', '/', ':'}) {
    const std::size_t at = iri.rfind(separator);
    if (at != std::string::npos && at + 1 < iri.size()) return iri.substr(at + 1);
  }
  return iri;
}

}  // namespace faultbench::kb
