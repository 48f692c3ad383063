#pragma once
// One interface for every classifier of the learning tier: train on a data set, predict a class
// distribution for an instance, save a trained model to a file and load it back.

#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ml/dataset.h"

namespace faultbench::ml {

namespace internal {
class ModelReader;
}

// A trainable classifier for a nominal class. Training is seeded and deterministic.
class Classifier {
 public:
  virtual ~Classifier();

  // The command-line name: "j48", "nb", "mlp", "svm" or "logistic".
  virtual std::string_view algorithm() const = 0;

  // Trains on `data` (its class attribute). Throws base::InputError when the data set cannot be
  // learnt from (string attributes, a numeric class).
  void train(const Dataset& data);

  // The predicted probability of each class value for a row laid out as the training header.
  std::vector<double> distribution(const std::vector<double>& row) const;

  // The index of the most probable class of a row (the first of equals), as Weka predicts.
  std::size_t predict(const std::vector<double>& row) const;

  // Writes the trained model (header and parameters) as text. Throws base::InputError when the
  // file cannot be written.
  void save(const std::string& path) const;

  // The attributes the model was trained on (no rows).
  const Dataset& header() const { return header_; }
  bool trained() const { return trained_; }

 protected:
  virtual void do_train(const Dataset& data) = 0;
  virtual std::vector<double> do_distribution(const std::vector<double>& row) const = 0;
  // The model's parameters, one `key values...` line each, after the header.
  virtual void write_model(std::ostream& out) const = 0;
  virtual void read_model(internal::ModelReader& in) = 0;

 private:
  friend std::unique_ptr<Classifier> load_classifier(const std::string& path);
  Dataset header_;
  bool trained_ = false;
};

// The algorithm names make_classifier accepts, in the order Table 2 lists them.
std::vector<std::string> algorithm_names();

// A classifier with default (Weka's) options by name. Throws base::InputError for an unknown
// name.
std::unique_ptr<Classifier> make_classifier(std::string_view algorithm);

// Loads a model written by Classifier::save. Throws base::InputError naming the file and line
// when it is not one.
std::unique_ptr<Classifier> load_classifier(const std::string& path);

}  // namespace faultbench::ml
