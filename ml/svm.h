#pragma once
// Support vector machine through LIBSVM: C-SVC, linear kernel by default (as Weka's SMO),
// inputs normalised to [0, 1], nominal ones as indicators, one-vs-one, with LIBSVM's pairwise
// probability estimates on request (Platt scaling and pairwise coupling); by default the
// distribution is the share of one-vs-one votes, as Weka's SMO without logistic models gives it.
// No LIBSVM type appears here.

#include <cstdint>
#include <memory>

#include "ml/classifier.h"
#include "ml/input_encoding.h"

namespace faultbench::ml {

namespace internal {
struct SvmModelHandle;
}

// Options of the SVM (Weka SMO's defaults where they exist).
struct SvmOptions {
  double c = 1.0;            // soft-margin cost
  double tolerance = 1e-3;   // LIBSVM's stopping tolerance (SMO's -L)
  bool linear = true;        // false: RBF kernel exp(-gamma |x - y|^2)
  double gamma = 0.01;       // RBF kernel width (SMO's RBF default)
  bool probability = false;  // true: LIBSVM's Platt-scaled distributions; false: vote shares (SMO)
  std::uint64_t seed = 1;    // LIBSVM's internal folds for the probability model
};

// The SVM classifier.
class Svm : public Classifier {
 public:
  explicit Svm(SvmOptions options = {});
  ~Svm() override;
  std::string_view algorithm() const override { return "svm"; }

 protected:
  void do_train(const Dataset& data) override;
  std::vector<double> do_distribution(const std::vector<double>& row) const override;
  void write_model(std::ostream& out) const override;
  void read_model(internal::ModelReader& in) override;

 private:
  SvmOptions options_;
  InputEncoder encoder_;
  std::unique_ptr<internal::SvmModelHandle> model_;
  std::size_t single_class_ = 0;  // the class when training saw only one
};

}  // namespace faultbench::ml
