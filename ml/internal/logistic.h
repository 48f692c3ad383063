#pragma once
// Multinomial logistic regression with a ridge, as Weka's Logistic (le Cessie and van
// Houwelingen): inputs standardised, nominal ones as indicators, missing values filled, the last
// class the reference, the penalty ridge * |w|^2 on the standardised weights. Fitted from Weka's
// start by Weka's quasi-Newton search (ml/internal/quasi_newton.h), on Eigen (docs/ml.md says
// why not LIBLINEAR).

#include <Eigen/Core>

#include "ml/classifier.h"
#include "ml/input_encoding.h"

namespace faultbench::ml::internal {

// Options of the logistic regression (Weka's defaults).
struct LogisticOptions {
  double ridge = 1e-8;  // penalty on the squared standardised weights (not the intercepts)
  // Weka's -M: the quasi-Newton steps at most; -1 searches until converged.
  int max_iterations = -1;
};

// The logistic regression classifier.
class Logistic : public Classifier {
 public:
  explicit Logistic(LogisticOptions options = {}) : options_(options) {}
  std::string_view algorithm() const override { return "logistic"; }
  // The weights, (inputs + 1) x (classes - 1): row 0 the intercepts, in standardised units.
  const Eigen::MatrixXd& coefficients() const { return beta_; }

 protected:
  void do_train(const Dataset& data) override;
  std::vector<double> do_distribution(const std::vector<double>& row) const override;
  void write_model(std::ostream& out) const override;
  void read_model(internal::ModelReader& in) override;

 private:
  LogisticOptions options_;
  InputEncoder encoder_;
  Eigen::MatrixXd beta_;
};

}  // namespace faultbench::ml::internal
