#include "ml/internal/quasi_newton.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace faultbench::ml::internal {

namespace {

constexpr double kAlpha = 1e-4;     // sufficient decrease: f <= f0 + alpha * lambda * g'd
constexpr double kBeta = 0.9;       // curvature: g(lambda)'d >= beta * g'd
constexpr double kTolX = 1e-6;      // the smallest relative step the line search tries
constexpr double kStepMax = 100.0;  // the longest step, times max(|g0|, n)
const double kEpsilon = std::numeric_limits<double>::epsilon();
const double kZero = std::sqrt(kEpsilon);

double checked(double f) {
  if (std::isnan(f)) throw std::runtime_error("the objective function is NaN");
  return f;
}

// The search's state. `f` is Weka's m_f: after some exits of the line search it is the value
// of an earlier trial point rather than of x, as in Weka, whose next sufficient-decrease test
// then starts from it.
struct Search {
  const ObjectiveFunction& objective;
  const GradientFunction& gradient;
  double f = 0.0;
  double slope = 0.0;  // g'd at the start of the last line search

  double value(const Eigen::VectorXd& x) const { return checked(objective(x)); }
  double slope_at(const Eigen::VectorXd& x, const Eigen::VectorXd& d) const {
    return gradient(x).dot(d);
  }
};

// A step along d from x0 (Weka's lnsrch, without bounds); d is shortened to the longest step.
Eigen::VectorXd line_search(Search& s, const Eigen::VectorXd& x0, const Eigen::VectorXd& g,
                            Eigen::VectorXd& d, double step_max) {
  double max_lambda = 1.0;
  const double norm = std::sqrt(d.squaredNorm());
  if (norm > step_max) {
    d *= step_max / norm;
  } else {
    max_lambda = step_max / norm;
  }
  const double f0 = s.f;
  s.slope = g.dot(d);
  Eigen::VectorXd x = x0;
  // Not a descent direction (the factor lost its definiteness): no step, and the search ends.
  if (std::abs(s.slope) <= kZero || s.slope > kZero) return x;
  double test = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    test = std::max(test, std::abs(d(i)) / std::max(std::abs(x(i)), 1.0));
  if (test <= kZero) return x;
  const double lambda_min = kTolX / test;

  double lambda = 1.0, lambda_prev = 0.0, first_f = f0;
  double hi = lambda, lo = lambda, f_hi = s.f, f_lo = s.f, new_slope = 0.0;
  const auto decreases = [&](double f, double l) { return f <= f0 + kAlpha * l * s.slope; };
  for (int k = 0;; ++k) {
    x = x0 + lambda * d;
    s.f = s.value(x);
    while (std::isinf(s.f)) {
      lambda *= 0.5;
      if (lambda <= kEpsilon) return x;
      x = x0 + lambda * d;
      s.f = s.value(x);
      first_f = std::numeric_limits<double>::infinity();
    }
    if (decreases(s.f, lambda)) {
      new_slope = s.slope_at(x, d);
      if (new_slope >= kBeta * s.slope) return x;
      if (k == 0) {
        // The full step decreases enough but the slope is still steep: lengthen it.
        while (lambda < max_lambda && decreases(s.f, lambda)) {
          lo = lambda;
          f_lo = s.f;
          lambda = std::min(2.0 * lambda, max_lambda);
          x = x0 + lambda * d;
          s.f = s.value(x);
          new_slope = s.slope_at(x, d);
          if (new_slope >= kBeta * s.slope) return x;
        }
        hi = lambda;
        f_hi = s.f;
      } else {
        hi = lambda_prev;
        lo = lambda;
        f_lo = s.f;
      }
      break;
    }
    if (lambda < lambda_min) {
      // No step decreases enough: take the full one if it decreased at all, else stay.
      if (first_f < f0) {
        x = x0 + d;
      } else {
        x = x0;
        s.f = f0;
      }
      return x;
    }
    double next = 0.0;
    if (k == 0) {
      if (!std::isinf(first_f)) first_f = s.f;
      next = -0.5 * lambda * s.slope / ((s.f - f0) / lambda - s.slope);  // quadratic
    } else {
      const double rhs1 = s.f - f0 - lambda * s.slope;
      const double rhs2 = f_hi - f0 - lambda_prev * s.slope;
      const double a =
          (rhs1 / (lambda * lambda) - rhs2 / (lambda_prev * lambda_prev)) / (lambda - lambda_prev);
      const double b =
          (-lambda_prev * rhs1 / (lambda * lambda) + lambda * rhs2 / (lambda_prev * lambda_prev)) /
          (lambda - lambda_prev);
      if (a == 0.0) {
        next = -s.slope / (2.0 * b);
      } else {
        const double disc = std::max(b * b - 3.0 * a * s.slope, 0.0);
        next = std::min(-b + std::sqrt(disc), std::numeric_limits<double>::max()) / (3.0 * a);
      }
      next = std::min(next, 0.5 * lambda);
    }
    lambda_prev = lambda;
    f_hi = s.f;
    lambda = std::max(next, 0.1 * lambda);
  }

  // Between lo (decreases enough, slope too steep) and hi: quadratic interpolation on the slope.
  double width = hi - lo;
  while (new_slope < kBeta * s.slope && width >= lambda_min) {
    double increment = -0.5 * new_slope * width * width / (f_hi - f_lo - new_slope * width);
    increment = std::max(increment, 0.2 * width);
    lambda = lo + increment;
    if (lambda >= hi) {
      lambda = hi;
      increment = width;
    }
    x = x0 + lambda * d;
    s.f = s.value(x);
    if (!decreases(s.f, lambda)) {
      width = increment;
      f_hi = s.f;
    } else {
      new_slope = s.slope_at(x, d);
      if (new_slope < kBeta * s.slope) {
        lo = lambda;
        width -= increment;
        f_lo = s.f;
      }
    }
  }
  if (new_slope < kBeta * s.slope) {
    x = x0 + lo * d;
    s.f = f_lo;
  }
  return x;
}

// L D L' + c v v', for c > 0 (Gill, Golub, Murray and Saunders' C1) and c < 0 (C2, which keeps
// D positive against rounding). L is unit lower triangular.
void rank_one_update(Eigen::MatrixXd& L, Eigen::VectorXd& D, Eigen::VectorXd v, double c) {
  const Eigen::Index n = v.size();
  if (c > 0.0) {
    double t = c;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double p = v(j), d = D(j), d_new = d + t * p * p;
      D(j) = d_new;
      const double b = p * t / d_new;
      t *= d / d_new;
      for (Eigen::Index r = j + 1; r < n; ++r) {
        v(r) -= p * L(r, j);
        L(r, j) += b * v(r);
      }
    }
    return;
  }
  // P solves L P = v.
  Eigen::VectorXd P(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double numerator = v(j);
    for (Eigen::Index k = 0; k < j; ++k) numerator -= L(j, k) * P(k);
    P(j) = numerator;
  }
  double t = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) t += P(i) * P(i) / D(i);
  const double root = std::sqrt(std::max(1.0 + c * t, 0.0));
  double alpha = c, sigma = c / (1.0 + root);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = D(j), p = P(j) * P(j) / d, theta = 1.0 + sigma * p;
    t = std::max(t - p, 0.0);
    double plus = sigma * sigma * p * t;
    if (j < n - 1 && plus <= kZero) plus = kZero;
    double rho = theta * theta + plus;
    D(j) = rho * d;
    if (std::isnan(D(j))) throw std::runtime_error("the Hessian's factor became NaN");
    const double b = alpha * P(j) / (rho * d);
    alpha /= rho;
    rho = std::sqrt(rho);
    sigma *= (1.0 + rho) / (rho * (theta + rho));
    for (Eigen::Index r = j + 1; r < n; ++r) {
      v(r) -= P(j) * L(r, j);
      L(r, j) += b * v(r);
    }
  }
}

// The direction d with L D L' d = -g.
Eigen::VectorXd newton_direction(const Eigen::MatrixXd& L, const Eigen::VectorXd& D,
                                 const Eigen::VectorXd& g) {
  const Eigen::Index n = g.size();
  Eigen::VectorXd y(n), d(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double numerator = -g(j);
    for (Eigen::Index k = 0; k < j; ++k) numerator -= L(j, k) * D(k) * y(k);
    y(j) = numerator / D(j);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    double numerator = y(j);
    for (Eigen::Index k = j + 1; k < n; ++k) numerator -= L(k, j) * d(k);
    d(j) = numerator;
  }
  if (!d.allFinite()) throw std::runtime_error("the search direction is not finite");
  return d;
}

}  // namespace

QuasiNewtonResult minimise_quasi_newton(const ObjectiveFunction& objective,
                                        const GradientFunction& gradient, Eigen::VectorXd x0,
                                        int max_iterations) {
  const Eigen::Index n = x0.size();
  Search s{objective, gradient};
  s.f = s.value(x0);
  Eigen::VectorXd x = std::move(x0), g = gradient(x);
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd D = Eigen::VectorXd::Ones(n), d = -g;
  const double step_max = kStepMax * std::max(std::sqrt(g.squaredNorm()), double(n));
  for (int step = 0; step < max_iterations; ++step) {
    const Eigen::VectorXd x_old = x, g_old = g;
    x = line_search(s, x, g, d, step_max);
    const Eigen::VectorXd dx = x - x_old;
    double test = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      test = std::max(test, std::abs(dx(i)) / std::max(std::abs(x(i)), 1.0));
    bool finished = test < kZero;
    g = gradient(x);
    const Eigen::VectorXd dg = g - g_old;
    const double curvature = dx.dot(dg);
    test = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      test = std::max(
          test, std::abs(g(i)) * std::max(std::abs(d(i)), 1.0) / std::max(std::abs(s.f), 1.0));
    }
    if (test < kZero || std::abs(curvature) < kZero) finished = true;
    if (finished) return {x, s.value(x), step + 1, true};
    // BFGS on the factor, unless dg'dx is too small for B to stay positive definite.
    if (curvature >=
        std::max(kZero * std::sqrt(dx.squaredNorm()) * std::sqrt(dg.squaredNorm()), kZero)) {
      rank_one_update(L, D, dg, 1.0 / curvature);
      rank_one_update(L, D, g_old, 1.0 / s.slope);
    }
    d = newton_direction(L, D, g);
  }
  return {x, s.f, max_iterations, false};
}

}  // namespace faultbench::ml::internal
