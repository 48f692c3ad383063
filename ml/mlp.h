#pragma once
// Multilayer perceptron as Weka's MultilayerPerceptron: sigmoid units, one hidden layer of
// (inputs + classes) / 2 units by default, backpropagation of the squared error with learning
// rate 0.3 and momentum 0.2 for 500 epochs, inputs normalised to [-1, 1], nominal inputs as
// indicators, weights drawn uniformly in [-0.05, 0.05]. Batches of rows go through Eigen matrix
// products; a batch of one is Weka's per-instance update.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "ml/classifier.h"
#include "ml/input_encoding.h"

namespace faultbench::ml {

// Options of the MLP (Weka's defaults -L 0.3 -M 0.2 -N 500 -H a -S 0).
struct MlpOptions {
  std::vector<int> hidden;     // units per hidden layer; empty: one layer of (inputs + classes) / 2
  double learning_rate = 0.3;  // per update, for the summed squared error of a batch's mean
  double momentum = 0.2;
  int epochs = 500;
  int batch_size = 1;      // rows per weight update; 1 is Weka's online backpropagation
  std::uint64_t seed = 0;  // initial weights and the one shuffle of the training rows
};

// The MLP classifier.
class Mlp : public Classifier {
 public:
  explicit Mlp(MlpOptions options = {}) : options_(std::move(options)) {}
  std::string_view algorithm() const override { return "mlp"; }
  // Units per layer, inputs first, outputs (one per class) last.
  std::vector<int> layer_sizes() const;

 protected:
  void do_train(const Dataset& data) override;
  std::vector<double> do_distribution(const std::vector<double>& row) const override;
  void write_model(std::ostream& out) const override;
  void read_model(internal::ModelReader& in) override;

 private:
  // Batch size 1: per-row updates of the transposed weights `wt` and biases `b`.
  void train_online(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                    const Eigen::RowVectorXd& row_weights, std::vector<Eigen::MatrixXd>* wt,
                    std::vector<Eigen::VectorXd>* b) const;

  MlpOptions options_;
  InputEncoder encoder_;
  std::vector<Eigen::MatrixXd> weights_;  // [layer]: inputs x outputs
  std::vector<Eigen::RowVectorXd> biases_;
};

}  // namespace faultbench::ml
