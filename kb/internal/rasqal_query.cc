#include "kb/internal/rasqal_query.h"

#include <rasqal.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/error.h"
#include "kb/internal/rasqal_aggregates.h"
#include "kb/internal/rasqal_functions.h"
#include "kb/internal/rasqal_terms.h"

namespace faultbench::kb::internal {

namespace {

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

bool is_variable(rasqal_expression* e) {
  return e != nullptr && e->op == RASQAL_EXPR_LITERAL && e->literal != nullptr &&
         e->literal->type == RASQAL_LITERAL_VARIABLE;
}

}  // namespace

struct RasqalQuery::Impl {
  explicit Impl(QueryTerms& t) : terms(t) {}
  ~Impl() {
    for (const auto& [variable, index] : variables) {
      if (variable->value != nullptr) rasqal_variable_set_value(variable, nullptr);
    }
    for (const auto& [id, literal] : literals) rasqal_free_literal(literal);
    evaluator.reset();
    lifter.reset();
    if (context != nullptr) rasqal_free_evaluation_context(context);
    if (rasqal != nullptr) rasqal_free_query(rasqal);
    if (world != nullptr) rasqal_free_world(world);
  }

  // Collects Rasqal's error messages (warnings, such as unused variables, are dropped).
  static void log(void* user_data, raptor_log_message* message) {
    if (message->level < RAPTOR_LOG_LEVEL_ERROR) return;
    auto* self = static_cast<Impl*>(user_data);
    if (!self->error.empty()) return;
    const std::string text = message->text != nullptr ? message->text : "error";
    int line = message->locator != nullptr ? message->locator->line : -1;
    int column = message->locator != nullptr ? message->locator->column : -1;
    if (line <= 0) self->locate_quoted(text, line, column);
    std::string where = "SPARQL query";
    if (line > 0) {
      where.append(", line ").append(std::to_string(line));
      if (column >= 0) where.append(", column ").append(std::to_string(column));
    }
    self->error = where.append(": ").append(text);
  }

  // Refuses the query with `message`, placed as Rasqal's errors are (log, locate_quoted).
  [[noreturn]] void refuse(const std::string& message) const {
    int line = -1, column = -1;
    locate_quoted(message, line, column);
    std::string where = "SPARQL query";
    if (line > 0) {
      where.append(", line ").append(std::to_string(line));
      if (column >= 0) where.append(", column ").append(std::to_string(column));
    }
    throw base::InputError(where.append(": ").append(message));
  }

  // Rasqal reports some errors (an undeclared prefix) without a place but quoting the token:
  // the line and column of the token's first occurrence in the query.
  void locate_quoted(const std::string& message, int& line, int& column) const {
    const std::size_t open = message.find('"');
    const std::size_t close = open == std::string::npos ? open : message.find('"', open + 1);
    if (close == std::string::npos || close == open + 1) return;
    const std::size_t at = text.find(message.substr(open + 1, close - open - 1));
    if (at == std::string::npos) return;
    const std::size_t line_start = text.rfind('\n', at);
    line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    column = 1 + static_cast<int>(line_start == std::string::npos ? at : at - line_start - 1);
  }

  void parse(std::string_view query_text) {
    world = rasqal_new_world();
    if (world == nullptr || rasqal_world_open(world) != 0) {
      throw base::InputError("SPARQL query: Rasqal could not start");
    }
    rasqal_world_set_log_handler(world, this, &Impl::log);
    rasqal = rasqal_new_query(world, "sparql", nullptr);
    text = query_text;
    if (rasqal_query_prepare(rasqal, reinterpret_cast<const unsigned char*>(text.c_str()),
                             nullptr) != 0) {
      throw base::InputError(error.empty() ? "SPARQL query: Rasqal could not parse it" : error);
    }
    translate();
  }

  void translate() {
    const rasqal_query_verb verb = rasqal_query_get_verb(rasqal);
    if (verb != RASQAL_QUERY_VERB_SELECT && verb != RASQAL_QUERY_VERB_ASK) {
      unsupported("a query other than SELECT or ASK");
    }
    query.is_ask = verb == RASQAL_QUERY_VERB_ASK;
    if (rasqal_query_get_data_graph(rasqal, 0) != nullptr) unsupported("FROM");
    if (rasqal_query_get_bindings_variable(rasqal, 0) != nullptr) unsupported("VALUES");
    rasqal_graph_pattern* where = rasqal_query_get_query_graph_pattern(rasqal);
    if (where != nullptr) {
      query.where = pattern(where);
    } else {
      query.where = std::make_unique<PatternNode>();
      query.where->kind = PatternNode::Kind::kGroup;
    }
    raptor_sequence* projected =
        query.is_ask ? nullptr : rasqal_query_get_bound_variable_sequence(rasqal);
    const int n = projected != nullptr ? raptor_sequence_size(projected) : 0;
    const auto projected_at = [projected](int i) {
      return static_cast<rasqal_variable*>(raptor_sequence_get_at(projected, i));
    };
    query.grouped = rasqal_query_get_group_condition(rasqal, 0) != nullptr ||
                    rasqal_query_get_having_condition(rasqal, 0) != nullptr;
    for (int i = 0; i < n; ++i) query.grouped |= has_aggregate(projected_at(i)->expression);
    for (int i = 0; rasqal_expression* e = rasqal_query_get_order_condition(rasqal, i); ++i) {
      query.grouped |= has_aggregate(e);
    }
    // The variables a group's row binds: its keys', then the select expressions' in turn.
    std::set<int> grouped_variables;
    std::set<rasqal_variable*> key_variables;
    if (query.grouped) {
      lifter = std::make_unique<AggregateLifter>(world);
      for (int i = 0; rasqal_expression* e = rasqal_query_get_group_condition(rasqal, i); ++i) {
        GroupKey key;
        if (is_variable(e)) {
          rasqal_variable* v = e->literal->value.variable;
          key.variable = variable(v);
          if (v->expression != nullptr) key.expression = value_of(v->expression);
          grouped_variables.insert(key.variable);
          key_variables.insert(v);
        } else {
          key.expression = value_of(e);
        }
        query.group_by.push_back(key);
      }
    }
    if (!query.is_ask) {
      std::set<int> in_scope;
      add_in_scope(*query.where, in_scope);
      // SELECT *: the variables in scope (Rasqal's list also has those of a MINUS).
      const bool star = rasqal_query_get_wildcard(rasqal) != 0;
      if (star && query.grouped) refuse("\"*\" (SELECT *) with GROUP BY (SPARQL 1.1, 18.2.4.1)");
      for (int i = 0; i < n; ++i) {
        rasqal_variable* v = projected_at(i);
        const int index = variable(v);
        if (star && in_scope.count(index) == 0) continue;
        if (v->expression != nullptr && key_variables.count(v) == 0) {
          // SPARQL 1.1 section 18.2.1: the variable of (expr AS ?v) is new to the query.
          if (!in_scope.insert(index).second) {
            refuse("\"?" + query.variables[index] +
                   "\" of a SELECT expression is in scope already (SPARQL 1.1, 18.2.1)");
          }
          rasqal_expression* e = query.grouped ? lifter->lift(v->expression) : v->expression;
          if (query.grouped) require_grouped(e, grouped_variables);
          query.select.push_back({index, value_of(e)});
          grouped_variables.insert(index);
        } else if (query.grouped && grouped_variables.count(index) == 0) {
          refuse("\"?" + query.variables[index] +
                 "\" is neither grouped nor computed from the groups (SPARQL 1.1, 18.2.4.1)");
        }
        query.projection.push_back(index);
      }
    }
    for (int i = 0; rasqal_expression* e = rasqal_query_get_having_condition(rasqal, i); ++i) {
      query.having.push_back(value_of(lifter->lift(e)));
    }
    query.distinct = rasqal_query_get_distinct(rasqal) != 0;
    if (const int limit = rasqal_query_get_limit(rasqal); limit >= 0) query.limit = limit;
    if (const int offset = rasqal_query_get_offset(rasqal); offset > 0) query.offset = offset;
    for (int i = 0; rasqal_expression* e = rasqal_query_get_order_condition(rasqal, i); ++i) {
      OrderKey key;
      rasqal_expression* target = e;
      if (e->op == RASQAL_EXPR_ORDER_COND_ASC || e->op == RASQAL_EXPR_ORDER_COND_DESC) {
        key.descending = e->op == RASQAL_EXPR_ORDER_COND_DESC;
        target = e->arg1;
      }
      if (is_variable(target)) {
        key.variable = variable(target->literal->value.variable);
      } else {
        key.expression = value_of(query.grouped ? lifter->lift(target) : target);
      }
      query.order.push_back(key);
    }
    if (query.grouped) {
      for (const AggregateLifter::Lifted& l : lifter->lifted())
        query.aggregates.push_back(aggregate(l));
    }
  }

  static bool has_aggregate(rasqal_expression* e) {
    if (e == nullptr) return false;
    if (AggregateLifter::is_aggregate(e)) return true;
    for (rasqal_expression* arg : {e->arg1, e->arg2, e->arg3, e->arg4}) {
      if (has_aggregate(arg)) return true;
    }
    const int n = e->args != nullptr ? raptor_sequence_size(e->args) : 0;
    for (int i = 0; i < n; ++i) {
      if (has_aggregate(static_cast<rasqal_expression*>(raptor_sequence_get_at(e->args, i)))) {
        return true;
      }
    }
    return false;
  }

  // A select expression of a grouped query reads, outside its aggregates, only variables a
  // group's row binds (SPARQL 1.1 section 18.2.4.1). `e` has its aggregates lifted already.
  void require_grouped(rasqal_expression* e, const std::set<int>& grouped) {
    std::vector<int> used;
    mentioned(e, used);
    for (const int v : used) {
      if (grouped.count(v) != 0 || is_aggregate_column(v)) continue;
      refuse("\"?" + query.variables[v] +
             "\" in a SELECT expression is neither grouped nor aggregated (SPARQL 1.1, 18.2.4.1)");
    }
  }

  bool is_aggregate_column(int index) {
    for (const AggregateLifter::Lifted& l : lifter->lifted()) {
      if (variable(l.variable) == index) return true;
    }
    return false;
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
    if (argument->op != RASQAL_EXPR_VARSTAR) a.argument = value_of(argument);
    a.column = variable(l.variable);
    return a;
  }

  // The variables in scope of `node` (SPARQL 1.1 section 18.2.1), into `out`.
  static void add_in_scope(const PatternNode& node, std::set<int>& out) {
    switch (node.kind) {
      case PatternNode::Kind::kBasic:
        for (const TriplePatternSlots& t : node.triples) {
          for (const Slot* s : {&t.s, &t.p, &t.o}) {
            if (s->is_variable()) out.insert(s->variable);
          }
        }
        return;
      case PatternNode::Kind::kBind:
        out.insert(node.bind.variable);
        return;
      case PatternNode::Kind::kFilter:
      case PatternNode::Kind::kMinus:  // the subtracted pattern binds nothing of the result
        return;
      default:
        for (const auto& child : node.children) add_in_scope(*child, out);
    }
  }

  // The index of a Rasqal variable in Query::variables, adding it when new.
  int variable(rasqal_variable* v) {
    const auto [it, fresh] = variables.try_emplace(v, static_cast<int>(query.variables.size()));
    if (fresh) query.variables.emplace_back(reinterpret_cast<const char*>(v->name));
    return it->second;
  }

  Slot slot(rasqal_literal* l) {
    Slot s;
    if (l->type == RASQAL_LITERAL_VARIABLE) {
      s.variable = variable(l->value.variable);
    } else if (const auto id = terms.dictionary().find(term_of(l))) {
      s.constant = *id;
    }
    return s;
  }

  std::unique_ptr<PatternNode> pattern(rasqal_graph_pattern* gp) {
    auto node = std::make_unique<PatternNode>();
    const auto children = [&] {
      for (int i = 0; rasqal_graph_pattern* sub = rasqal_graph_pattern_get_sub_graph_pattern(gp, i);
           ++i) {
        node->children.push_back(pattern(sub));
      }
    };
    const rasqal_graph_pattern_operator op = rasqal_graph_pattern_get_operator(gp);
    switch (op) {
      case RASQAL_GRAPH_PATTERN_OPERATOR_BASIC:
        node->kind = PatternNode::Kind::kBasic;
        for (int i = 0; rasqal_triple* t = rasqal_graph_pattern_get_triple(gp, i); ++i) {
          if (t->origin != nullptr) unsupported("GRAPH");
          node->triples.push_back(
              TriplePatternSlots{slot(t->subject), slot(t->predicate), slot(t->object)});
        }
        if (rasqal_graph_pattern_get_sub_graph_pattern(gp, 0) != nullptr) {
          unsupported("a nested pattern in a basic graph pattern");
        }
        break;
      case RASQAL_GRAPH_PATTERN_OPERATOR_GROUP:
        node->kind = PatternNode::Kind::kGroup;
        children();
        break;
      case RASQAL_GRAPH_PATTERN_OPERATOR_UNION:
        node->kind = PatternNode::Kind::kUnion;
        children();
        break;
      case RASQAL_GRAPH_PATTERN_OPERATOR_OPTIONAL:
      case RASQAL_GRAPH_PATTERN_OPERATOR_MINUS:
        node->kind = op == RASQAL_GRAPH_PATTERN_OPERATOR_OPTIONAL ? PatternNode::Kind::kOptional
                                                                  : PatternNode::Kind::kMinus;
        children();
        if (node->children.size() != 1) {
          // OPTIONAL or MINUS over several patterns: their group.
          auto group = std::make_unique<PatternNode>();
          group->kind = PatternNode::Kind::kGroup;
          group->children = std::move(node->children);
          node->children.clear();
          node->children.push_back(std::move(group));
        }
        break;
      case RASQAL_GRAPH_PATTERN_OPERATOR_FILTER:
        node->kind = PatternNode::Kind::kFilter;
        node->filter = expression(rasqal_graph_pattern_get_filter_expression(gp));
        return node;
      case RASQAL_GRAPH_PATTERN_OPERATOR_GRAPH:
        unsupported("GRAPH");
      case RASQAL_GRAPH_PATTERN_OPERATOR_LET: {
        // BIND(expr AS ?v): Rasqal keeps the expression where a filter's would be.
        rasqal_expression* e = rasqal_graph_pattern_get_filter_expression(gp);
        rasqal_variable* v = rasqal_graph_pattern_get_variable(gp);
        if (e == nullptr || v == nullptr) unsupported("this BIND");
        node->kind = PatternNode::Kind::kBind;
        node->bind = {variable(v), value_of(e)};
        return node;
      }
      case RASQAL_GRAPH_PATTERN_OPERATOR_SELECT:
        unsupported("a sub-query");
      case RASQAL_GRAPH_PATTERN_OPERATOR_SERVICE:
        unsupported("SERVICE");
      case RASQAL_GRAPH_PATTERN_OPERATOR_VALUES:
        unsupported("VALUES");
      default:
        unsupported("this graph pattern");
    }
    if (rasqal_expression* f = rasqal_graph_pattern_get_filter_expression(gp)) {
      // A filter attached to the pattern itself: the group of the pattern and the filter.
      if (node->kind != PatternNode::Kind::kBasic && node->kind != PatternNode::Kind::kGroup) {
        unsupported("a filter attached to OPTIONAL or UNION");
      }
      auto filter = std::make_unique<PatternNode>();
      filter->kind = PatternNode::Kind::kFilter;
      filter->filter = expression(f);
      auto group = std::make_unique<PatternNode>();
      group->kind = PatternNode::Kind::kGroup;
      group->children.push_back(std::move(node));
      group->children.push_back(std::move(filter));
      return group;
    }
    return node;
  }

  // Every variable `e` mentions, into `out` (once each). An aggregate still here is outside
  // SELECT, HAVING and ORDER BY (in a FILTER, or inside another aggregate), where it has no
  // meaning: it is refused rather than evaluated to an error.
  void mentioned(rasqal_expression* e, std::vector<int>& out) {
    if (e == nullptr) return;
    if (AggregateLifter::is_aggregate(e) || e->op == RASQAL_EXPR_VARSTAR) {
      unsupported("an aggregate");
    }
    if (e->literal != nullptr && e->literal->type == RASQAL_LITERAL_VARIABLE) {
      const int v = variable(e->literal->value.variable);
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
    for (rasqal_expression* arg : {e->arg1, e->arg2, e->arg3, e->arg4}) mentioned(arg, out);
    for (raptor_sequence* seq : {e->args, e->params}) {
      const int n = seq != nullptr ? raptor_sequence_size(seq) : 0;
      for (int i = 0; i < n; ++i) {
        mentioned(static_cast<rasqal_expression*>(raptor_sequence_get_at(seq, i)), out);
      }
    }
  }

  // Registers `e` for Rasqal to evaluate; returns its number.
  int fallback(rasqal_expression* e, const std::vector<int>& vars) {
    std::vector<std::pair<rasqal_variable*, int>> bindings;
    for (const auto& [v, index] : variables) {
      if (std::find(vars.begin(), vars.end(), index) != vars.end()) bindings.emplace_back(v, index);
    }
    fallbacks.push_back(Fallback{e, std::move(bindings)});
    return static_cast<int>(fallbacks.size()) - 1;
  }

  // Registers `e`, whose value (not its truth) is wanted: BIND, (expr AS ?v), ORDER BY expr.
  int value_of(rasqal_expression* e) {
    std::vector<int> vars;
    mentioned(e, vars);
    return fallback(e, vars);
  }

  // A comparison operand the algebra can compute: a variable or a constant.
  bool operand(rasqal_expression* e, FilterExpr::Operand& out) {
    if (e == nullptr || e->op != RASQAL_EXPR_LITERAL || e->literal == nullptr) return false;
    if (e->literal->type == RASQAL_LITERAL_VARIABLE) {
      out.variable = variable(e->literal->value.variable);
      return true;
    }
    const Term constant = term_of(e->literal);
    if (constant.is_literal()) out.number = parse_xsd_number(constant.value, constant.datatype);
    out.language_tagged = constant.is_literal() && !constant.language.empty();
    return true;
  }

  // A constant simple or xsd:string literal's text, or nullopt.
  std::optional<std::string> constant_string(rasqal_expression* e) {
    if (e == nullptr || e->op != RASQAL_EXPR_LITERAL || e->literal == nullptr) return std::nullopt;
    if (e->literal->type != RASQAL_LITERAL_STRING &&
        e->literal->type != RASQAL_LITERAL_XSD_STRING) {
      return std::nullopt;
    }
    const Term t = term_of(e->literal);
    if (!t.language.empty()) return std::nullopt;
    return t.value;
  }

  // regex(?v, "pattern" [, "flags"]) or regex(str(?v), ...): matched here (ICU, with Unicode
  // case folding for "i"), not by Rasqal, whose "i" folds ASCII only.
  bool regex(rasqal_expression* e, FilterExpr::Regex& out) {
    rasqal_expression* text = e->arg1;
    if (text != nullptr && text->op == RASQAL_EXPR_STR) {
      out.of_str = true;
      text = text->arg1;
    }
    if (!is_variable(text)) return false;
    const std::optional<std::string> pattern = constant_string(e->arg2);
    const std::optional<std::string> flags =
        e->arg3 == nullptr ? std::optional<std::string>("") : constant_string(e->arg3);
    if (!pattern || !flags) return false;
    out.variable = variable(text->literal->value.variable);
    out.pattern = *pattern;
    out.flags = *flags;
    return true;
  }

  std::unique_ptr<FilterExpr> expression(rasqal_expression* e) {
    auto node = std::make_unique<FilterExpr>();
    mentioned(e, node->variables);
    switch (e->op) {
      case RASQAL_EXPR_AND:
      case RASQAL_EXPR_OR:
        node->op = e->op == RASQAL_EXPR_AND ? FilterExpr::Op::kAnd : FilterExpr::Op::kOr;
        node->args.push_back(expression(e->arg1));
        node->args.push_back(expression(e->arg2));
        return node;
      case RASQAL_EXPR_BANG:
        node->op = FilterExpr::Op::kNot;
        node->args.push_back(expression(e->arg1));
        return node;
      case RASQAL_EXPR_BOUND:
        if (is_variable(e->arg1)) {
          node->op = FilterExpr::Op::kBound;
          node->bound_variable = variable(e->arg1->literal->value.variable);
          return node;
        }
        break;
      case RASQAL_EXPR_REGEX:
        if (regex(e, node->regex)) {
          node->op = FilterExpr::Op::kRegex;
          return node;
        }
        break;
      case RASQAL_EXPR_EQ:
      case RASQAL_EXPR_NEQ:
      case RASQAL_EXPR_LT:
      case RASQAL_EXPR_GT:
      case RASQAL_EXPR_LE:
      case RASQAL_EXPR_GE:
        if (operand(e->arg1, node->lhs) && operand(e->arg2, node->rhs)) {
          node->op = FilterExpr::Op::kCompare;
          node->compare = e->op == RASQAL_EXPR_EQ    ? FilterExpr::Compare::kEq
                          : e->op == RASQAL_EXPR_NEQ ? FilterExpr::Compare::kNe
                          : e->op == RASQAL_EXPR_LT  ? FilterExpr::Compare::kLt
                          : e->op == RASQAL_EXPR_GT  ? FilterExpr::Compare::kGt
                          : e->op == RASQAL_EXPR_LE  ? FilterExpr::Compare::kLe
                                                     : FilterExpr::Compare::kGe;
        }
        break;
      default:
        break;
    }
    // Computed by Rasqal: everything else, and comparisons whose operands are not numbers.
    node->fallback = fallback(e, node->variables);
    return node;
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
    }
    return context;
  }

  std::optional<Term> arithmetic(char op, const Term& a, const Term& b) {
    rasqal_expression* e = rasqal_new_2op_expression(
        world, op == '+' ? RASQAL_EXPR_PLUS : RASQAL_EXPR_SLASH,
        rasqal_new_literal_expression(world, new_rasqal_literal(world, a)),
        rasqal_new_literal_expression(world, new_rasqal_literal(world, b)));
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
  };

  QueryTerms& terms;
  rasqal_world* world = nullptr;
  rasqal_query* rasqal = nullptr;
  rasqal_evaluation_context* context = nullptr;
  std::unique_ptr<ExpressionEvaluator> evaluator;
  std::unique_ptr<AggregateLifter> lifter;  // a grouped query's
  std::string text;                         // the query
  std::string error;                        // Rasqal's first error
  Query query;
  std::unordered_map<rasqal_variable*, int> variables;
  std::vector<Fallback> fallbacks;
  std::unordered_map<TermId, rasqal_literal*> literals;
};

RasqalQuery::RasqalQuery(std::string_view text, QueryTerms& terms)
    : impl_(std::make_unique<Impl>(terms)) {
  impl_->parse(text);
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
