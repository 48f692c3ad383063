#include "ml/internal/logistic.h"
#include "ml/internal/model_io.h"

#include <Eigen/Cholesky>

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

// The penalised log-likelihood that the fit maximises.
double objective(const Eigen::MatrixXd& x1, const std::vector<int>& y, const Eigen::VectorXd& w,
                 const Eigen::MatrixXd& beta, double ridge) {
  const Eigen::MatrixXd p = probabilities(x1, beta);
  double ll = 0.0;
  for (Eigen::Index i = 0; i < x1.rows(); ++i) {
    ll += w(i) * std::log(std::max(p(i, y[static_cast<std::size_t>(i)]), 1e-300));
  }
  return ll - ridge * beta.bottomRows(beta.rows() - 1).squaredNorm();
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
  double current = objective(x1, y, w, beta_, options_.ridge);
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    const Eigen::MatrixXd p = probabilities(x1, beta_);
    // Gradient and negative Hessian of the penalised log-likelihood, class blocks of size d.
    Eigen::MatrixXd residual = -p.leftCols(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int c = y[static_cast<std::size_t>(i)];
      if (c < k) residual(i, c) += 1.0;
    }
    residual = residual.array().colwise() * w.array();
    Eigen::MatrixXd gradient = x1.transpose() * residual;
    gradient.bottomRows(d - 1) -= 2.0 * options_.ridge * beta_.bottomRows(d - 1);
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(d * k, d * k);
    for (Eigen::Index j = 0; j < k; ++j) {
      for (Eigen::Index l = j; l < k; ++l) {
        Eigen::VectorXd s = -(p.col(j).array() * p.col(l).array()).matrix();
        if (j == l) s += p.col(j);
        s = s.cwiseProduct(w);
        const Eigen::MatrixXd block = x1.transpose() * s.asDiagonal() * x1;
        hessian.block(j * d, l * d, d, d) = block;
        if (l != j) hessian.block(l * d, j * d, d, d) = block.transpose();
      }
      for (Eigen::Index i = 1; i < d; ++i) hessian(j * d + i, j * d + i) += 2.0 * options_.ridge;
    }
    const Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(gradient.data(), d * k);
    // Damping keeps the step defined when a class is (nearly) separable or empty.
    const double damping = 1e-10 * (1.0 + hessian.diagonal().maxCoeff());
    hessian.diagonal().array() += damping;
    const Eigen::VectorXd step = hessian.ldlt().solve(g);
    // Backtracking: halve the step until the objective does not fall.
    double t = 1.0;
    Eigen::MatrixXd next;
    double value = 0.0;
    for (int halvings = 0; halvings < 30; ++halvings, t /= 2) {
      next = beta_ + t * Eigen::Map<const Eigen::MatrixXd>(step.data(), d, k);
      value = objective(x1, y, w, next, options_.ridge);
      if (value >= current) break;
    }
    if (!(value >= current)) break;
    const double gain = value - current;
    beta_ = next;
    current = value;
    if (gain <= 1e-10 * (1.0 + std::fabs(current))) break;
  }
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
