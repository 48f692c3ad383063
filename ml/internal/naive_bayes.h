#pragma once
// Naive Bayes as Weka's NaiveBayes: a Gaussian per numeric attribute and class, its values
// rounded to the attribute's precision (the mean gap between distinct training values) and its
// probability the mass of one precision interval; Laplace-corrected counts for nominal
// attributes and for the class prior.

#include <vector>

#include "ml/classifier.h"

namespace faultbench::ml::internal {

// Weka's NormalEstimator: a normal density estimated from values rounded to `precision`.
struct NormalEstimator {
  explicit NormalEstimator(double precision = 0.01);
  // Adds a (rounded) value with a weight.
  void add(double value, double weight);
  // The probability of the precision interval around `value`.
  double probability(double value) const;

  double precision;
  double sum_of_weights = 0.0;
  double sum_of_values = 0.0;
  double sum_of_squares = 0.0;
  double mean = 0.0;
  double stddev;  // never below precision / 6
};

// The Naive Bayes classifier.
class NaiveBayes : public Classifier {
 public:
  std::string_view algorithm() const override { return "nb"; }

  // The Gaussian of a numeric attribute for a class (for inspection and tests).
  const NormalEstimator& normal(std::size_t attribute, std::size_t cls) const {
    return normals_[attribute][cls];
  }

 protected:
  void do_train(const Dataset& data) override;
  std::vector<double> do_distribution(const std::vector<double>& row) const override;
  void write_model(std::ostream& out) const override;
  void read_model(internal::ModelReader& in) override;

 private:
  std::vector<double> class_counts_;                      // Laplace: 1 + weight per class
  std::vector<std::vector<NormalEstimator>> normals_;     // [attribute][class], numeric ones
  std::vector<std::vector<std::vector<double>>> counts_;  // [attribute][class][value], nominal
};

// The standard normal cumulative distribution as Weka's Statistics.normalProbability.
double normal_probability(double z);

}  // namespace faultbench::ml::internal
