#pragma once
// C4.5 release 8 as Weka's J48 builds it: gain ratio with the average-gain condition, binary
// numeric splits at an actual data value, multi-way nominal splits, missing values as fractional
// instances, pessimistic pruning with subtree raising. The structures follow Weka's
// (Distribution, C45Split, C45PruneableClassifierTree) so that the trees are the same.

#include <memory>
#include <vector>

#include "ml/dataset.h"

namespace faultbench::ml::internal {

// A weighted training instance: its values (owned by the data set) and its (fractional) weight.
struct WeightedRow {
  const double* values = nullptr;
  double weight = 1.0;
};

// Class weights per bag (branch) of a split, with the totals Weka keeps beside them.
struct Distribution {
  Distribution() = default;
  Distribution(std::size_t bags, std::size_t classes);
  // One bag holding every row.
  static Distribution of(const std::vector<WeightedRow>& rows, std::size_t classes,
                         std::size_t class_index);

  std::size_t num_bags() const { return per_bag.size(); }
  void add(std::size_t bag, std::size_t cls, double weight);
  // The class of largest weight (the first of equals, within 1e-6).
  std::size_t max_class() const;
  std::size_t max_class(std::size_t bag) const;
  // The bag of largest weight (the last of equals, as Weka's maxBag).
  std::size_t max_bag() const;
  double num_incorrect() const;
  double num_incorrect(std::size_t bag) const;
  double prob(std::size_t cls) const;
  double prob(std::size_t cls, std::size_t bag) const;

  std::vector<std::vector<double>> per_class_per_bag;  // [bag][class]
  std::vector<double> per_bag;
  std::vector<double> per_class;
  double total = 0.0;
};

// How a node splits its instances: not at all (a leaf), on a numeric attribute at a threshold
// (branch 0: value <= split_point) or on a nominal attribute (one branch per value).
struct SplitModel {
  int attribute = -1;  // -1: no split
  bool numeric = false;
  double split_point = 0.0;
  Distribution distribution;

  std::size_t num_subsets() const { return attribute < 0 ? 1 : distribution.num_bags(); }
  // The branch of a row, or -1 when the split attribute is missing.
  int which_subset(const double* values) const;
};

// A node of the tree.
struct C45Node {
  SplitModel model;
  std::vector<std::unique_ptr<C45Node>> sons;
  bool is_leaf = true;
  bool is_empty = false;
  std::vector<WeightedRow> train;  // kept for subtree raising
};

// J48's options (Weka's defaults).
struct C45Options {
  double confidence = 0.25;
  double min_num_obj = 2.0;
  bool prune = true;
  bool subtree_raising = true;
  bool mdl_correction = true;
};

// Builds the (pruned) tree on `data`, whose rows outlive the call only as far as the returned
// tree does not keep them: the tree's `train` vectors are cleared before returning.
std::unique_ptr<C45Node> build_c45(const Dataset& data, const C45Options& options);

// The class distribution of a row, as Weka's ClassifierTree.distributionForInstance.
std::vector<double> c45_distribution(const C45Node& root, const double* values,
                                     std::size_t num_classes);

// Weka's Stats.addErrs: the extra errors of the upper confidence limit at `cf`.
double add_errs(double n, double e, double cf);

// The standard normal quantile function.
double normal_inverse(double p);

}  // namespace faultbench::ml::internal
