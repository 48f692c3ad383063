// The SPARQL 1.1 query grammar: the W3C's productions of SPARQL 1.1 Query Language, section
// 19.8, [1]-[138], rewritten for Bison's LALR(1) (repetition as left recursion, optional parts
// as alternatives); the W3C numbers are given beside each rule. Updates ([3], [29]-[52]) are
// not a query and are left out. Two liberties: [83] reads ObjectListPath after ';' as well as
// before it (the erratum to the 2013 text), and the built-ins of [121] that share a shape of
// arguments share one token (the lexer's leaf names the built-in), so that the rules stay few
// without accepting anything more.
//
// Each rule builds its node of the syntax tree (sparql_syntax.h); semantic values are node ids.

%require "3.8"
%language "c++"
%skeleton "lalr1.cc"
%define api.namespace {faultbench::kb::internal::sparql_grammar}
%define api.parser.class {Parser}
%define api.value.type {int}
%define api.location.type {faultbench::kb::internal::SyntaxPosition}
%define api.token.prefix {TOK_}
%define parse.error detailed
%locations
%expect 0
%param {SparqlLexer& lexer}
%parse-param {SyntaxTree& tree}

%code requires {
#include "kb/internal/sparql_syntax.h"
namespace faultbench::kb::internal { class SparqlLexer; }
// A node's position is where its first symbol starts (an empty rule: where the last one did).
#define YYLLOC_DEFAULT(Current, Rhs, N) ((Current) = (N) ? YYRHSLOC(Rhs, 1) : YYRHSLOC(Rhs, 0))
}

%code {
#include "kb/internal/sparql_lexer.h"
#include "kb/internal/sparql_parse_actions.h"

namespace faultbench::kb::internal::sparql_grammar {
int yylex(Parser::value_type* value, Parser::location_type* where, SparqlLexer& lexer);
}  // namespace faultbench::kb::internal::sparql_grammar

using faultbench::kb::internal::Syntax;
}

%initial-action { @$ = faultbench::kb::internal::SyntaxPosition{1, 1}; }

%token END 0 "end of query"
%token BASE "BASE" PREFIX "PREFIX" SELECT "SELECT" DISTINCT "DISTINCT" REDUCED "REDUCED"
%token AS "AS" CONSTRUCT "CONSTRUCT" WHERE "WHERE" DESCRIBE "DESCRIBE" ASK "ASK"
%token FROM "FROM" NAMED "NAMED" GROUP "GROUP" BY "BY" HAVING "HAVING" ORDER "ORDER"
%token ASC "ASC" DESC "DESC" LIMIT "LIMIT" OFFSET "OFFSET" VALUES "VALUES"
%token OPTIONAL "OPTIONAL" GRAPH "GRAPH" SERVICE "SERVICE" SILENT "SILENT" BIND "BIND"
%token UNDEF "UNDEF" MINUS "MINUS" UNION "UNION" FILTER "FILTER" IN "IN" NOT "NOT"
%token EXISTS "EXISTS" SEPARATOR "SEPARATOR" A "a" TRUE "true" FALSE "false"
%token COUNT "COUNT" GROUP_CONCAT "GROUP_CONCAT" AGGREGATE "SUM, MIN, MAX, AVG or SAMPLE"
%token BOUND "BOUND" BNODE "BNODE" IF "IF" REPLACE "REPLACE"
%token BUILTIN_NIL "RAND, NOW, UUID or STRUUID" BUILTIN_1 "a built-in of one argument"
%token BUILTIN_2 "a built-in of two arguments" BUILTIN_2_3 "REGEX or SUBSTR"
%token BUILTIN_LIST "CONCAT or COALESCE"
%token IRIREF "IRI" PNAME_NS "prefix" PNAME_LN "prefixed name" BLANK_NODE_LABEL "blank node"
%token VAR "variable" LANGTAG "language tag" INTEGER "integer" UNSIGNED_NUMBER "number"
%token POSITIVE_NUMBER "signed number" NEGATIVE_NUMBER "negative number" STRING "string"
%token NIL "()" ANON "[]" OR "||" AND "&&" NE "!=" LE "<=" GE ">=" DTYPE "^^"

%%

// [1], [2]
query_unit
  : prologue query_form values_clause_opt
      { tree.set_root(tree.add(Syntax::kQuery, @1, {$1, $2, $3})); }
  ;

// [4]-[6]
prologue
  : %empty { $$ = tree.add(Syntax::kPrologue, @$); }
  | prologue BASE IRIREF { $$ = tree.append($1, tree.add(Syntax::kBase, @2, {$3})); }
  | prologue PREFIX PNAME_NS IRIREF
      { $$ = tree.append($1, tree.add(Syntax::kPrefix, @2, {$3, $4})); }
  ;

query_form : select_query | construct_query | describe_query | ask_query ;

// [7]
select_query
  : select_clause dataset_clauses where_clause solution_modifier
      { $$ = tree.add(Syntax::kSelectQuery, @1, {$1, $2, $3, $4}); }
  ;

// [8]
sub_select
  : select_clause where_clause solution_modifier values_clause_opt
      { $$ = tree.add(Syntax::kSubSelect, @1, {$1, $2, $3, $4}); }
  ;

// [9]
select_clause
  : SELECT select_modifier '*'
      { $$ = tree.add(Syntax::kSelectClause, @1, {tree.leaf(Syntax::kName, @3, "*")},
                      select_modifier_text($2)); }
  | SELECT select_modifier select_items
      { $$ = $3; tree.node($$).where = @1; tree.node($$).text = select_modifier_text($2); }
  ;

select_modifier : %empty { $$ = 0; } | DISTINCT { $$ = 1; } | REDUCED { $$ = 2; } ;

select_items
  : select_item { $$ = tree.add(Syntax::kSelectClause, @1, {$1}); }
  | select_items select_item { $$ = tree.append($1, $2); }
  ;

select_item
  : var
  | '(' expression AS var ')' { $$ = tree.add(Syntax::kSelectAs, @1, {$2, $4}); }
  ;

// [10]; the short form's triples are both its pattern and its template.
construct_query
  : CONSTRUCT construct_template dataset_clauses where_clause solution_modifier
      { $$ = tree.add(Syntax::kConstructQuery, @1, {$2, $3, $4, $5}); }
  | CONSTRUCT dataset_clauses WHERE '{' triples_template_opt '}' solution_modifier
      { const int group = tree.add(Syntax::kGroup, @4);
        if (!tree.node($5).children.empty()) tree.append(group, $5);
        $$ = tree.add(Syntax::kConstructQuery, @1,
                      {tree.add(Syntax::kNone, @1), $2, tree.add(Syntax::kWhere, @3, {group}),
                       $7}); }
  ;

// [11]
describe_query
  : DESCRIBE describe_targets dataset_clauses where_clause_opt solution_modifier
      { $$ = tree.add(Syntax::kDescribeQuery, @1, {$2, $3, $4, $5}); }
  ;

describe_targets
  : '*' { $$ = tree.add(Syntax::kDescribeTargets, @1, {tree.leaf(Syntax::kName, @1, "*")}); }
  | describe_list
  ;

describe_list
  : var_or_iri { $$ = tree.add(Syntax::kDescribeTargets, @1, {$1}); }
  | describe_list var_or_iri { $$ = tree.append($1, $2); }
  ;

// [12]
ask_query
  : ASK dataset_clauses where_clause solution_modifier
      { $$ = tree.add(Syntax::kAskQuery, @1, {$2, $3, $4}); }
  ;

// [13]-[16]
dataset_clauses
  : %empty { $$ = tree.add(Syntax::kDatasets, @$); }
  | dataset_clauses FROM iri { $$ = tree.append($1, tree.add(Syntax::kFrom, @2, {$3})); }
  | dataset_clauses FROM NAMED iri
      { $$ = tree.append($1, tree.add(Syntax::kFromNamed, @2, {$4})); }
  ;

// [17]
where_clause
  : WHERE group_graph_pattern { $$ = tree.add(Syntax::kWhere, @1, {$2}); }
  | group_graph_pattern { $$ = tree.add(Syntax::kWhere, @1, {$1}); }
  ;

where_clause_opt : %empty { $$ = tree.add(Syntax::kNone, @$); } | where_clause ;

// [18], [25]-[27]: the modifier's five parts, each a node or None.
solution_modifier
  : group_clause_opt having_clause_opt order_clause_opt limit_offset_clauses
      { $$ = $4; auto& parts = tree.node($$).children;
        parts[0] = $1; parts[1] = $2; parts[2] = $3; }
  ;

limit_offset_clauses
  : %empty { $$ = solution_modifier_node(tree, @$, -1, -1); }
  | limit_clause { $$ = solution_modifier_node(tree, @1, $1, -1); }
  | offset_clause { $$ = solution_modifier_node(tree, @1, -1, $1); }
  | limit_clause offset_clause { $$ = solution_modifier_node(tree, @1, $1, $2); }
  | offset_clause limit_clause { $$ = solution_modifier_node(tree, @1, $2, $1); }
  ;

limit_clause : LIMIT INTEGER { $$ = tree.leaf(Syntax::kLimit, @1, tree.node($2).text); } ;
offset_clause : OFFSET INTEGER { $$ = tree.leaf(Syntax::kOffset, @1, tree.node($2).text); } ;

// [19], [20]
group_clause_opt
  : %empty { $$ = tree.add(Syntax::kNone, @$); }
  | group_clause
  ;

group_clause
  : GROUP BY group_condition { $$ = tree.add(Syntax::kGroupBy, @1, {$3}); }
  | group_clause group_condition { $$ = tree.append($1, $2); }
  ;

group_condition
  : builtin_call
  | function_call
  | '(' expression ')' { $$ = tree.add(Syntax::kGroupAs, @1, {$2, tree.add(Syntax::kNone, @3)}); }
  | '(' expression AS var ')' { $$ = tree.add(Syntax::kGroupAs, @1, {$2, $4}); }
  | var
  ;

// [21], [22]
having_clause_opt
  : %empty { $$ = tree.add(Syntax::kNone, @$); }
  | having_clause
  ;

having_clause
  : HAVING constraint { $$ = tree.add(Syntax::kHaving, @1, {$2}); }
  | having_clause constraint { $$ = tree.append($1, $2); }
  ;

// [23], [24]
order_clause_opt
  : %empty { $$ = tree.add(Syntax::kNone, @$); }
  | order_clause
  ;

order_clause
  : ORDER BY order_condition { $$ = tree.add(Syntax::kOrderBy, @1, {$3}); }
  | order_clause order_condition { $$ = tree.append($1, $2); }
  ;

order_condition
  : ASC bracketted_expression { $$ = tree.add(Syntax::kOrderCondition, @1, {$2}, "ASC"); }
  | DESC bracketted_expression { $$ = tree.add(Syntax::kOrderCondition, @1, {$2}, "DESC"); }
  | constraint { $$ = tree.add(Syntax::kOrderCondition, @1, {$1}, "ASC"); }
  | var { $$ = tree.add(Syntax::kOrderCondition, @1, {$1}, "ASC"); }
  ;

// [28], [61]-[65]
values_clause_opt
  : %empty { $$ = tree.add(Syntax::kNone, @$); }
  | VALUES data_block { $$ = $2; }
  ;

data_block
  : var '{' data_block_values '}' { $$ = one_variable_values(tree, @1, $1, $3); }
  | NIL '{' data_rows '}' { $$ = values_node(tree, @1, tree.add(Syntax::kDataVars, @1), $3); }
  | '(' data_vars ')' '{' data_rows '}' { $$ = values_node(tree, @1, $2, $5); }
  ;

data_vars
  : %empty { $$ = tree.add(Syntax::kDataVars, @$); }
  | data_vars var { $$ = tree.append($1, $2); }
  ;

data_rows
  : %empty { $$ = tree.add(Syntax::kValues, @$); }
  | data_rows '(' data_block_values ')' { tree.node($3).where = @2; $$ = tree.append($1, $3); }
  | data_rows NIL { $$ = tree.append($1, tree.add(Syntax::kDataRow, @2)); }
  ;

data_block_values
  : %empty { $$ = tree.add(Syntax::kDataRow, @$); }
  | data_block_values data_block_value { $$ = tree.append($1, $2); }
  ;

data_block_value
  : iri | rdf_literal | numeric_literal | boolean_literal
  | UNDEF { $$ = tree.add(Syntax::kUndef, @1); }
  ;

// [52] TriplesTemplate, [73]-[74] ConstructTemplate and ConstructTriples (one shape).
construct_template
  : '{' triples_template_opt '}'
      { $$ = tree.add(Syntax::kConstructTemplate, @1, tree.node($2).children); }
  ;

triples_template_opt
  : %empty { $$ = tree.add(Syntax::kTriplesBlock, @$); }
  | triples_template
  | triples_template '.'
  ;

triples_template
  : triples_same_subject { $$ = tree.add(Syntax::kTriplesBlock, @1, {$1}); }
  | triples_template '.' triples_same_subject { $$ = tree.append($1, $3); }
  ;

// [53], [54]
group_graph_pattern
  : '{' sub_select '}' { $$ = tree.add(Syntax::kGroup, @1, {$2}); }
  | '{' group_graph_pattern_sub '}' { $$ = $2; tree.node($$).where = @1; }
  ;

group_graph_pattern_sub
  : triples_block_opt
      { $$ = tree.add(Syntax::kGroup, @1); if ($1 >= 0) tree.append($$, $1); }
  | group_graph_pattern_sub graph_pattern_not_triples dot_opt triples_block_opt
      { $$ = tree.append($1, $2); if ($4 >= 0) tree.append($$, $4); }
  ;

dot_opt : %empty | '.' ;

// [55]
triples_block_opt
  : %empty { $$ = -1; }
  | triples_path_list
  | triples_path_list '.'
  ;

triples_path_list
  : triples_same_subject_path { $$ = tree.add(Syntax::kTriplesBlock, @1, {$1}); }
  | triples_path_list '.' triples_same_subject_path { $$ = tree.append($1, $3); }
  ;

// [56]-[60], [66]-[68]
graph_pattern_not_triples
  : group_or_union_graph_pattern
  | OPTIONAL group_graph_pattern { $$ = tree.add(Syntax::kOptional, @1, {$2}); }
  | MINUS group_graph_pattern { $$ = tree.add(Syntax::kMinus, @1, {$2}); }
  | GRAPH var_or_iri group_graph_pattern { $$ = tree.add(Syntax::kGraph, @1, {$2, $3}); }
  | SERVICE var_or_iri group_graph_pattern { $$ = tree.add(Syntax::kService, @1, {$2, $3}); }
  | SERVICE SILENT var_or_iri group_graph_pattern
      { $$ = tree.add(Syntax::kService, @1, {$3, $4}, "SILENT"); }
  | FILTER constraint { $$ = tree.add(Syntax::kFilter, @1, {$2}); }
  | BIND '(' expression AS var ')' { $$ = tree.add(Syntax::kBind, @1, {$3, $5}); }
  | VALUES data_block { $$ = $2; }
  ;

group_or_union_graph_pattern
  : group_graph_pattern
  | union_list
  ;

union_list
  : group_graph_pattern UNION group_graph_pattern
      { $$ = tree.add(Syntax::kUnion, @1, {$1, $3}); }
  | union_list UNION group_graph_pattern { $$ = tree.append($1, $3); }
  ;

// [69]-[72]
constraint : bracketted_expression | builtin_call | function_call ;

function_call
  : iri arg_list { $$ = $2; tree.node($$).children.insert(tree.node($$).children.begin(), $1);
                   tree.node($$).where = @1; }
  ;

arg_list
  : NIL { $$ = tree.add(Syntax::kFunction, @1); }
  | '(' expression_items ')' { $$ = $2; tree.node($$).kind = Syntax::kFunction; }
  | '(' DISTINCT expression_items ')'
      { $$ = $3; tree.node($$).kind = Syntax::kFunction; tree.node($$).text = "DISTINCT"; }
  ;

// The members of an ExpressionList, under a None node that the rule using them unpacks.
expression_list
  : NIL { $$ = tree.add(Syntax::kNone, @1); }
  | '(' expression_items ')' { $$ = $2; }
  ;

expression_items
  : expression { $$ = tree.add(Syntax::kNone, @1, {$1}); }
  | expression_items ',' expression { $$ = tree.append($1, $3); }
  ;

// [75]-[80]: triples without paths (CONSTRUCT templates). A property list is a Triples node
// whose subject the rule above it puts first.
triples_same_subject
  : var_or_term property_list_not_empty { $$ = with_subject(tree, $2, $1); }
  | triples_node property_list_opt { $$ = with_subject(tree, $2, $1); }
  ;

property_list_opt
  : %empty { $$ = tree.add(Syntax::kTriples, @$); }
  | property_list_not_empty
  ;

property_list_not_empty
  : verb object_list { $$ = tree.add(Syntax::kTriples, @1, {with_verb(tree, $2, $1)}); }
  | property_list_not_empty ';'
  | property_list_not_empty ';' verb object_list
      { $$ = tree.append($1, with_verb(tree, $4, $3)); }
  ;

verb : var_or_iri | A ;

object_list
  : graph_node { $$ = tree.add(Syntax::kProperty, @1, {$1}); }
  | object_list ',' graph_node { $$ = tree.append($1, $3); }
  ;

// [81]-[87]: triples with paths (WHERE).
triples_same_subject_path
  : var_or_term property_list_path_not_empty { $$ = with_subject(tree, $2, $1); }
  | triples_node_path property_list_path_opt { $$ = with_subject(tree, $2, $1); }
  ;

property_list_path_opt
  : %empty { $$ = tree.add(Syntax::kTriples, @$); }
  | property_list_path_not_empty
  ;

property_list_path_not_empty
  : verb_path_or_simple object_list_path
      { $$ = tree.add(Syntax::kTriples, @1, {with_verb(tree, $2, $1)}); }
  | property_list_path_not_empty ';'
  | property_list_path_not_empty ';' verb_path_or_simple object_list_path
      { $$ = tree.append($1, with_verb(tree, $4, $3)); }
  ;

verb_path_or_simple : path | var ;

object_list_path
  : graph_node_path { $$ = tree.add(Syntax::kProperty, @1, {$1}); }
  | object_list_path ',' graph_node_path { $$ = tree.append($1, $3); }
  ;

// [88]-[96]
path : path_sequence | path_alternatives ;

path_alternatives
  : path_sequence '|' path_sequence { $$ = tree.add(Syntax::kPathAlternative, @1, {$1, $3}); }
  | path_alternatives '|' path_sequence { $$ = tree.append($1, $3); }
  ;

path_sequence : path_elt_or_inverse | path_steps ;

path_steps
  : path_elt_or_inverse '/' path_elt_or_inverse
      { $$ = tree.add(Syntax::kPathSequence, @1, {$1, $3}); }
  | path_steps '/' path_elt_or_inverse { $$ = tree.append($1, $3); }
  ;

path_elt_or_inverse
  : path_elt
  | '^' path_elt { $$ = tree.add(Syntax::kPathInverse, @1, {$2}); }
  ;

path_elt
  : path_primary
  | path_primary '?' { $$ = tree.add(Syntax::kPathMod, @1, {$1}, "?"); }
  | path_primary '*' { $$ = tree.add(Syntax::kPathMod, @1, {$1}, "*"); }
  | path_primary '+' { $$ = tree.add(Syntax::kPathMod, @1, {$1}, "+"); }
  ;

path_primary
  : iri
  | A
  | '!' path_negated_property_set { $$ = $2; tree.node($$).where = @1; }
  | '(' path ')' { $$ = $2; }
  ;

path_negated_property_set
  : path_one_in_property_set { $$ = tree.add(Syntax::kPathNegated, @1, {$1}); }
  | NIL { $$ = tree.add(Syntax::kPathNegated, @1); }
  | '(' path_one_list ')' { $$ = $2; }
  ;

path_one_list
  : path_one_in_property_set { $$ = tree.add(Syntax::kPathNegated, @1, {$1}); }
  | path_one_list '|' path_one_in_property_set { $$ = tree.append($1, $3); }
  ;

path_one_in_property_set
  : iri
  | A
  | '^' iri { $$ = tree.add(Syntax::kPathInverse, @1, {$2}); }
  | '^' A { $$ = tree.add(Syntax::kPathInverse, @1, {$2}); }
  ;

// [98]-[105]
triples_node
  : '(' graph_nodes ')' { $$ = $2; tree.node($$).where = @1; }
  | '[' property_list_not_empty ']'
      { $$ = $2; tree.node($$).kind = Syntax::kBlankNodeList; tree.node($$).where = @1; }
  ;

graph_nodes
  : graph_node { $$ = tree.add(Syntax::kCollection, @1, {$1}); }
  | graph_nodes graph_node { $$ = tree.append($1, $2); }
  ;

graph_node : var_or_term | triples_node ;

triples_node_path
  : '(' graph_node_paths ')' { $$ = $2; tree.node($$).where = @1; }
  | '[' property_list_path_not_empty ']'
      { $$ = $2; tree.node($$).kind = Syntax::kBlankNodeList; tree.node($$).where = @1; }
  ;

graph_node_paths
  : graph_node_path { $$ = tree.add(Syntax::kCollection, @1, {$1}); }
  | graph_node_paths graph_node_path { $$ = tree.append($1, $2); }
  ;

graph_node_path : var_or_term | triples_node_path ;

// [106]-[109]
var_or_term : var | graph_term ;
var_or_iri : var | iri ;
var : VAR ;

graph_term : iri | rdf_literal | numeric_literal | boolean_literal | blank_node | NIL ;

// [110]-[120]
expression : conditional_or_expression ;

conditional_or_expression
  : conditional_and_expression
  | conditional_or_expression OR conditional_and_expression
      { $$ = tree.add(Syntax::kOr, @1, {$1, $3}); }
  ;

conditional_and_expression
  : relational_expression
  | conditional_and_expression AND relational_expression
      { $$ = tree.add(Syntax::kAnd, @1, {$1, $3}); }
  ;

relational_expression
  : additive_expression
  | additive_expression '=' additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, "="); }
  | additive_expression NE additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, "!="); }
  | additive_expression '<' additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, "<"); }
  | additive_expression '>' additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, ">"); }
  | additive_expression LE additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, "<="); }
  | additive_expression GE additive_expression
      { $$ = tree.add(Syntax::kCompare, @1, {$1, $3}, ">="); }
  | additive_expression IN expression_list { $$ = in_node(tree, @1, $1, $3, "IN"); }
  | additive_expression NOT IN expression_list { $$ = in_node(tree, @1, $1, $4, "NOT IN"); }
  ;

// [116]: "?a -1" is ?a plus the literal -1 (times what follows it).
additive_expression
  : multiplicative_expression
  | additive_expression '+' multiplicative_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "+"); }
  | additive_expression '-' multiplicative_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "-"); }
  | additive_expression signed_product
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $2}, "+"); }
  ;

signed_product
  : POSITIVE_NUMBER
  | NEGATIVE_NUMBER
  | signed_product '*' unary_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "*"); }
  | signed_product '/' unary_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "/"); }
  ;

multiplicative_expression
  : unary_expression
  | multiplicative_expression '*' unary_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "*"); }
  | multiplicative_expression '/' unary_expression
      { $$ = tree.add(Syntax::kArithmetic, @1, {$1, $3}, "/"); }
  ;

unary_expression
  : '!' primary_expression { $$ = tree.add(Syntax::kUnary, @1, {$2}, "!"); }
  | '+' primary_expression { $$ = tree.add(Syntax::kUnary, @1, {$2}, "+"); }
  | '-' primary_expression { $$ = tree.add(Syntax::kUnary, @1, {$2}, "-"); }
  | primary_expression
  ;

primary_expression
  : bracketted_expression
  | builtin_call
  | iri_or_function
  | rdf_literal
  | numeric_literal
  | boolean_literal
  | var
  ;

bracketted_expression : '(' expression ')' { $$ = $2; } ;

// [128]
iri_or_function : iri | function_call ;

// [121]-[127]
builtin_call
  : aggregate
  | BUILTIN_1 '(' expression ')' { $$ = call(tree, $1, {$3}); }
  | BUILTIN_2 '(' expression ',' expression ')' { $$ = call(tree, $1, {$3, $5}); }
  | BUILTIN_2_3 '(' expression ',' expression ')' { $$ = call(tree, $1, {$3, $5}); }
  | BUILTIN_2_3 '(' expression ',' expression ',' expression ')'
      { $$ = call(tree, $1, {$3, $5, $7}); }
  | REPLACE '(' expression ',' expression ',' expression ')'
      { $$ = call(tree, $1, {$3, $5, $7}); }
  | REPLACE '(' expression ',' expression ',' expression ',' expression ')'
      { $$ = call(tree, $1, {$3, $5, $7, $9}); }
  | IF '(' expression ',' expression ',' expression ')' { $$ = call(tree, $1, {$3, $5, $7}); }
  | BOUND '(' var ')' { $$ = call(tree, $1, {$3}); }
  | BNODE '(' expression ')' { $$ = call(tree, $1, {$3}); }
  | BNODE NIL { $$ = call(tree, $1, {}); }
  | BUILTIN_NIL NIL { $$ = call(tree, $1, {}); }
  | BUILTIN_LIST expression_list { $$ = call(tree, $1, tree.node($2).children); }
  | EXISTS group_graph_pattern { $$ = tree.add(Syntax::kExists, @1, {$2}, "EXISTS"); }
  | NOT EXISTS group_graph_pattern { $$ = tree.add(Syntax::kExists, @1, {$3}, "NOT EXISTS"); }
  ;

aggregate
  : COUNT '(' distinct_opt '*' ')'
      { $$ = aggregate_node(tree, @1, "COUNT", $3, tree.leaf(Syntax::kName, @4, "*")); }
  | COUNT '(' distinct_opt expression ')' { $$ = aggregate_node(tree, @1, "COUNT", $3, $4); }
  | AGGREGATE '(' distinct_opt expression ')'
      { $$ = aggregate_node(tree, @1, tree.node($1).text, $3, $4); }
  | GROUP_CONCAT '(' distinct_opt expression ')'
      { $$ = aggregate_node(tree, @1, "GROUP_CONCAT", $3, $4); }
  | GROUP_CONCAT '(' distinct_opt expression ';' SEPARATOR '=' STRING ')'
      { $$ = tree.append(aggregate_node(tree, @1, "GROUP_CONCAT", $3, $4), $8); }
  ;

distinct_opt
  : %empty { $$ = tree.add(Syntax::kNone, @$); }
  | DISTINCT { $$ = tree.leaf(Syntax::kName, @1, "DISTINCT"); }
  ;

// [129]-[138]
rdf_literal
  : STRING { $$ = tree.add(Syntax::kLiteral, @1, {$1}); }
  | STRING LANGTAG { $$ = tree.add(Syntax::kLiteral, @1, {$1, $2}); }
  | STRING DTYPE iri { $$ = tree.add(Syntax::kLiteral, @1, {$1, $3}); }
  ;

numeric_literal : INTEGER | UNSIGNED_NUMBER | POSITIVE_NUMBER | NEGATIVE_NUMBER ;
boolean_literal : TRUE | FALSE ;
iri : IRIREF | PNAME_LN | PNAME_NS ;
blank_node : BLANK_NODE_LABEL | ANON ;

%%

namespace faultbench::kb::internal::sparql_grammar {

void Parser::error(const location_type& where, const std::string& message) {
  throw_syntax_error(where, message);
}

}  // namespace faultbench::kb::internal::sparql_grammar
