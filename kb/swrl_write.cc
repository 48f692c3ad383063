// Writing SWRL rules into a store as Protégé does, and printing them in its human-readable syntax.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "base/error.h"
#include "kb/internal/swrl_vocabulary.h"
#include "kb/swrl.h"

namespace faultbench::kb {

using internal::BodyItem;
using internal::kOwlNs;
using internal::kRdfNs;
using internal::kRdfsNs;
using internal::kSwrlNs;

namespace internal {

std::vector<BodyItem> body_order(const DatalogRule& rule) {
  constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();
  const std::size_t atoms = rule.body.size();
  // bound_after[v]: how many body atoms must be listed before variable v is bound.
  std::vector<std::size_t> bound_after(rule.variable_names.size(), kNever);
  for (std::size_t i = 0; i < atoms; ++i) {
    for (const RuleTerm* t : {&rule.body[i].s, &rule.body[i].p, &rule.body[i].o}) {
      if (t->is_variable && t->variable < bound_after.size() &&
          bound_after[t->variable] == kNever) {
        bound_after[t->variable] = i + 1;
      }
    }
  }
  // Each built-in goes after its inputs, and never before the built-in listed before it.
  std::vector<std::size_t> place(rule.builtins.size(), 0);
  for (std::size_t b = 0; b < rule.builtins.size(); ++b) {
    std::size_t at = b == 0 ? 0 : place[b - 1];
    const std::vector<RuleTerm>& args = rule.builtins[b].args;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (!args[i].is_variable || args[i].variable >= bound_after.size()) continue;
      const std::size_t bound = bound_after[args[i].variable];
      if (bound == kNever && i == 0) continue;  // the output of add, subtract, ...
      at = std::max(at, std::min(bound, atoms));
    }
    place[b] = at;
    if (!args.empty() && args[0].is_variable && args[0].variable < bound_after.size() &&
        bound_after[args[0].variable] == kNever) {
      bound_after[args[0].variable] = at;
    }
  }
  std::vector<BodyItem> order;
  std::size_t next_builtin = 0;
  for (std::size_t pos = 0; pos <= atoms; ++pos) {
    while (next_builtin < place.size() && place[next_builtin] == pos) {
      order.push_back({true, next_builtin++});
    }
    if (pos < atoms) order.push_back({false, pos});
  }
  return order;
}

}  // namespace internal

namespace {

// Writes the rules of one call of write_swrl_rules.
class RuleWriter {
 public:
  RuleWriter(Store& store, Graph graph, std::string variable_namespace)
      : store_(store),
        graph_(graph),
        variable_namespace_(std::move(variable_namespace)),
        type_(id(kRdfNs + "type")),
        first_(id(kRdfNs + "first")),
        rest_(id(kRdfNs + "rest")),
        nil_(id(kRdfNs + "nil")),
        same_as_(id(kOwlNs + "sameAs")),
        different_from_(id(kOwlNs + "differentFrom")),
        datatype_property_(id(kOwlNs + "DatatypeProperty")),
        atom_list_(id(kSwrlNs + "AtomList")) {}

  void write(const SwrlRule& r) {
    rule_ = &r.rule;
    const TermId imp = r.iri.empty() ? store_.dictionary().fresh_blank() : id(r.iri);
    add(imp, type_, id(kSwrlNs + "Imp"));
    if (!r.label.empty()) add(imp, id(kRdfsNs + "label"), literal(r.label, kXsdString));
    if (!r.comment.empty()) add(imp, id(kRdfsNs + "comment"), literal(r.comment, kXsdString));
    const TermId enabled = id(internal::kIsRuleEnabled);
    add(enabled, type_, id(kOwlNs + "AnnotationProperty"));
    add(imp, enabled, literal(r.enabled ? "true" : "false", kXsdBoolean));
    std::vector<TermId> body;
    for (const BodyItem& item : internal::body_order(r.rule)) {
      body.push_back(item.builtin ? builtin_atom(r.rule.builtins[item.index])
                                  : triple_atom(r.rule.body[item.index]));
    }
    std::vector<TermId> head;
    for (const TripleAtom& atom : r.rule.head) head.push_back(triple_atom(atom));
    add(imp, id(kSwrlNs + "body"), list(body, atom_list_));
    add(imp, id(kSwrlNs + "head"), list(head, atom_list_));
  }

 private:
  TermId id(const std::string& iri) { return store_.intern(Term::iri(iri)); }
  TermId literal(const std::string& lexical, const char* datatype) {
    return store_.intern(Term::literal(lexical, datatype));
  }
  void add(TermId s, TermId p, TermId o) { store_.add(graph_, {s, p, o}); }

  [[noreturn]] void fail(const std::string& why) const {
    throw base::InputError("SWRL rule '" + rule_->name + "': " + why);
  }

  // An rdf:List of `items`, its nodes typed as Protégé (the OWL API 5) types them: swrl:AtomList
  // for atoms, rdf:List for built-in arguments.
  TermId list(const std::vector<TermId>& items, TermId node_type) {
    TermId rest = nil_;
    for (auto item = items.rbegin(); item != items.rend(); ++item) {
      const TermId node = store_.dictionary().fresh_blank();
      add(node, type_, node_type);
      add(node, first_, *item);
      add(node, rest_, rest);
      rest = node;
    }
    return rest;
  }

  TermId node_of(const RuleTerm& t) {
    if (!t.is_variable) return t.constant;
    const TermId v = id(variable_namespace_ + rule_->variable_names.at(t.variable));
    add(v, type_, id(kSwrlNs + "Variable"));
    return v;
  }

  TermId constant_predicate(const RuleTerm& t, const char* what) const {
    if (t.is_variable) fail(std::string("a variable ") + what + " cannot be written in SWRL");
    return t.constant;
  }

  bool used_by_builtin(const RuleTerm& t) const {
    if (!t.is_variable) return false;
    return std::any_of(rule_->builtins.begin(), rule_->builtins.end(), [&t](const BuiltinAtom& b) {
      return std::find(b.args.begin(), b.args.end(), t) != b.args.end();
    });
  }

  bool data_valued(TermId property, const RuleTerm& object) const {
    if (!object.is_variable && is_literal_id(object.constant)) return true;
    if (used_by_builtin(object)) return true;
    return std::any_of(kAllGraphs.begin(), kAllGraphs.end(), [&](Graph g) {
      return store_.contains(g, {property, type_, datatype_property_});
    });
  }

  TermId triple_atom(const TripleAtom& atom) {
    const TermId node = store_.dictionary().fresh_blank();
    const TermId p = constant_predicate(atom.p, "predicate");
    if (p == type_) {
      add(node, type_, id(kSwrlNs + "ClassAtom"));
      add(node, id(kSwrlNs + "classPredicate"), constant_predicate(atom.o, "class"));
      add(node, id(kSwrlNs + "argument1"), node_of(atom.s));
      return node;
    }
    const char* kind = p == same_as_            ? "SameIndividualAtom"
                       : p == different_from_   ? "DifferentIndividualsAtom"
                       : data_valued(p, atom.o) ? "DatavaluedPropertyAtom"
                                                : "IndividualPropertyAtom";
    add(node, type_, id(kSwrlNs + kind));
    if (p != same_as_ && p != different_from_) add(node, id(kSwrlNs + "propertyPredicate"), p);
    add(node, id(kSwrlNs + "argument1"), node_of(atom.s));
    add(node, id(kSwrlNs + "argument2"), node_of(atom.o));
    return node;
  }

  TermId builtin_atom(const BuiltinAtom& atom) {
    const std::string_view name = builtin_name(atom.op);
    if (name.rfind("swrlb:", 0) != 0)
      fail("the internal test " + std::string(name) + " is not SWRL");
    const TermId builtin = id(std::string(kSwrlb).append(name.substr(6)));
    const TermId node = store_.dictionary().fresh_blank();
    add(node, type_, id(kSwrlNs + "BuiltinAtom"));
    add(node, id(kSwrlNs + "builtin"), builtin);
    std::vector<TermId> args;
    for (const RuleTerm& arg : atom.args) args.push_back(node_of(arg));
    add(node, id(kSwrlNs + "arguments"), list(args, id(kRdfNs + "List")));
    return node;
  }

  Store& store_;
  Graph graph_;
  std::string variable_namespace_;
  TermId type_, first_, rest_, nil_, same_as_, different_from_, datatype_property_, atom_list_;
  const DatalogRule* rule_ = nullptr;
};

bool is_numeric_datatype(const std::string& datatype) {
  static const std::set<std::string> kNumeric = [] {
    std::set<std::string> s;
    for (const char* local :
         {"integer", "int", "long", "short", "byte", "decimal", "double", "float",
          "nonNegativeInteger", "positiveInteger", "nonPositiveInteger", "negativeInteger",
          "unsignedLong", "unsignedInt", "unsignedShort", "unsignedByte"}) {
      s.insert(std::string("http://www.w3.org/2001/XMLSchema#").append(local));
    }
    return s;
  }();
  return kNumeric.count(datatype) != 0;
}

std::string printed(const RuleTerm& t, const DatalogRule& rule, const Dictionary& dictionary) {
  if (t.is_variable) return "?" + rule.variable_names.at(t.variable);
  const Term& term = dictionary.term(t.constant);
  switch (term.kind) {
    case TermKind::kIri:
      return local_name(term.value);
    case TermKind::kBlank:
      return "_:" + term.value;
    case TermKind::kLiteral:
      break;
  }
  if (is_numeric_datatype(term.datatype) || term.datatype == kXsdBoolean) return term.value;
  std::string quoted = "\"" + term.value + "\"";
  if (term.datatype == kXsdString) return quoted;
  if (!term.language.empty()) return quoted + "@" + term.language;
  const std::string xsd = "http://www.w3.org/2001/XMLSchema#";
  if (term.datatype.rfind(xsd, 0) == 0) return quoted + "^^xsd:" + term.datatype.substr(xsd.size());
  return quoted + "^^<" + term.datatype + ">";
}

std::string printed(const TripleAtom& atom, const DatalogRule& rule, const Dictionary& dictionary) {
  const auto named = [&dictionary](const RuleTerm& t, const std::string& iri) {
    if (t.is_variable) return false;
    const std::optional<TermId> known = dictionary.find(Term::iri(iri));
    return known && *known == t.constant;
  };
  const std::string s = printed(atom.s, rule, dictionary);
  const std::string o = printed(atom.o, rule, dictionary);
  if (named(atom.p, kRdfNs + "type")) return o + "(" + s + ")";
  const std::string p = named(atom.p, kOwlNs + "sameAs") ? "sameAs"
                        : named(atom.p, kOwlNs + "differentFrom")
                            ? "differentFrom"
                            : printed(atom.p, rule, dictionary);
  return p + "(" + s + ", " + o + ")";
}

}  // namespace

void write_swrl_rules(Store& store, Graph graph, const std::vector<SwrlRule>& rules,
                      const std::string& variable_namespace) {
  RuleWriter writer(store, graph, variable_namespace);
  for (const SwrlRule& r : rules) writer.write(r);
}

std::string to_protege_syntax(const DatalogRule& rule, const Dictionary& dictionary) {
  std::vector<std::string> body;
  for (const BodyItem& item : internal::body_order(rule)) {
    if (!item.builtin) {
      body.push_back(printed(rule.body[item.index], rule, dictionary));
      continue;
    }
    const BuiltinAtom& b = rule.builtins[item.index];
    std::string text = std::string(builtin_name(b.op)) + "(";
    for (std::size_t i = 0; i < b.args.size(); ++i) {
      if (i > 0) text += ", ";
      text += printed(b.args[i], rule, dictionary);
    }
    body.push_back(text + ")");
  }
  std::vector<std::string> head;
  for (const TripleAtom& atom : rule.head) head.push_back(printed(atom, rule, dictionary));
  const auto joined = [](const std::vector<std::string>& parts) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) out += (i > 0 ? " ^ " : "") + parts[i];
    return out;
  };
  return joined(body) + " -> " + joined(head);
}

}  // namespace faultbench::kb
