#include "kb/internal/sparql_rules.h"

#include <map>
#include <set>
#include <string>

#include "kb/internal/sparql_parse_actions.h"

namespace faultbench::kb::internal {

namespace {

using Variables = std::set<std::string>;

class RuleChecker {
 public:
  explicit RuleChecker(const SyntaxTree& tree) : tree_(tree) {}

  void query(int id) {
    const SyntaxNode& form = node(node(id).children[1]);
    switch (form.kind) {
      case Syntax::kSelectQuery:
        select(form.children[0], form.children[2], form.children[3]);
        break;
      case Syntax::kConstructQuery:
      case Syntax::kDescribeQuery:
        if (node(form.children[2]).kind == Syntax::kWhere) where_scope(form.children[2]);
        modifiers(form.children[3]);
        break;
      case Syntax::kAskQuery:
        where_scope(form.children[1]);
        modifiers(form.children[2]);
        break;
      default:
        break;
    }
  }

 private:
  const SyntaxNode& node(int id) const { return tree_.node(id); }
  Syntax kind(int id) const { return node(id).kind; }

  [[noreturn]] void fail(int id, const std::string& message) const {
    throw_syntax_error(node(id).where, message);
  }

  // Every variable under `id`, not looking into EXISTS (whose variables stay its own).
  void variables_under(int id, Variables& out) const {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kVar) out.insert(n.text);
    if (n.kind == Syntax::kExists) return;
    for (int child : n.children) variables_under(child, out);
  }

  // The variables an expression reads outside its aggregates.
  void variables_outside_aggregates(int id, Variables& out) const {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kVar) out.insert(n.text);
    if (n.kind == Syntax::kAggregate || n.kind == Syntax::kExists) return;
    for (int child : n.children) variables_outside_aggregates(child, out);
  }

  bool has_aggregate(int id) const { return internal::has_aggregate(tree_, id); }

  // Checks the groups under EXISTS, and where aggregates may be.
  void expression(int id, bool aggregates_allowed) {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kExists) {
      group_scope(n.children[0]);
      return;
    }
    if (n.kind == Syntax::kAggregate) {
      if (!aggregates_allowed) {
        fail(id, n.text +
                     " is an aggregate, which only SELECT, HAVING and ORDER BY may hold, "
                     "and not inside another aggregate");
      }
      aggregates_allowed = false;
    }
    for (int child : n.children) expression(child, aggregates_allowed);
  }

  // The blank node labels of a basic graph pattern, numbered `pattern`.
  void blank_labels(int id, int pattern) {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kBlankLabel) {
      const auto [at, added] = label_pattern_.emplace(n.text, pattern);
      if (!added && at->second != pattern) {
        fail(id, "the blank node _:" + n.text +
                     " is used in two basic graph patterns (a label names one node of one)");
      }
    }
    for (int child : n.children) blank_labels(child, pattern);
  }

  Variables where_scope(int where) { return group_scope(node(where).children[0]); }

  // Checks a group and returns its variables in scope (section 18.2.1).
  Variables group_scope(int group) {
    Variables scope;
    bool in_basic_pattern = false;
    for (int element : node(group).children) {
      const SyntaxNode& e = node(element);
      if (e.kind == Syntax::kTriplesBlock) {
        if (!in_basic_pattern) ++patterns_;
        in_basic_pattern = true;
        blank_labels(element, patterns_);
        variables_under(element, scope);
        continue;
      }
      if (e.kind == Syntax::kFilter) {
        expression(e.children[0], false);
        continue;
      }
      in_basic_pattern = false;
      switch (e.kind) {
        case Syntax::kBind: {
          expression(e.children[0], false);
          const std::string& variable = node(e.children[1]).text;
          if (scope.count(variable) != 0) {
            fail(e.children[1], "BIND assigns ?" + variable +
                                    ", which is already in scope in the group before it");
          }
          scope.insert(variable);
          break;
        }
        case Syntax::kMinus:
          group_scope(e.children[0]);  // its variables do not come into scope
          break;
        case Syntax::kGraph:
        case Syntax::kService:
          if (kind(e.children[0]) == Syntax::kVar) scope.insert(node(e.children[0]).text);
          scope.merge(group_scope(e.children[1]));
          break;
        case Syntax::kValues:
          variables_under(e.children[0], scope);
          break;
        case Syntax::kSubSelect:
          scope.merge(select(e.children[0], e.children[1], e.children[2]));
          break;
        case Syntax::kGroup:
          scope.merge(group_scope(element));
          break;
        default:  // Optional (one group), Union (its groups)
          for (int child : e.children) scope.merge(group_scope(child));
          break;
      }
    }
    return scope;
  }

  // GROUP BY's conditions, HAVING and ORDER BY: whether they make the query grouped.
  bool modifiers(int modifier) {
    const SyntaxNode& m = node(modifier);
    bool grouped = kind(m.children[0]) == Syntax::kGroupBy;
    for (int condition : node(m.children[0]).children) expression(condition, false);
    for (int part : {m.children[1], m.children[2]}) {
      for (int condition : node(part).children) {
        expression(condition, true);
        grouped = grouped || has_aggregate(condition);
      }
    }
    return grouped;
  }

  // Checks a SELECT (a query's or a sub-query's) and returns the variables it projects.
  Variables select(int clause, int where, int modifier) {
    Variables inner = where_scope(where);
    bool grouped = modifiers(modifier);
    const SyntaxNode& items = node(clause);
    for (int item : items.children) {
      if (kind(item) == Syntax::kSelectAs) {
        expression(node(item).children[0], true);
        grouped = grouped || has_aggregate(node(item).children[0]);
      }
    }
    if (kind(items.children[0]) == Syntax::kName) {  // SELECT *
      if (grouped) fail(clause, "SELECT * in a query with GROUP BY or an aggregate");
      return inner;
    }
    Variables keys;
    for (int condition : node(node(modifier).children[0]).children) {
      if (kind(condition) == Syntax::kVar) keys.insert(node(condition).text);
      if (kind(condition) == Syntax::kGroupAs && kind(node(condition).children[1]) == Syntax::kVar)
        keys.insert(node(node(condition).children[1]).text);
    }
    Variables projected, assigned;
    const auto check_grouped = [&](int at, const std::string& variable) {
      if (grouped && keys.count(variable) == 0 && assigned.count(variable) == 0) {
        fail(at, "?" + variable +
                     " is read in the SELECT of a grouped query but is no group "
                     "key (use it inside an aggregate, or GROUP BY it)");
      }
    };
    for (int item : items.children) {
      if (kind(item) == Syntax::kVar) {
        check_grouped(item, node(item).text);
        projected.insert(node(item).text);
        continue;
      }
      Variables read;
      variables_outside_aggregates(node(item).children[0], read);
      for (const std::string& variable : read) check_grouped(item, variable);
      const int target = node(item).children[1];
      const std::string& variable = node(target).text;
      if (inner.count(variable) != 0 || projected.count(variable) != 0) {
        fail(target, "SELECT (... AS ?" + variable + ") names a variable already in scope");
      }
      assigned.insert(variable);
      projected.insert(variable);
    }
    return projected;
  }

  const SyntaxTree& tree_;
  std::map<std::string, int> label_pattern_;  // blank node label -> its basic graph pattern
  int patterns_ = 0;                          // basic graph patterns numbered so far
};

}  // namespace

void check_query_rules(const SyntaxTree& tree) { RuleChecker(tree).query(tree.root()); }

}  // namespace faultbench::kb::internal
