#include "kb/internal/rasqal_aggregates.h"

#include <string>

namespace faultbench::kb::internal {

AggregateLifter::AggregateLifter(rasqal_world* world)
    : world_(world), table_(rasqal_new_variables_table(world)) {}

AggregateLifter::~AggregateLifter() {
  for (rasqal_expression* e : owned_) rasqal_free_expression(e);
  for (const Lifted& l : lifted_) {
    rasqal_free_expression(l.aggregate);
    rasqal_free_variable(l.variable);
  }
  rasqal_free_variables_table(table_);
}

bool AggregateLifter::is_aggregate(const rasqal_expression* e) {
  if (e == nullptr) return false;
  switch (e->op) {
    case RASQAL_EXPR_COUNT:
    case RASQAL_EXPR_SUM:
    case RASQAL_EXPR_AVG:
    case RASQAL_EXPR_MIN:
    case RASQAL_EXPR_MAX:
    case RASQAL_EXPR_SAMPLE:
    case RASQAL_EXPR_GROUP_CONCAT:
      return true;
    default:
      return false;
  }
}

rasqal_expression* AggregateLifter::replace(rasqal_expression* e) {
  // A name no SPARQL variable can have.
  const std::string name = "aggregate " + std::to_string(lifted_.size());
  rasqal_variable* v =
      rasqal_variables_table_add2(table_, RASQAL_VARIABLE_TYPE_NORMAL,
                                  reinterpret_cast<const unsigned char*>(name.c_str()), 0, nullptr);
  lifted_.push_back({e, rasqal_new_variable_from_variable(v)});
  return rasqal_new_literal_expression(world_, rasqal_new_variable_literal(world_, v));
}

rasqal_expression* AggregateLifter::lift(rasqal_expression* e) {
  if (e == nullptr) return nullptr;
  if (is_aggregate(e)) {
    // The caller's tree keeps its reference to `e`; the lifter holds one of its own.
    rasqal_expression* stand_in = replace(rasqal_new_expression_from_expression(e));
    owned_.push_back(stand_in);
    return stand_in;
  }
  for (rasqal_expression** field : {&e->arg1, &e->arg2, &e->arg3, &e->arg4}) {
    if (is_aggregate(*field)) {
      *field = replace(*field);  // the tree now owns the stand-in, the lifter the aggregate
    } else {
      lift(*field);
    }
  }
  if (e->args != nullptr) {
    for (int i = 0; i < raptor_sequence_size(e->args); ++i) {
      auto* arg = static_cast<rasqal_expression*>(raptor_sequence_get_at(e->args, i));
      if (is_aggregate(arg)) {
        // The sequence frees what it replaces: keep a reference to the aggregate first.
        rasqal_expression* kept = rasqal_new_expression_from_expression(arg);
        raptor_sequence_set_at(e->args, i, replace(kept));
      } else {
        lift(arg);
      }
    }
  }
  return e;
}

}  // namespace faultbench::kb::internal
