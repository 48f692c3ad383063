#pragma once
// Evaluation as Weka's Evaluation class reports it: the seven figures of the reference
// experiment's Table 2 (correct %, incorrect %, Kappa, MAE, RMSE, RAE %, RRSE %, the relative
// errors against the class-prior predictor with Laplace-corrected priors from the training
// data), the confusion matrix and per-class precision, recall and F-measure. Cross-validation
// folds are Weka's own: java.util.Random(seed) shuffles, then the data are stratified.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ml/classifier.h"
#include "ml/dataset.h"

namespace faultbench::ml {

// One recorded prediction: what ROC and precision-recall curves are drawn from.
struct Prediction {
  std::vector<double> distribution;  // the classifier's class distribution
  std::size_t actual = 0;            // the instance's class
  double weight = 1.0;
};

// Accumulated predictions and the statistics Weka derives from them.
class Evaluation {
 public:
  // An evaluation for a data set with `header`'s class; priors are uniform until set_priors.
  explicit Evaluation(const Dataset& header);

  // Class priors from training data: 1 + the weight of each class (Weka's setPriors).
  void set_priors(const Dataset& train);
  // Records one prediction: the class distribution for an instance of class `actual`.
  void add(const std::vector<double>& predicted, std::size_t actual, double weight = 1.0);
  // Records the model's predictions on every instance of `test` with a class.
  void add_predictions(const Classifier& model, const Dataset& test);

  std::size_t num_classes() const { return num_classes_; }
  // The class values, in the order of the confusion matrix.
  const std::vector<std::string>& class_names() const { return class_names_; }
  double total_weight() const { return with_class_; }
  double correct() const { return correct_; }
  double correct_pct() const;
  double incorrect_pct() const;
  double kappa() const;
  double mean_absolute_error() const;
  double root_mean_squared_error() const;
  double relative_absolute_error_pct() const;
  double root_relative_squared_error_pct() const;
  double incorrect() const { return incorrect_; }
  double unclassified() const { return unclassified_; }
  // The weight of the test instances with no class, left out of every figure.
  double missing_class() const { return missing_class_; }
  // confusion()[actual][predicted], in instance weights.
  const std::vector<std::vector<double>>& confusion() const { return confusion_; }
  // Every prediction recorded, unclassified ones included, in the order they came.
  const std::vector<Prediction>& predictions() const { return predictions_; }
  // Weka 3.6's: 0 when nothing was predicted (precision) or is (recall) of the class.
  // class_statistics.h has Weka 3.8's, undefined then, with the rest of its per-class table.
  double precision(std::size_t cls) const;
  double recall(std::size_t cls) const;
  double f_measure(std::size_t cls) const;

  // Weka's summary block ("Correctly Classified Instances ...") and confusion matrix text.
  std::string summary_text() const;
  std::string confusion_text() const;
  // Per-class precision, recall and F-measure, one line per class value.
  std::string class_details_text() const;

 private:
  std::size_t num_classes_;
  std::vector<std::string> class_names_;
  std::vector<double> priors_;
  double priors_sum_ = 0.0;
  double with_class_ = 0.0;
  double unclassified_ = 0.0;
  double missing_class_ = 0.0;
  double correct_ = 0.0;
  double incorrect_ = 0.0;
  double sum_abs_err_ = 0.0;
  double sum_sqr_err_ = 0.0;
  double sum_prior_abs_err_ = 0.0;
  double sum_prior_sqr_err_ = 0.0;
  std::vector<std::vector<double>> confusion_;
  std::vector<Prediction> predictions_;
};

// Makes a fresh, untrained classifier.
using ClassifierFactory = std::function<std::unique_ptr<Classifier>()>;

// Stratified `folds`-fold cross-validation with Weka's fold assignment for `seed`.
Evaluation cross_validate(const ClassifierFactory& make, const Dataset& data, int folds,
                          std::int64_t seed);

// Weka's percentage split: shuffle with java.util.Random(seed), train on the first `percent` %.
Evaluation percentage_split(const ClassifierFactory& make, const Dataset& data, double percent,
                            std::int64_t seed);

// Train on `train`, test on `test` (the same attributes; nominal values matched by label).
Evaluation train_test(const ClassifierFactory& make, const Dataset& train, const Dataset& test);

// The instances of `data` in Weka's cross-validation order for `seed` (shuffled, stratified),
// so that fold i holds positions [fold_begin(i), fold_begin(i + 1)).
std::vector<std::size_t> weka_cv_order(const Dataset& data, int folds, std::int64_t seed);

// Seconds of wall time to train a fresh classifier on all of `data` (the reference's Table 6).
double build_seconds(const ClassifierFactory& make, const Dataset& data);

}  // namespace faultbench::ml
