#include "ml/mlp.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>

#include "base/check.h"
#include "base/error.h"
#include "base/random.h"
#include "ml/internal/model_io.h"

namespace faultbench::ml {

namespace {

void sigmoid_in_place(Eigen::MatrixXd* m) { *m = (1.0 + (-m->array()).exp()).inverse().matrix(); }

}  // namespace

void Mlp::train_online(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                       const Eigen::RowVectorXd& row_weights, std::vector<Eigen::MatrixXd>* wt,
                       std::vector<Eigen::VectorXd>* b) const {
  // Weka's per-instance backpropagation as plain loops: for layers this small, the per-call
  // cost of matrix expressions outweighs the arithmetic. Inner loops run down contiguous columns.
  const std::size_t layers = wt->size();
  std::vector<Eigen::VectorXd> a(layers + 1), delta(layers), db(layers);
  std::vector<Eigen::MatrixXd> dwt(layers);
  for (std::size_t l = 0; l < layers; ++l) {
    a[l + 1].resize((*wt)[l].rows());
    delta[l].resize((*wt)[l].rows());
    db[l] = Eigen::VectorXd::Zero((*wt)[l].rows());
    dwt[l] = Eigen::MatrixXd::Zero((*wt)[l].rows(), (*wt)[l].cols());
  }
  const double lr = options_.learning_rate, momentum = options_.momentum;
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    for (Eigen::Index r = 0; r < x.cols(); ++r) {
      a[0] = x.col(r);
      for (std::size_t l = 0; l < layers; ++l) {
        const Eigen::MatrixXd& w = (*wt)[l];
        double* z = a[l + 1].data();
        const double* in = a[l].data();
        for (Eigen::Index j = 0; j < w.rows(); ++j) z[j] = (*b)[l](j);
        for (Eigen::Index i = 0; i < w.cols(); ++i) {
          const double* col = w.data() + i * w.rows();
          const double v = in[i];
          for (Eigen::Index j = 0; j < w.rows(); ++j) z[j] += col[j] * v;
        }
        for (Eigen::Index j = 0; j < w.rows(); ++j) z[j] = 1.0 / (1.0 + std::exp(-z[j]));
      }
      const Eigen::VectorXd& out = a[layers];
      for (Eigen::Index j = 0; j < out.size(); ++j) {
        delta[layers - 1](j) = (t(j, r) - out(j)) * out(j) * (1.0 - out(j)) * row_weights(r);
      }
      for (std::size_t l = layers - 1; l > 0; --l) {
        const Eigen::MatrixXd& w = (*wt)[l];
        for (Eigen::Index i = 0; i < w.cols(); ++i) {
          const double* col = w.data() + i * w.rows();
          double s = 0.0;
          for (Eigen::Index j = 0; j < w.rows(); ++j) s += col[j] * delta[l](j);
          const double h = a[l](i);
          delta[l - 1](i) = s * h * (1.0 - h);
        }
      }
      for (std::size_t l = 0; l < layers; ++l) {
        Eigen::MatrixXd& w = (*wt)[l];
        Eigen::MatrixXd& dw = dwt[l];
        const double* d = delta[l].data();
        for (Eigen::Index i = 0; i < w.cols(); ++i) {
          double* col = w.data() + i * w.rows();
          double* dcol = dw.data() + i * w.rows();
          const double v = lr * a[l](i);
          for (Eigen::Index j = 0; j < w.rows(); ++j) {
            dcol[j] = momentum * dcol[j] + v * d[j];
            col[j] += dcol[j];
          }
        }
        for (Eigen::Index j = 0; j < w.rows(); ++j) {
          db[l](j) = momentum * db[l](j) + lr * d[j];
          (*b)[l](j) += db[l](j);
        }
      }
    }
  }
}

std::vector<int> Mlp::layer_sizes() const {
  std::vector<int> sizes;
  if (weights_.empty()) return sizes;
  sizes.push_back(static_cast<int>(weights_[0].rows()));
  for (const auto& w : weights_) sizes.push_back(static_cast<int>(w.cols()));
  return sizes;
}

void Mlp::do_train(const Dataset& data) {
  if (options_.epochs < 0 || options_.batch_size < 1 || !(options_.learning_rate > 0) ||
      options_.momentum < 0) {
    throw base::InputError(
        "mlp: epochs >= 0, batch size >= 1, learning rate > 0 and momentum "
        ">= 0 are required");
  }
  encoder_.fit(data, Scaling::kSymmetric);
  std::vector<int> y;
  std::vector<double> row_weights;
  const Eigen::MatrixXd x_all = encoder_.encode_all(data, &y, &row_weights);
  const auto classes = static_cast<Eigen::Index>(data.num_classes());
  const auto inputs = static_cast<Eigen::Index>(encoder_.width());
  std::vector<Eigen::Index> sizes = {inputs};
  if (options_.hidden.empty()) {
    sizes.push_back(std::max<Eigen::Index>(1, (inputs + classes) / 2));
  } else {
    for (int h : options_.hidden) {
      if (h < 1) throw base::InputError("mlp: hidden layers need at least one unit");
      sizes.push_back(h);
    }
  }
  sizes.push_back(classes);
  const std::size_t layers = sizes.size() - 1;
  base::Rng weight_rng = base::Rng(options_.seed).child("mlp_weights");
  weights_.clear();
  biases_.clear();
  for (std::size_t l = 0; l < layers; ++l) {
    Eigen::MatrixXd w(sizes[l], sizes[l + 1]);
    Eigen::RowVectorXd b(sizes[l + 1]);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      b(j) = weight_rng.uniform(-0.05, 0.05);
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = weight_rng.uniform(-0.05, 0.05);
    }
    weights_.push_back(std::move(w));
    biases_.push_back(std::move(b));
  }
  const Eigen::Index n = x_all.rows();
  if (n == 0) return;
  // One shuffle of the rows before training, as Weka's randomize.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  base::Rng shuffle_rng = base::Rng(options_.seed).child("mlp_shuffle");
  for (std::size_t i = order.size(); i-- > 1;) {
    std::swap(order[i], order[shuffle_rng.next_u64() % (i + 1)]);
  }
  // Column per row, so that a batch is a contiguous block of columns for the products.
  Eigen::MatrixXd x(inputs, n), t = Eigen::MatrixXd::Zero(classes, n);
  Eigen::RowVectorXd w_rows(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto src = order[static_cast<std::size_t>(r)];
    x.col(r) = x_all.row(src).transpose();
    t(y[static_cast<std::size_t>(src)], r) = 1.0;
    w_rows(r) = row_weights[static_cast<std::size_t>(src)];
  }
  // Per layer, transposed weights (outputs x inputs) for the column layout.
  std::vector<Eigen::MatrixXd> wt(layers), dwt(layers), activations(layers + 1), deltas(layers);
  std::vector<Eigen::VectorXd> b(layers), db(layers);
  for (std::size_t l = 0; l < layers; ++l) {
    wt[l] = weights_[l].transpose();
    b[l] = biases_[l].transpose();
    dwt[l] = Eigen::MatrixXd::Zero(wt[l].rows(), wt[l].cols());
    db[l] = Eigen::VectorXd::Zero(wt[l].rows());
  }
  const Eigen::Index batch = options_.batch_size;
  if (batch == 1) {
    train_online(x, t, w_rows, &wt, &b);
    for (std::size_t l = 0; l < layers; ++l) {
      weights_[l] = wt[l].transpose();
      biases_[l] = b[l].transpose();
    }
    return;
  }
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    for (Eigen::Index start = 0; start < n; start += batch) {
      const Eigen::Index rows = std::min(batch, n - start);
      activations[0] = x.middleCols(start, rows);
      for (std::size_t l = 0; l < layers; ++l) {
        activations[l + 1].noalias() = wt[l] * activations[l];
        activations[l + 1].colwise() += b[l];
        sigmoid_in_place(&activations[l + 1]);
      }
      // Errors of the sigmoid units for the squared error, weighted by instance weight.
      const Eigen::MatrixXd& out = activations[layers];
      deltas[layers - 1] =
          ((t.middleCols(start, rows) - out).array() * out.array() * (1.0 - out.array()))
              .rowwise() *
          w_rows.segment(start, rows).array();
      for (std::size_t l = layers - 1; l > 0; --l) {
        const Eigen::MatrixXd& h = activations[l];
        deltas[l - 1].noalias() = wt[l].transpose() * deltas[l];
        deltas[l - 1].array() *= h.array() * (1.0 - h.array());
      }
      const double rate = options_.learning_rate / static_cast<double>(rows);
      for (std::size_t l = 0; l < layers; ++l) {
        dwt[l] *= options_.momentum;
        dwt[l].noalias() += rate * (deltas[l] * activations[l].transpose());
        db[l] = options_.momentum * db[l] + rate * deltas[l].rowwise().sum();
        wt[l] += dwt[l];
        b[l] += db[l];
      }
    }
  }
  for (std::size_t l = 0; l < layers; ++l) {
    weights_[l] = wt[l].transpose();
    biases_[l] = b[l].transpose();
  }
}

std::vector<double> Mlp::do_distribution(const std::vector<double>& row) const {
  Eigen::MatrixXd a(1, static_cast<Eigen::Index>(encoder_.width()));
  encoder_.encode(row, a.data());
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    a = (a * weights_[l]).rowwise() + biases_[l];
    sigmoid_in_place(&a);
  }
  std::vector<double> d(a.data(), a.data() + a.size());
  const double sum = std::accumulate(d.begin(), d.end(), 0.0);
  for (double& v : d) v = sum > 0 ? v / sum : 1.0 / static_cast<double>(d.size());
  return d;
}

void Mlp::write_model(std::ostream& out) const {
  std::vector<double> hidden(options_.hidden.begin(), options_.hidden.end());
  out << internal::model_line(
             "options",
             {options_.learning_rate, options_.momentum, static_cast<double>(options_.epochs),
              static_cast<double>(options_.batch_size), static_cast<double>(options_.seed)})
      << '\n';
  out << internal::model_line("hidden", hidden) << '\n';
  encoder_.write(out);
  const auto sizes = layer_sizes();
  out << internal::model_line("layers", std::vector<double>(sizes.begin(), sizes.end())) << '\n';
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    const Eigen::RowVectorXd b = biases_[l];
    out << internal::model_line("bias", std::vector<double>(b.data(), b.data() + b.size())) << '\n';
    for (Eigen::Index i = 0; i < weights_[l].rows(); ++i) {
      const Eigen::RowVectorXd r = weights_[l].row(i);
      out << internal::model_line("weights", std::vector<double>(r.data(), r.data() + r.size()))
          << '\n';
    }
  }
}

void Mlp::read_model(internal::ModelReader& in) {
  const auto o = in.numbers("options", 5);
  options_.learning_rate = o[0];
  options_.momentum = o[1];
  options_.epochs = static_cast<int>(o[2]);
  options_.batch_size = static_cast<int>(o[3]);
  options_.seed = static_cast<std::uint64_t>(o[4]);
  options_.hidden.clear();
  for (double h : in.numbers("hidden")) options_.hidden.push_back(static_cast<int>(h));
  encoder_.read(in, header());
  const auto sizes = in.numbers("layers");
  if (sizes.size() < 2 || sizes.front() != static_cast<double>(encoder_.width()) ||
      sizes.back() != static_cast<double>(header().num_classes())) {
    in.fail("the layers do not fit the header");
  }
  weights_.clear();
  biases_.clear();
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    if (sizes[l + 1] < 1 || sizes[l + 1] > 1e6) in.fail("bad layer size");
    const auto rows = static_cast<Eigen::Index>(sizes[l]),
               cols = static_cast<Eigen::Index>(sizes[l + 1]);
    const auto b = in.numbers("bias", cols);
    biases_.push_back(Eigen::Map<const Eigen::RowVectorXd>(b.data(), cols));
    Eigen::MatrixXd w(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const auto r = in.numbers("weights", cols);
      w.row(i) = Eigen::Map<const Eigen::RowVectorXd>(r.data(), cols);
    }
    weights_.push_back(std::move(w));
  }
}

}  // namespace faultbench::ml
