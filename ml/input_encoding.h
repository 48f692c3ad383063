#pragma once
// The input side of the numeric learners (SVM, logistic regression, MLP), as Weka's filters
// prepare it: missing values replaced by the training mean or mode (ReplaceMissingValues),
// nominal attributes as 0/1 indicator columns (NominalToBinary: one column for two values,
// one per value otherwise), then each column scaled from training statistics.

#include <Eigen/Core>

#include <ostream>
#include <vector>

#include "ml/dataset.h"

namespace faultbench::ml {

namespace internal {
class ModelReader;  // ml/internal/model_io.h
}  // namespace internal

// How columns are scaled from the training data.
enum class Scaling {
  kUnit,       // (x - min) / (max - min), into [0, 1] (Weka's Normalize; SMO)
  kSymmetric,  // into [-1, 1] (Weka's MultilayerPerceptron)
  kStandard,   // (x - mean) / sd (Weka's Logistic)
};

// Maps rows of a data set to dense, scaled input vectors.
class InputEncoder {
 public:
  // Learns fills, indicator layout and scaling from the training rows with a class.
  void fit(const Dataset& data, Scaling scaling);
  // Number of encoded columns.
  std::size_t width() const { return columns_.size(); }
  // Encodes one row into `out` (width() values).
  void encode(const std::vector<double>& row, double* out) const;
  // Encodes every row with a class: inputs (rows x width), class indexes and weights.
  Eigen::MatrixXd encode_all(const Dataset& data, std::vector<int>* classes,
                             std::vector<double>* weights) const;

  void write(std::ostream& out) const;
  void read(internal::ModelReader& in, const Dataset& header);

 private:
  // One encoded column: attribute `attribute`, or its indicator of `value` (value >= 0).
  struct Column {
    std::size_t attribute = 0;
    double value = -1.0;
    double offset = 0.0;
    double scale = 1.0;
  };
  std::vector<double> fill_;  // per attribute: the training mean (numeric) or mode (nominal)
  std::vector<Column> columns_;
};

}  // namespace faultbench::ml
