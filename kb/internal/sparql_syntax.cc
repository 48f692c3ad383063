#include "kb/internal/sparql_syntax.h"

#include <iterator>
#include <utility>

namespace faultbench::kb::internal {

namespace {

// In the order of the enumeration.
constexpr std::string_view kNames[] = {
    "Iri",
    "PrefixedName",
    "Var",
    "String",
    "LangTag",
    "Integer",
    "Decimal",
    "Double",
    "Boolean",
    "BlankLabel",
    "Anon",
    "Nil",
    "Name",
    "Literal",
    "Query",
    "Prologue",
    "Base",
    "Prefix",
    "SelectQuery",
    "SubSelect",
    "ConstructQuery",
    "DescribeQuery",
    "AskQuery",
    "SelectClause",
    "SelectAs",
    "DescribeTargets",
    "Datasets",
    "From",
    "FromNamed",
    "Where",
    "None",
    "SolutionModifier",
    "GroupBy",
    "GroupAs",
    "Having",
    "OrderBy",
    "OrderCondition",
    "Limit",
    "Offset",
    "Values",
    "DataVars",
    "DataRow",
    "Undef",
    "Group",
    "TriplesBlock",
    "Triples",
    "Property",
    "BlankNodeList",
    "Collection",
    "Optional",
    "Minus",
    "Union",
    "Graph",
    "Service",
    "Filter",
    "Bind",
    "ConstructTemplate",
    "PathAlternative",
    "PathSequence",
    "PathInverse",
    "PathMod",
    "PathNegated",
    "Or",
    "And",
    "Compare",
    "In",
    "Arithmetic",
    "Unary",
    "Call",
    "Function",
    "Aggregate",
    "Exists",
};
static_assert(std::size(kNames) == static_cast<std::size_t>(Syntax::kExists) + 1,
              "kNames lists every Syntax");

void write_quoted(std::string& out, const std::string& text) {
  out += '"';
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

}  // namespace

std::string_view syntax_name(Syntax kind) { return kNames[static_cast<std::size_t>(kind)]; }

int SyntaxTree::add(Syntax kind, SyntaxPosition where, std::vector<int> children,
                    std::string text) {
  nodes_.push_back(SyntaxNode{kind, std::move(text), where, std::move(children)});
  return static_cast<int>(nodes_.size()) - 1;
}

int SyntaxTree::leaf(Syntax kind, SyntaxPosition where, std::string text) {
  return add(kind, where, {}, std::move(text));
}

int SyntaxTree::append(int parent, int child) {
  node(parent).children.push_back(child);
  return parent;
}

bool has_aggregate(const SyntaxTree& tree, int id) {
  const SyntaxNode& n = tree.node(id);
  if (n.kind == Syntax::kAggregate) return true;
  if (n.kind == Syntax::kExists) return false;
  for (int child : n.children) {
    if (has_aggregate(tree, child)) return true;
  }
  return false;
}

std::string SyntaxTree::dump(int id) const {
  if (id < 0) id = root_;
  if (id < 0) return "()";
  const SyntaxNode& n = node(id);
  std::string out = "(";
  out += syntax_name(n.kind);
  if (!n.text.empty()) {
    out += ' ';
    write_quoted(out, n.text);
  }
  for (int child : n.children) out.append(" ").append(dump(child));
  out += ')';
  return out;
}

}  // namespace faultbench::kb::internal
