#pragma once
// The syntax tree of a SPARQL 1.1 query, as the grammar (sparql_grammar.yy, the W3C's
// productions of section 19.8) reads it: one node per construct, its children in the order
// written, and the text of a term as written (prefixes not yet expanded, blank nodes not yet
// renamed). Turning it into the algebra of section 18.2 is the translator's job, not the
// parser's; dump() prints a tree for tests and for debugging.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace faultbench::kb::internal {

enum class Syntax : std::uint8_t {
  // Terms (leaves; `text` holds the term).
  kIri,           // <...>: the IRI reference as written, relative or not
  kPrefixedName,  // prefix:local (PN_LOCAL escapes kept); PNAME_NS alone is "prefix:"
  kVar,           // ?x or $x: the name
  kString,        // a string literal's value (escapes decoded)
  kLangTag,       // a literal's language tag, without '@'
  kInteger,       // numeric literals as written, sign included
  kDecimal,
  kDouble,
  kBoolean,     // "true" or "false"
  kBlankLabel,  // _:b: the label
  kAnon,        // []
  kNil,         // ()
  kName,        // a keyword carried as text: a built-in's name, an operator, a modifier
  // Literals and query structure.
  kLiteral,           // String (LangTag | iri)?
  kQuery,             // Prologue, one of the four forms, ValuesClause (optional)
  kPrologue,          // Base and Prefix in order
  kBase,              // Iri
  kPrefix,            // text: the prefix; Iri
  kSelectQuery,       // SelectClause Datasets Where SolutionModifier
  kSubSelect,         // SelectClause Where SolutionModifier Values-or-None
  kConstructQuery,    // ConstructTemplate Datasets Where SolutionModifier; CONSTRUCT WHERE {...}
                      // has None for the template: its pattern's triples are the template
  kDescribeQuery,     // DescribeTargets Datasets Where-or-None SolutionModifier
  kAskQuery,          // Datasets Where SolutionModifier
  kSelectClause,      // text: "", "DISTINCT" or "REDUCED"; children: Var and SelectAs, or
                      // Name("*")
  kSelectAs,          // Expression Var
  kDescribeTargets,   // Var and iri, or Name("*")
  kDatasets,          // From and FromNamed in order
  kFrom,              // iri
  kFromNamed,         // iri
  kWhere,             // GroupGraphPattern
  kNone,              // an optional part left out (keeps positions fixed)
  kSolutionModifier,  // GroupBy-or-None Having-or-None OrderBy-or-None Limit-or-None
                      // Offset-or-None
  kGroupBy,           // conditions: expressions, Var, GroupAs
  kGroupAs,           // Expression Var-or-None: '(' Expression ('AS' Var)? ')'
  kHaving,            // constraints (expressions)
  kOrderBy,           // OrderCondition
  kOrderCondition,    // text: "ASC" or "DESC"; Expression
  kLimit,             // text: the integer
  kOffset,            // text: the integer
  kValues,            // DataVars DataRow* (VALUES in a group, or after a query)
  kDataVars,          // Var*
  kDataRow,           // values: terms, Undef
  kUndef,
  // Graph patterns.
  kGroup,              // '{' ... '}': its elements in order (TriplesBlock, SubSelect, Values and
                       // the patterns below)
  kTriplesBlock,       // Triples in order
  kTriples,            // subject, then Property* (a Collection or BlankNodeList subject may have
                       // none)
  kProperty,           // verb (Var, iri or a path), then its objects
  kBlankNodeList,      // '[' Property+ ']'
  kCollection,         // '(' node+ ')'
  kOptional,           // Group
  kMinus,              // Group
  kUnion,              // Group Group+
  kGraph,              // Var-or-iri Group
  kService,            // text: "SILENT" or ""; Var-or-iri Group
  kFilter,             // Expression
  kBind,               // Expression Var
  kConstructTemplate,  // Triples in order
  // Property paths (section 9).
  kPathAlternative,  // two or more paths
  kPathSequence,     // two or more paths
  kPathInverse,      // one path
  kPathMod,          // text: "?", "*" or "+"; one path
  kPathNegated,      // iri or PathInverse(iri), one or more
  // Expressions.
  kOr,          // two
  kAnd,         // two
  kCompare,     // text: "=", "!=", "<", ">", "<=", ">="; two
  kIn,          // text: "IN" or "NOT IN"; Expression, then the list's members
  kArithmetic,  // text: "+", "-", "*", "/"; two
  kUnary,       // text: "!", "+", "-"; one
  kCall,        // text: the built-in's name in upper case (isIRI -> ISIRI); arguments
  kFunction,    // text: "DISTINCT" or ""; iri, then the arguments
  kAggregate,   // text: the aggregate's name; Name("DISTINCT") or None, then the
                // argument (Name("*") for COUNT(*)), then GROUP_CONCAT's separator
                // (String), if given
  kExists,      // text: "EXISTS" or "NOT EXISTS"; Group
};

// A node's position in the query text: a line and a column in code points, both from 1.
struct SyntaxPosition {
  int line = 0;
  int column = 0;
};

struct SyntaxNode {
  Syntax kind = Syntax::kNone;
  std::string text;
  SyntaxPosition where;
  std::vector<int> children;  // ids in the tree
};

class SyntaxTree {
 public:
  int add(Syntax kind, SyntaxPosition where, std::vector<int> children = {}, std::string text = {});
  int leaf(Syntax kind, SyntaxPosition where, std::string text);
  // Appends `child` to `parent`'s children and returns `parent`.
  int append(int parent, int child);
  const SyntaxNode& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  SyntaxNode& node(int id) { return nodes_[static_cast<std::size_t>(id)]; }
  int root() const { return root_; }
  void set_root(int id) { root_ = id; }

  // The tree under `id` (the root by default) as one S-expression: (Kind "text" child ...).
  std::string dump(int id = -1) const;

 private:
  std::vector<SyntaxNode> nodes_;
  int root_ = -1;
};

std::string_view syntax_name(Syntax kind);

// Whether the expression under `id` holds an aggregate (not looking into EXISTS, whose pattern
// is a query part of its own).
bool has_aggregate(const SyntaxTree& tree, int id);

}  // namespace faultbench::kb::internal
