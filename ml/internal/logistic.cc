#include "ml/internal/logistic.h"
#include "ml/internal/model_io.h"
#include "ml/internal/quasi_newton.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace faultbench::ml::internal {

namespace {

// Class probabilities for every row of `x1` (inputs with a leading 1), reference class last.
Eigen::MatrixXd probabilities(const Eigen::MatrixXd& x1, const Eigen::MatrixXd& beta) {
  const Eigen::Index k = beta.cols() + 1;
  Eigen::MatrixXd scores(x1.rows(), k);
  scores.leftCols(k - 1) = x1 * beta;
  scores.col(k - 1).setZero();
  for (Eigen::Index i = 0; i < scores.rows(); ++i) {
    const double m = scores.row(i).maxCoeff();
    scores.row(i) = (scores.row(i).array() - m).exp();
    scores.row(i) /= scores.row(i).sum();
  }
  return scores;
}

}  // namespace

void Logistic::do_train(const Dataset& data) {
  encoder_.fit(data, Scaling::kStandard);
  std::vector<int> y;
  std::vector<double> weights;
  const Eigen::MatrixXd x = encoder_.encode_all(data, &y, &weights);
  const Eigen::Index n = x.rows(), d = x.cols() + 1;
  const Eigen::Index k = static_cast<Eigen::Index>(data.num_classes()) - 1;
  beta_ = Eigen::MatrixXd::Zero(d, std::max<Eigen::Index>(k, 0));
  if (k == 0 || n == 0) return;
  Eigen::MatrixXd x1(n, d);
  x1.col(0).setOnes();
  x1.rightCols(d - 1) = x;
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(weights.data(), n);
  const double ridge = options_.ridge;
  // The parameters as Weka lays them out: class c's d weights at c * d, its intercept first.
  const auto as_beta = [d, k](const Eigen::VectorXd& v) {
    return Eigen::Map<const Eigen::MatrixXd>(v.data(), d, k);
  };
  // Weka's objective and gradient (Logistic.OptEng), summed in its order, instance by instance:
  // on a nearly flat likelihood the search's path follows the last bits of both.
  const Eigen::MatrixXd rows = x1.transpose();  // one instance per column, contiguous
  std::vector<double> score(static_cast<std::size_t>(k));
  const auto scores_of = [&](const Eigen::VectorXd& v, Eigen::Index i) {
    for (Eigen::Index c = 0; c < k; ++c) {
      double sum = 0.0;
      for (Eigen::Index j = 0; j < d; ++j) sum += rows(j, i) * v(c * d + j);
      score[static_cast<std::size_t>(c)] = sum;
    }
    return *std::max_element(score.begin(), score.end());
  };
  const ObjectiveFunction negative_objective = [&](const Eigen::VectorXd& v) {
    double nll = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double max = scores_of(v, i);
      const int cls = y[static_cast<std::size_t>(i)];
      const double num = cls == k ? -max : score[static_cast<std::size_t>(cls)] - max;
      double denom = std::exp(-max);
      for (double s : score) denom += std::exp(s - max);
      nll -= w(i) * (num - std::log(denom));
    }
    for (Eigen::Index c = 0; c < k; ++c) {
      for (Eigen::Index j = 1; j < d; ++j) nll += ridge * v(c * d + j) * v(c * d + j);
    }
    return nll;
  };
  const GradientFunction gradient = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(d * k);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double max = scores_of(v, i);
      double denom = std::exp(-max);
      for (double& s : score) {
        s = std::exp(s - max);
        denom += s;
      }
      for (double& s : score) s /= denom;
      for (Eigen::Index c = 0; c < k; ++c) {
        const double first = w(i) * score[static_cast<std::size_t>(c)];
        for (Eigen::Index j = 0; j < d; ++j) g(c * d + j) += first * rows(j, i);
      }
      const int cls = y[static_cast<std::size_t>(i)];
      if (cls != k) {
        for (Eigen::Index j = 0; j < d; ++j) g(cls * d + j) -= w(i) * rows(j, i);
      }
    }
    for (Eigen::Index c = 0; c < k; ++c) {
      for (Eigen::Index j = 1; j < d; ++j) g(c * d + j) += 2 * ridge * v(c * d + j);
    }
    return g;
  };
  // Weka's start: the null model, each class's log-odds against the reference from its count
  // plus one; the weights 0.
  std::vector<double> count(static_cast<std::size_t>(k) + 1, 0.0);
  for (int c : y) count[static_cast<std::size_t>(c)] += 1.0;
  Eigen::VectorXd start = Eigen::VectorXd::Zero(d * k);
  for (Eigen::Index c = 0; c < k; ++c) {
    start(c * d) = std::log(count[static_cast<std::size_t>(c)] + 1.0) -
                   std::log(count[static_cast<std::size_t>(k)] + 1.0);
  }
  // -1, Weka's default: searches of 200 steps, each from where the last stopped with a fresh
  // Hessian, until one converges; kMaxSearches bounds it (Weka has no bound).
  constexpr int kMaxSearches = 50;
  const bool until_converged = options_.max_iterations < 0;
  QuasiNewtonResult result;
  for (int search = 0; search < (until_converged ? kMaxSearches : 1); ++search) {
    result = minimise_quasi_newton(negative_objective, gradient, start,
                                   until_converged ? 200 : options_.max_iterations);
    start = result.x;
    if (result.converged) break;
  }
  beta_ = as_beta(result.x);
}

std::vector<double> Logistic::do_distribution(const std::vector<double>& row) const {
  const Eigen::Index d = beta_.rows();
  Eigen::MatrixXd x1(1, d);
  x1(0, 0) = 1.0;
  encoder_.encode(row, x1.data() + 1);
  if (beta_.cols() == 0) return {1.0};
  const Eigen::MatrixXd p = probabilities(x1, beta_);
  return std::vector<double>(p.data(), p.data() + p.size());
}

void Logistic::write_model(std::ostream& out) const {
  out << internal::model_line("options",
                              {options_.ridge, static_cast<double>(options_.max_iterations)})
      << '\n';
  encoder_.write(out);
  out << internal::model_line(
             "beta", {static_cast<double>(beta_.rows()), static_cast<double>(beta_.cols())})
      << '\n';
  for (Eigen::Index j = 0; j < beta_.cols(); ++j) {
    const Eigen::VectorXd col = beta_.col(j);
    out << internal::model_line("class", std::vector<double>(col.data(), col.data() + col.size()))
        << '\n';
  }
}

void Logistic::read_model(internal::ModelReader& in) {
  const auto o = in.numbers("options", 2);
  options_.ridge = o[0];
  options_.max_iterations = static_cast<int>(o[1]);
  encoder_.read(in, header());
  const auto shape = in.numbers("beta", 2);
  const auto expected_cols = static_cast<double>(header().num_classes() - 1);
  if (shape[0] != static_cast<double>(encoder_.width() + 1) || shape[1] != expected_cols) {
    in.fail("the coefficients do not fit the header");
  }
  beta_.resize(static_cast<Eigen::Index>(shape[0]), static_cast<Eigen::Index>(shape[1]));
  for (Eigen::Index j = 0; j < beta_.cols(); ++j) {
    const auto v = in.numbers("class", static_cast<long>(beta_.rows()));
    for (Eigen::Index i = 0; i < beta_.rows(); ++i) beta_(i, j) = v[static_cast<std::size_t>(i)];
  }
}

}  // namespace faultbench::ml::internal
