#pragma once
// Aggregates taken out of Rasqal's expression trees (SELECT, HAVING and ORDER BY of a grouped
// query, SPARQL 1.1 section 18.5): each COUNT, SUM, AVG, MIN, MAX, SAMPLE or GROUP_CONCAT node
// is replaced by a variable of its own, which the evaluator binds per group to the aggregate's
// value; Rasqal then computes the rest of the expression as over any row.

#include <rasqal.h>

#include <vector>

namespace faultbench::kb::internal {

class AggregateLifter {
 public:
  struct Lifted {
    rasqal_expression* aggregate;  // the node taken out (owned by the lifter)
    rasqal_variable* variable;     // what stands in its place
  };

  explicit AggregateLifter(rasqal_world* world);
  ~AggregateLifter();
  AggregateLifter(const AggregateLifter&) = delete;
  AggregateLifter& operator=(const AggregateLifter&) = delete;

  // Replaces each aggregate in `e` (the expression itself when it is one) by a variable, and
  // returns the expression to evaluate in its place: `e` itself, changed, or the variable's
  // own expression (owned by the lifter) when `e` was an aggregate.
  rasqal_expression* lift(rasqal_expression* e);
  // Every aggregate lifted, in order.
  const std::vector<Lifted>& lifted() const { return lifted_; }

  static bool is_aggregate(const rasqal_expression* e);

 private:
  // The stand-in for aggregate `e`, taking `e` over.
  rasqal_expression* replace(rasqal_expression* e);

  rasqal_world* world_;
  rasqal_variables_table* table_;
  std::vector<Lifted> lifted_;
  std::vector<rasqal_expression*> owned_;  // stand-ins that replaced a whole expression
};

}  // namespace faultbench::kb::internal
