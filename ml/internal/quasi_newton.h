#pragma once
// The quasi-Newton minimiser Weka's Logistic fits with (weka.core.Optimization, X. Xu 2003, after
// Gill, Murray and Wright 1981, "Practical Optimization", ch. 5), for problems without bound
// constraints: BFGS on a factor B = L D L' of the Hessian's approximation, updated by two rank-one
// modifications (Gill, Golub, Murray and Saunders 1974, algorithms C1 and C2), each step found
// by a line search for sufficient decrease (alpha = 1e-4) and curvature (beta = 0.9) with
// quadratic, then cubic, backtracking and a final quadratic interpolation (Dennis and Schnabel
// 1983; Press et al. 1992, lnsrch). Stopping as Weka stops: the relative step or the relative
// gradient under sqrt(machine epsilon), or dg'dx nearly 0.
//
// Written here from that description so that the logistic regression stops where Weka's does:
// on nearly separable classes the penalised likelihood is nearly flat, and the prediction
// depends on where the search ends (docs/ml.md).

#include <Eigen/Core>
#include <functional>

namespace faultbench::ml::internal {

using ObjectiveFunction = std::function<double(const Eigen::VectorXd&)>;
using GradientFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct QuasiNewtonResult {
  Eigen::VectorXd x;
  double value = 0.0;  // the objective at x
  int iterations = 0;
  bool converged = false;  // false: max_iterations ran out (Weka's findArgmin returns null)
};

// One search from x0 of at most max_iterations steps (Weka's findArgmin). Weka's Logistic with
// its default -M -1 calls it again from where it stopped, with a fresh Hessian, until it
// converges. The objective must be finite at x0; it throws std::runtime_error if it is NaN.
QuasiNewtonResult minimise_quasi_newton(const ObjectiveFunction& objective,
                                        const GradientFunction& gradient, Eigen::VectorXd x0,
                                        int max_iterations = 200);

}  // namespace faultbench::ml::internal
