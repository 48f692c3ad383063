#pragma once
// J48: Weka's C4.5 (release 8) decision tree. Prints the pruned tree in Weka's text layout and
// exposes it as data (each leaf's path of conditions, class and counts) for rule generation.

#include <memory>
#include <string>
#include <vector>

#include "ml/classifier.h"

namespace faultbench::ml {

namespace internal {
struct C45Node;
}

// J48's options, Weka's defaults (-C 0.25 -M 2).
struct J48Options {
  double confidence = 0.25;  // pruning confidence, in (0, 0.5]
  double min_num_obj = 2.0;  // minimum (weighted) instances in at least two branches of a split
  bool prune = true;
  bool subtree_raising = true;
};

// One test on a path from the root: `attribute <= threshold`, `> threshold` or `= value`.
struct TreeCondition {
  enum class Op { kLessOrEqual, kGreater, kEquals };
  std::size_t attribute = 0;
  std::string attribute_name;
  Op op = Op::kLessOrEqual;
  double threshold = 0.0;  // numeric tests
  std::size_t value = 0;   // nominal tests: the value's index
  std::string value_name;  // nominal tests: the value's label
  // The test as Weka prints it ("Ba <= 0.27", "outlook = sunny").
  std::string text() const;
};

// A leaf: the conditions that lead to it, its class and Weka's (weight/errors) counts.
struct TreeLeaf {
  std::vector<TreeCondition> conditions;
  std::size_t class_index = 0;
  std::string class_name;
  double weight = 0.0;  // training weight that reaches the leaf
  double errors = 0.0;  // of it, the weight not of the leaf's class
};

// The C4.5 decision tree classifier.
class J48 : public Classifier {
 public:
  explicit J48(J48Options options = {});
  ~J48() override;

  std::string_view algorithm() const override { return "j48"; }
  const J48Options& options() const { return options_; }

  // The tree as Weka's J48 prints it, from "J48 pruned tree" to "Size of the tree".
  std::string to_string() const;
  std::size_t num_leaves() const;
  // Nodes and leaves, Weka's "Size of the tree".
  std::size_t tree_size() const;
  // The leaves in printing order, each with its path of conditions.
  std::vector<TreeLeaf> leaves() const;

 protected:
  void do_train(const Dataset& data) override;
  std::vector<double> do_distribution(const std::vector<double>& row) const override;
  void write_model(std::ostream& out) const override;
  void read_model(internal::ModelReader& in) override;

 private:
  J48Options options_;
  std::unique_ptr<internal::C45Node> root_;
};

// Weka's Utils.doubleToString(value, decimals): rounded, without trailing zeros.
std::string weka_decimal(double value, int decimals);

}  // namespace faultbench::ml
