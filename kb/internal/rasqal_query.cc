#include "kb/internal/rasqal_query.h"

#include <rasqal.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/error.h"
#include "kb/internal/rasqal_aggregates.h"
#include "kb/internal/rasqal_functions.h"
#include "kb/internal/rasqal_terms.h"
#include "kb/internal/sparql_parser.h"
#include "kb/internal/sparql_translate.h"

namespace faultbench::kb::internal {

namespace {

// A comparison operator's text, Rasqal's operator and the bench's own.
struct Comparison {
  std::string_view text;
  rasqal_op rasqal;
  FilterExpr::Compare compare;
};
constexpr Comparison kComparisons[] = {{"=", RASQAL_EXPR_EQ, FilterExpr::Compare::kEq},
                                       {"!=", RASQAL_EXPR_NEQ, FilterExpr::Compare::kNe},
                                       {"<", RASQAL_EXPR_LT, FilterExpr::Compare::kLt},
                                       {">", RASQAL_EXPR_GT, FilterExpr::Compare::kGt},
                                       {"<=", RASQAL_EXPR_LE, FilterExpr::Compare::kLe},
                                       {">=", RASQAL_EXPR_GE, FilterExpr::Compare::kGe}};

const Comparison& comparison_named(std::string_view text) {
  for (const Comparison& c : kComparisons) {
    if (c.text == text) return c;
  }
  return kComparisons[5];  // the parser gives no other text
}

// SPARQL's effective boolean value of an expression's result.
Truth effective_boolean(rasqal_literal* l) {
  switch (l->type) {
    case RASQAL_LITERAL_BOOLEAN:
    case RASQAL_LITERAL_INTEGER:
    case RASQAL_LITERAL_INTEGER_SUBTYPE:
      return l->value.integer != 0 ? Truth::kTrue : Truth::kFalse;
    case RASQAL_LITERAL_FLOAT:
    case RASQAL_LITERAL_DOUBLE:
      return l->value.floating != 0 && !std::isnan(l->value.floating) ? Truth::kTrue
                                                                      : Truth::kFalse;
    case RASQAL_LITERAL_DECIMAL:
      return rasqal_xsd_decimal_is_zero(l->value.decimal) ? Truth::kFalse : Truth::kTrue;
    case RASQAL_LITERAL_STRING:
    case RASQAL_LITERAL_XSD_STRING:
      return l->string_len > 0 ? Truth::kTrue : Truth::kFalse;
    default:
      return Truth::kError;
  }
}

struct Operator {
  rasqal_op op;
  bool list;  // its arguments as one sequence (CONCAT, COALESCE)
};

// The built-ins of SPARQL 1.1 section 17.4 by the grammar's upper-case names, as Rasqal's
// operators (isIRI and isURI are one).
const std::unordered_map<std::string, Operator>& builtins() {
  static const auto* table = new std::unordered_map<std::string, Operator>{
      {"STR", {RASQAL_EXPR_STR, false}},
      {"LANG", {RASQAL_EXPR_LANG, false}},
      {"LANGMATCHES", {RASQAL_EXPR_LANGMATCHES, false}},
      {"DATATYPE", {RASQAL_EXPR_DATATYPE, false}},
      {"BOUND", {RASQAL_EXPR_BOUND, false}},
      {"IRI", {RASQAL_EXPR_IRI, false}},
      {"URI", {RASQAL_EXPR_URI, false}},
      {"BNODE", {RASQAL_EXPR_BNODE, false}},
      {"RAND", {RASQAL_EXPR_RAND, false}},
      {"ABS", {RASQAL_EXPR_ABS, false}},
      {"CEIL", {RASQAL_EXPR_CEIL, false}},
      {"FLOOR", {RASQAL_EXPR_FLOOR, false}},
      {"ROUND", {RASQAL_EXPR_ROUND, false}},
      {"CONCAT", {RASQAL_EXPR_CONCAT, true}},
      {"SUBSTR", {RASQAL_EXPR_SUBSTR, false}},
      {"STRLEN", {RASQAL_EXPR_STRLEN, false}},
      {"REPLACE", {RASQAL_EXPR_REPLACE, false}},
      {"UCASE", {RASQAL_EXPR_UCASE, false}},
      {"LCASE", {RASQAL_EXPR_LCASE, false}},
      {"ENCODE_FOR_URI", {RASQAL_EXPR_ENCODE_FOR_URI, false}},
      {"CONTAINS", {RASQAL_EXPR_CONTAINS, false}},
      {"STRSTARTS", {RASQAL_EXPR_STRSTARTS, false}},
      {"STRENDS", {RASQAL_EXPR_STRENDS, false}},
      {"STRBEFORE", {RASQAL_EXPR_STRBEFORE, false}},
      {"STRAFTER", {RASQAL_EXPR_STRAFTER, false}},
      {"YEAR", {RASQAL_EXPR_YEAR, false}},
      {"MONTH", {RASQAL_EXPR_MONTH, false}},
      {"DAY", {RASQAL_EXPR_DAY, false}},
      {"HOURS", {RASQAL_EXPR_HOURS, false}},
      {"MINUTES", {RASQAL_EXPR_MINUTES, false}},
      {"SECONDS", {RASQAL_EXPR_SECONDS, false}},
      {"TIMEZONE", {RASQAL_EXPR_TIMEZONE, false}},
      {"TZ", {RASQAL_EXPR_TZ, false}},
      {"NOW", {RASQAL_EXPR_NOW, false}},
      {"UUID", {RASQAL_EXPR_UUID, false}},
      {"STRUUID", {RASQAL_EXPR_STRUUID, false}},
      {"MD5", {RASQAL_EXPR_MD5, false}},
      {"SHA1", {RASQAL_EXPR_SHA1, false}},
      {"SHA224", {RASQAL_EXPR_SHA224, false}},
      {"SHA256", {RASQAL_EXPR_SHA256, false}},
      {"SHA384", {RASQAL_EXPR_SHA384, false}},
      {"SHA512", {RASQAL_EXPR_SHA512, false}},
      {"COALESCE", {RASQAL_EXPR_COALESCE, true}},
      {"IF", {RASQAL_EXPR_IF, false}},
      {"STRLANG", {RASQAL_EXPR_STRLANG, false}},
      {"STRDT", {RASQAL_EXPR_STRDT, false}},
      {"SAMETERM", {RASQAL_EXPR_SAMETERM, false}},
      {"ISIRI", {RASQAL_EXPR_ISURI, false}},
      {"ISURI", {RASQAL_EXPR_ISURI, false}},
      {"ISBLANK", {RASQAL_EXPR_ISBLANK, false}},
      {"ISLITERAL", {RASQAL_EXPR_ISLITERAL, false}},
      {"ISNUMERIC", {RASQAL_EXPR_ISNUMERIC, false}},
      {"REGEX", {RASQAL_EXPR_REGEX, false}},
  };
  return *table;
}

const std::unordered_map<std::string, rasqal_op>& aggregate_operators() {
  static const auto* table = new std::unordered_map<std::string, rasqal_op>{
      {"COUNT", RASQAL_EXPR_COUNT},
      {"SUM", RASQAL_EXPR_SUM},
      {"AVG", RASQAL_EXPR_AVG},
      {"MIN", RASQAL_EXPR_MIN},
      {"MAX", RASQAL_EXPR_MAX},
      {"SAMPLE", RASQAL_EXPR_SAMPLE},
      {"GROUP_CONCAT", RASQAL_EXPR_GROUP_CONCAT},
  };
  return *table;
}

constexpr std::string_view kXsdNamespace = "http://www.w3.org/2001/XMLSchema#";

raptor_sequence* new_expression_sequence() {
  return raptor_new_sequence(reinterpret_cast<raptor_data_free_handler>(rasqal_free_expression),
                             reinterpret_cast<raptor_data_print_handler>(rasqal_expression_print));
}

}  // namespace

struct RasqalQuery::Impl : ExpressionCompiler {
  explicit Impl(QueryTerms& t) : terms(t), variables(query) { scopes.push_back({&variables, {}}); }
  ~Impl() override {
    for (rasqal_variable* variable : bound) {
      if (variable->value != nullptr) rasqal_variable_set_value(variable, nullptr);
    }
    for (const auto& [id, literal] : literals) rasqal_free_literal(literal);
    for (rasqal_expression* e : roots) rasqal_free_expression(e);
    evaluator.reset();
    scopes.clear();
    retired.clear();
    if (context != nullptr) rasqal_free_evaluation_context(context);
    if (table != nullptr) rasqal_free_variables_table(table);
    if (world != nullptr) rasqal_free_world(world);
  }

  void parse(std::string_view text, const std::string& base) {
    tree = parse_sparql(text);
    world = rasqal_new_world();
    if (world == nullptr || rasqal_world_open(world) != 0) {
      throw base::InputError("SPARQL query: Rasqal could not start");
    }
    table = rasqal_new_variables_table(world);
    constants = std::make_unique<QueryConstants>(tree, tree.node(tree.root()).children[0], base);
    translate_query(tree, *constants, variables, terms, *this, query);
    // Every variable of every query is known now: which columns identify a solution.
    for (std::size_t i = 0; i < fallbacks.size(); ++i) {
      const Query& q = *scope_of[i];
      for (int c = 0; c < static_cast<int>(q.variables.size()); ++c) {
        const bool selected = std::any_of(q.select.begin(), q.select.end(),
                                          [c](const Extension& x) { return x.variable == c; });
        if (!selected) fallbacks[i].solution_columns.push_back(c);
      }
    }
    scope_of.clear();
  }

  const SyntaxNode& node(int id) const { return tree.node(id); }
  // The variables of the query whose expressions are being compiled: the query's, or a
  // sub-query's.
  QueryVariables& vars() { return *scopes.back().variables; }

  // The Rasqal variable named `name`: one per name, whichever query or sub-query uses it (the
  // row being evaluated sets its value).
  rasqal_variable* rasqal_variable_of(const std::string& name) {
    const auto [at, added] = by_name.try_emplace(name, nullptr);
    if (added) {
      at->second = rasqal_variables_table_add2(table, RASQAL_VARIABLE_TYPE_NORMAL,
                                               reinterpret_cast<const unsigned char*>(name.c_str()),
                                               0, nullptr);
    }
    return at->second;
  }

  // The column of a Rasqal variable in the rows of the query being compiled: one of
  // rasqal_variable_of's, or an aggregate's stand-in, whose name the lifter gave ("aggregate
  // 0": a space, which no SPARQL variable can hold).
  int index_of(rasqal_variable* v) {
    bound.insert(v);
    return vars().of(reinterpret_cast<const char*>(v->name));
  }

  rasqal_expression* literal_expression(const Term& t) {
    return rasqal_new_literal_expression(world, new_rasqal_literal(world, t));
  }

  // An expression being built, freed if what contains it is never made (an error part way).
  struct ExpressionFree {
    void operator()(rasqal_expression* e) const { rasqal_free_expression(e); }
  };
  using Owned = std::unique_ptr<rasqal_expression, ExpressionFree>;

  // The Rasqal expression of syntax node `id` (the caller owns it). Every part is built before
  // the node that takes them over, so that an error (a prefix not declared, EXISTS inside a
  // computed expression) leaves nothing behind.
  rasqal_expression* build(int id) { return owned(id).release(); }

  Owned owned(int id) {
    const SyntaxNode& n = node(id);
    std::vector<Owned> args;
    const bool operator_node = n.kind == Syntax::kOr || n.kind == Syntax::kAnd ||
                               n.kind == Syntax::kCompare || n.kind == Syntax::kArithmetic ||
                               n.kind == Syntax::kUnary || n.kind == Syntax::kIn;
    if (operator_node) {
      for (int child : n.children) args.push_back(owned(child));
    }
    const auto take = [&args](std::size_t i) {
      return i < args.size() ? args[i].release() : nullptr;
    };
    switch (n.kind) {
      case Syntax::kVar:
        return Owned(rasqal_new_literal_expression(
            world, rasqal_new_variable_literal(world, rasqal_variable_of(n.text))));
      case Syntax::kOr:
      case Syntax::kAnd: {
        const rasqal_op op = n.kind == Syntax::kOr ? RASQAL_EXPR_OR : RASQAL_EXPR_AND;
        rasqal_expression* a = take(0);
        return Owned(rasqal_new_2op_expression(world, op, a, take(1)));
      }
      case Syntax::kCompare: {
        const rasqal_op op = comparison_named(n.text).rasqal;
        rasqal_expression* a = take(0);
        return Owned(rasqal_new_2op_expression(world, op, a, take(1)));
      }
      case Syntax::kArithmetic: {
        const rasqal_op op = n.text == "+"   ? RASQAL_EXPR_PLUS
                             : n.text == "-" ? RASQAL_EXPR_MINUS
                             : n.text == "*" ? RASQAL_EXPR_STAR
                                             : RASQAL_EXPR_SLASH;
        rasqal_expression* a = take(0);
        return Owned(rasqal_new_2op_expression(world, op, a, take(1)));
      }
      case Syntax::kUnary:
        if (n.text == "+") return std::move(args[0]);
        return Owned(rasqal_new_1op_expression(
            world, n.text == "!" ? RASQAL_EXPR_BANG : RASQAL_EXPR_UMINUS, take(0)));
      case Syntax::kIn: {
        raptor_sequence* members = new_expression_sequence();
        for (std::size_t i = 1; i < args.size(); ++i) raptor_sequence_push(members, take(i));
        return Owned(rasqal_new_set_expression(
            world, n.text == "IN" ? RASQAL_EXPR_IN : RASQAL_EXPR_NOT_IN, take(0), members));
      }
      case Syntax::kCall:
        return call(n);
      case Syntax::kFunction:
        return function(n);
      case Syntax::kAggregate:
        return aggregate_expression(n);
      case Syntax::kExists:
        unsupported("EXISTS inside a computed expression");
      default:
        return Owned(literal_expression(constants->term(id)));
    }
  }

  Owned call(const SyntaxNode& n) {
    const auto found = builtins().find(n.text);
    if (found == builtins().end()) unsupported(n.text);
    const Operator& o = found->second;
    std::vector<Owned> args;
    for (int child : n.children) args.push_back(owned(child));
    if (o.list) {
      raptor_sequence* sequence = new_expression_sequence();
      for (Owned& a : args) raptor_sequence_push(sequence, a.release());
      return Owned(rasqal_new_expr_seq_expression(world, o.op, sequence));
    }
    args.resize(4);
    rasqal_expression* a[4] = {args[0].release(), args[1].release(), args[2].release(),
                               args[3].release()};
    switch (n.children.size()) {
      case 0:
        if (o.op == RASQAL_EXPR_BNODE)
          return Owned(rasqal_new_1op_expression(world, o.op, nullptr));
        return Owned(rasqal_new_0op_expression(world, o.op));
      case 1:
        return Owned(rasqal_new_1op_expression(world, o.op, a[0]));
      case 2:
        if (o.op == RASQAL_EXPR_REGEX || o.op == RASQAL_EXPR_SUBSTR)
          return Owned(rasqal_new_3op_expression(world, o.op, a[0], a[1], nullptr));
        return Owned(rasqal_new_2op_expression(world, o.op, a[0], a[1]));
      case 3:
        if (o.op == RASQAL_EXPR_REPLACE)
          return Owned(rasqal_new_4op_expression(world, o.op, a[0], a[1], a[2], nullptr));
        return Owned(rasqal_new_3op_expression(world, o.op, a[0], a[1], a[2]));
      default:
        return Owned(rasqal_new_4op_expression(world, o.op, a[0], a[1], a[2], a[3]));
    }
  }

  // iri(args): an XSD cast (section 17.5) when the IRI is an XSD datatype's and there is one
  // argument, as Rasqal's own parser reads it; any other function is Rasqal's to know.
  Owned function(const SyntaxNode& n) {
    const std::string name = constants->iri(n.children[0]);
    std::vector<Owned> args;
    for (std::size_t i = 1; i < n.children.size(); ++i) args.push_back(owned(n.children[i]));
    raptor_uri* uri = raptor_new_uri(rasqal_world_get_raptor(world),
                                     reinterpret_cast<const unsigned char*>(name.c_str()));
    if (args.size() == 1 && name.rfind(kXsdNamespace, 0) == 0) {
      return Owned(rasqal_new_cast_expression(world, uri, args[0].release()));
    }
    raptor_sequence* sequence = new_expression_sequence();
    for (Owned& a : args) raptor_sequence_push(sequence, a.release());
    return Owned(rasqal_new_function_expression(
        world, uri, sequence, nullptr, n.text == "DISTINCT" ? RASQAL_EXPR_FLAG_DISTINCT : 0));
  }

  Owned aggregate_expression(const SyntaxNode& n) {
    const rasqal_op op = aggregate_operators().at(n.text);
    const unsigned int flags =
        node(n.children[0]).kind == Syntax::kName ? RASQAL_EXPR_FLAG_DISTINCT : 0;
    const int argument = n.children[1];
    Owned value = node(argument).kind == Syntax::kName
                      ? Owned(rasqal_new_0op_expression(world, RASQAL_EXPR_VARSTAR))
                      : owned(argument);
    if (op != RASQAL_EXPR_GROUP_CONCAT) {
      return Owned(
          rasqal_new_aggregate_function_expression(world, op, value.release(), nullptr, flags));
    }
    raptor_sequence* args = new_expression_sequence();
    raptor_sequence_push(args, value.release());
    rasqal_literal* separator =
        n.children.size() > 2 ? new_rasqal_literal(world, Term::literal(node(n.children[2]).text))
                              : nullptr;
    return Owned(rasqal_new_group_concat_expression(world, flags, args, separator));
  }

  // ExpressionCompiler
  bool has_aggregate(int id) const override { return internal::has_aggregate(tree, id); }

  int value(int id, bool grouped) override {
    rasqal_expression* e = build(id);
    roots.push_back(e);
    if (grouped) {
      std::unique_ptr<AggregateLifter>& lifter = scopes.back().lifter;
      if (lifter == nullptr) lifter = std::make_unique<AggregateLifter>(world);
      e = lifter->lift(e);
    }
    return fallback(e);
  }

  std::vector<Aggregate> aggregates() override {
    std::vector<Aggregate> out;
    if (const auto& lifter = scopes.back().lifter) {
      for (const AggregateLifter::Lifted& l : lifter->lifted()) out.push_back(aggregate(l));
    }
    return out;
  }

  void enter(QueryVariables& inner) override { scopes.push_back({&inner, {}}); }

  void leave() override {
    // Its aggregates stay: the fallbacks read them.
    retired.push_back(std::move(scopes.back().lifter));
    scopes.pop_back();
  }

  // The variables syntax node `id` mentions, EXISTS's patterns included, once each: a filter
  // is tested early only where all of them are bound.
  void read_variables(int id, std::vector<int>& out) {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kVar) {
      const int v = vars().of(n.text);
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
    for (int child : n.children) read_variables(child, out);
  }

  // A comparison operand the algebra can compute: a variable or a constant.
  bool operand(int id, FilterExpr::Operand& out) {
    const SyntaxNode& n = node(id);
    if (n.kind == Syntax::kVar) {
      out.variable = vars().of(n.text);
      return true;
    }
    switch (n.kind) {
      case Syntax::kIri:
      case Syntax::kPrefixedName:
        return true;
      case Syntax::kLiteral:
      case Syntax::kInteger:
      case Syntax::kDecimal:
      case Syntax::kDouble:
      case Syntax::kBoolean: {
        const Term constant = constants->term(id);
        out.number = parse_xsd_number(constant.value, constant.datatype);
        out.language_tagged = !constant.language.empty();
        out.literal = true;
        return true;
      }
      default:
        return false;
    }
  }

  // A constant simple or xsd:string literal's text, or nullopt.
  std::optional<std::string> constant_string(int id) {
    if (node(id).kind != Syntax::kLiteral) return std::nullopt;
    const Term t = constants->term(id);
    if (!t.language.empty() || t.datatype != kXsdString) return std::nullopt;
    return t.value;
  }

  // regex(?v, "pattern" [, "flags"]) or regex(str(?v), ...): matched here (ICU, with Unicode
  // case folding for "i"), not by Rasqal, whose "i" folds ASCII only.
  bool regex(const SyntaxNode& n, FilterExpr::Regex& out) {
    int text = n.children[0];
    if (node(text).kind == Syntax::kCall && node(text).text == "STR") {
      out.of_str = true;
      text = node(text).children[0];
    }
    if (node(text).kind != Syntax::kVar) return false;
    const std::optional<std::string> pattern = constant_string(n.children[1]);
    const std::optional<std::string> flags =
        n.children.size() < 3 ? std::optional<std::string>("") : constant_string(n.children[2]);
    if (!pattern || !flags) return false;
    out.variable = vars().of(node(text).text);
    out.pattern = *pattern;
    out.flags = *flags;
    return true;
  }

  std::unique_ptr<FilterExpr> filter(int id) override {
    auto out = std::make_unique<FilterExpr>();
    read_variables(id, out->variables);
    const SyntaxNode& n = node(id);
    switch (n.kind) {
      case Syntax::kExists: {
        out->op = FilterExpr::Op::kExists;
        out->exists = translate_group(n.children[0]);
        if (n.text == "EXISTS") return out;
        auto negation = std::make_unique<FilterExpr>();
        negation->op = FilterExpr::Op::kNot;
        negation->variables = out->variables;
        negation->args.push_back(std::move(out));
        return negation;
      }
      case Syntax::kOr:
      case Syntax::kAnd:
        out->op = n.kind == Syntax::kAnd ? FilterExpr::Op::kAnd : FilterExpr::Op::kOr;
        out->args.push_back(filter(n.children[0]));
        out->args.push_back(filter(n.children[1]));
        return out;
      case Syntax::kUnary:
        if (n.text == "!") {
          out->op = FilterExpr::Op::kNot;
          out->args.push_back(filter(n.children[0]));
          return out;
        }
        break;
      case Syntax::kCall:
        if (n.text == "BOUND" && node(n.children[0]).kind == Syntax::kVar) {
          out->op = FilterExpr::Op::kBound;
          out->bound_variable = vars().of(node(n.children[0]).text);
          return out;
        }
        if (n.text == "REGEX" && regex(n, out->regex)) {
          out->op = FilterExpr::Op::kRegex;
          return out;
        }
        break;
      case Syntax::kCompare:
        if (operand(n.children[0], out->lhs) && operand(n.children[1], out->rhs)) {
          out->op = FilterExpr::Op::kCompare;
          out->compare = comparison_named(n.text).compare;
        }
        break;
      default:
        break;
    }
    // Computed by Rasqal: everything else, and comparisons whose operands are not numbers.
    rasqal_expression* e = build(id);
    roots.push_back(e);
    out->fallback = fallback(e);
    return out;
  }

  // Registers `e` for Rasqal to evaluate; returns its number.
  int fallback(rasqal_expression* e) {
    Fallback f{e, {}, {}};
    bindings_of(e, f.bindings);
    fallbacks.push_back(std::move(f));
    scope_of.push_back(&vars().query());
    return static_cast<int>(fallbacks.size()) - 1;
  }

  // The variables of Rasqal expression `e` and their columns, once each.
  void bindings_of(rasqal_expression* e, std::vector<std::pair<rasqal_variable*, int>>& out) {
    if (e == nullptr) return;
    if (e->literal != nullptr && e->literal->type == RASQAL_LITERAL_VARIABLE) {
      rasqal_variable* v = e->literal->value.variable;
      const bool seen =
          std::any_of(out.begin(), out.end(), [v](const auto& b) { return b.first == v; });
      if (!seen) out.emplace_back(v, index_of(v));
    }
    for (rasqal_expression* arg : {e->arg1, e->arg2, e->arg3, e->arg4}) bindings_of(arg, out);
    for (raptor_sequence* seq : {e->args, e->params}) {
      const int n = seq != nullptr ? raptor_sequence_size(seq) : 0;
      for (int i = 0; i < n; ++i) {
        bindings_of(static_cast<rasqal_expression*>(raptor_sequence_get_at(seq, i)), out);
      }
    }
  }

  // The algebra's form of a lifted aggregate.
  Aggregate aggregate(const AggregateLifter::Lifted& l) {
    rasqal_expression* e = l.aggregate;
    Aggregate a;
    switch (e->op) {
      case RASQAL_EXPR_SUM:
        a.kind = Aggregate::Kind::kSum;
        break;
      case RASQAL_EXPR_AVG:
        a.kind = Aggregate::Kind::kAvg;
        break;
      case RASQAL_EXPR_MIN:
        a.kind = Aggregate::Kind::kMin;
        break;
      case RASQAL_EXPR_MAX:
        a.kind = Aggregate::Kind::kMax;
        break;
      case RASQAL_EXPR_SAMPLE:
        a.kind = Aggregate::Kind::kSample;
        break;
      case RASQAL_EXPR_GROUP_CONCAT:
        a.kind = Aggregate::Kind::kGroupConcat;
        if (e->literal != nullptr && e->literal->string != nullptr) {
          a.separator = reinterpret_cast<const char*>(e->literal->string);
        }
        break;
      default:
        a.kind = Aggregate::Kind::kCount;
        break;
    }
    a.distinct = (e->flags & RASQAL_EXPR_FLAG_DISTINCT) != 0;
    rasqal_expression* argument = e->arg1;
    if (argument == nullptr && e->args != nullptr && raptor_sequence_size(e->args) > 0) {
      if (raptor_sequence_size(e->args) > 1) unsupported("an aggregate of several expressions");
      argument = static_cast<rasqal_expression*>(raptor_sequence_get_at(e->args, 0));
    }
    if (argument == nullptr) unsupported("an aggregate without an argument");
    if (argument->op != RASQAL_EXPR_VARSTAR) a.argument = fallback(argument);
    a.column = index_of(l.variable);
    return a;
  }

  // The Rasqal form of a stored term, made once per term and query.
  rasqal_literal* literal(TermId id) {
    const auto [it, fresh] = literals.try_emplace(id, nullptr);
    if (fresh) it->second = new_rasqal_literal(world, terms.term(id));
    return it->second;
  }

  // The result of expression `index` on `row` (the caller frees it), or null on an error.
  rasqal_literal* compute(int index, const TermId* row) {
    const Fallback& f = fallbacks[static_cast<std::size_t>(index)];
    for (const auto& [v, column] : f.bindings) {
      rasqal_literal* value = row[column] != kAnyTerm ? literal(row[column]) : nullptr;
      if (row[column] != kAnyTerm && value == nullptr) return nullptr;
      rasqal_variable_set_value(
          v, value != nullptr ? rasqal_new_literal_from_literal(value) : nullptr);
    }
    if (evaluator == nullptr) evaluator = std::make_unique<ExpressionEvaluator>(world);
    // The solution, for BNODE(str): one blank node per string and solution (FNV-1a of its
    // row, but for what SELECT's expressions add to it).
    std::uint64_t solution = 0xcbf29ce484222325ull;
    for (int c : f.solution_columns) solution = (solution ^ row[c]) * 0x100000001b3ull;
    evaluator->set_solution(solution);
    return evaluator->evaluate(f.expression, evaluation_context());
  }

  Truth evaluate(int index, const TermId* row) {
    rasqal_literal* result = compute(index, row);
    if (result == nullptr) return Truth::kError;
    const Truth truth = effective_boolean(result);
    rasqal_free_literal(result);
    return truth;
  }

  std::optional<Term> value(int index, const TermId* row) {
    rasqal_literal* result = compute(index, row);
    if (result == nullptr) return std::nullopt;
    std::optional<Term> term = value_term(result);
    rasqal_free_literal(result);
    return term;
  }

  rasqal_evaluation_context* evaluation_context() {
    if (context == nullptr) {
      context =
          rasqal_new_evaluation_context(world, nullptr, RASQAL_COMPARE_XQUERY | RASQAL_COMPARE_URI);
      // IRI() and URI() resolve against the query's BASE (SPARQL 1.1 section 17.4.2.8); RAND()
      // draws the same numbers on every run.
      if (!constants->base().empty()) {
        raptor_uri* base =
            raptor_new_uri(rasqal_world_get_raptor(world),
                           reinterpret_cast<const unsigned char*>(constants->base().c_str()));
        rasqal_evaluation_context_set_base_uri(context, base);  // Rasqal keeps a copy
        raptor_free_uri(base);
      }
      rasqal_evaluation_context_set_rand_seed(context, 1);
    }
    return context;
  }

  std::optional<Term> arithmetic(char op, const Term& a, const Term& b) {
    rasqal_expression* e = rasqal_new_2op_expression(
        world, op == '+' ? RASQAL_EXPR_PLUS : RASQAL_EXPR_SLASH,
        rasqal_new_literal_expression(world, new_rasqal_literal(world, integer_promoted(a))),
        rasqal_new_literal_expression(world, new_rasqal_literal(world, integer_promoted(b))));
    int error = 0;
    rasqal_literal* result = rasqal_expression_evaluate2(e, evaluation_context(), &error);
    std::optional<Term> term;
    if (result != nullptr) {
      if (error == 0) term = value_term(result);
      rasqal_free_literal(result);
    }
    rasqal_free_expression(e);
    return term;
  }

  struct Fallback {
    rasqal_expression* expression;
    std::vector<std::pair<rasqal_variable*, int>> bindings;  // its variables and their columns
    std::vector<int> solution_columns;  // what identifies its row's solution (BNODE)
  };

  QueryTerms& terms;
  Query query;
  QueryVariables variables;
  SyntaxTree tree;
  std::unique_ptr<QueryConstants> constants;
  rasqal_world* world = nullptr;
  rasqal_variables_table* table = nullptr;  // the query's variables
  rasqal_evaluation_context* context = nullptr;
  std::unique_ptr<ExpressionEvaluator> evaluator;
  // The query, then each sub-query being compiled, with the lifter of its aggregates.
  struct Scope {
    QueryVariables* variables;
    std::unique_ptr<AggregateLifter> lifter;
  };
  std::vector<Scope> scopes;
  std::vector<std::unique_ptr<AggregateLifter>> retired;  // the sub-queries' lifters
  std::vector<rasqal_expression*> roots;  // every expression built, freed at the end
  std::unordered_map<std::string, rasqal_variable*> by_name;
  std::set<rasqal_variable*> bound;  // every variable a fallback sets
  std::vector<Fallback> fallbacks;
  // Each fallback's query (or sub-query), until its solution_columns are known.
  std::vector<const Query*> scope_of;
  std::unordered_map<TermId, rasqal_literal*> literals;
};

RasqalQuery::RasqalQuery(std::string_view text, QueryTerms& terms, const std::string& base_iri)
    : impl_(std::make_unique<Impl>(terms)) {
  impl_->parse(text, base_iri);
}

RasqalQuery::~RasqalQuery() = default;

const Query& RasqalQuery::query() const { return impl_->query; }

Truth RasqalQuery::evaluate(int fallback, const TermId* row) {
  return impl_->evaluate(fallback, row);
}

std::optional<Term> RasqalQuery::value(int fallback, const TermId* row) {
  return impl_->value(fallback, row);
}

std::optional<Term> RasqalQuery::arithmetic(char op, const Term& a, const Term& b) {
  return impl_->arithmetic(op, a, b);
}

}  // namespace faultbench::kb::internal
