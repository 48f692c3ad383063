#include "diagnosis/internal/chained_tree_rules.h"

#include <map>
#include <string>
#include <tuple>

#include "diagnosis/fault_rules.h"

namespace faultbench::diagnosis::internal {

// The tree's rules, one per leaf, test the whole path from the root: evaluated semi-naively,
// each new feature of a tick re-runs every rule that tests it, and a tick costs the rules'
// atoms times their depth (several ms for a 54-leaf tree). Evaluated as the tree itself, one
// rule per edge (`tree_node_<parent>(?x) ^ has_feature_a(?x, ?v) ^ test(?v) ->
// tree_node_<child>(?x)`, the root being jackal:Tick) and each leaf's own rule from its last
// node to its class, a tick derives only its path. Same conclusions, each class explained by
// the leaf's rule; other rules pass through unchanged.
std::vector<kb::DatalogRule> chained_tree_rules(std::vector<kb::DatalogRule> rules,
                                                kb::Store& store) {
  const kb::TermId type = store.intern(kb::Term::iri(kb::kRdfType));
  const kb::TermId root = store.intern(kb::Term::iri(std::string(kJackalNs).append("Tick")));
  std::map<std::tuple<kb::TermId, kb::TermId, int, kb::TermId>, kb::TermId> edges;
  std::vector<kb::DatalogRule> out;
  const auto x = kb::RuleTerm::var(0), v = kb::RuleTerm::var(1);
  for (kb::DatalogRule& rule : rules) {
    const bool tree = rule.name.rfind("tree_rule_", 0) == 0 && rule.head.size() == 1 &&
                      rule.head[0].s.is_variable && !rule.builtins.empty();
    bool chainable = tree;
    for (const kb::TripleAtom& a : rule.body) {
      chainable &= a.s == rule.head[0].s && !a.p.is_variable && a.o.is_variable;
    }
    for (const kb::BuiltinAtom& b : rule.builtins) {
      chainable &= b.args.size() == 2 && b.args[0].is_variable && !b.args[1].is_variable;
    }
    if (!chainable) {
      out.push_back(std::move(rule));
      continue;
    }
    kb::TermId node = root;
    for (const kb::BuiltinAtom& b : rule.builtins) {
      kb::TermId property = kb::kAnyTerm;
      for (const kb::TripleAtom& a : rule.body) {
        if (a.o.variable == b.args[0].variable) property = a.p.constant;
      }
      const auto key = std::make_tuple(node, property, static_cast<int>(b.op), b.args[1].constant);
      auto it = edges.find(key);
      if (it == edges.end()) {
        const std::string name = std::string(kTreeNodePrefix).append(std::to_string(edges.size()));
        const kb::TermId child = store.intern(kb::Term::iri(std::string(kJackalNs).append(name)));
        kb::DatalogRule edge;
        edge.name = name;
        edge.body = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(node)},
                     {x, kb::RuleTerm::term(property), v}};
        edge.builtins = {{b.op, {v, b.args[1]}}};
        edge.head = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(child)}};
        edge.variable_names = {"x", "v"};
        out.push_back(std::move(edge));
        it = edges.emplace(key, child).first;
      }
      node = it->second;
    }
    kb::DatalogRule leaf;
    leaf.name = rule.name;
    leaf.body = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(node)}};
    leaf.head = {{x, rule.head[0].p, rule.head[0].o}};
    leaf.variable_names = {"x"};
    out.push_back(std::move(leaf));
  }
  return out;
}

}  // namespace faultbench::diagnosis::internal
