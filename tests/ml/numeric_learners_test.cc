// Logistic regression, SVM and MLP on small data sets whose answers are known, and their
// model files.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "base/error.h"
#include "ml/arff.h"
#include "ml/internal/logistic.h"
#include "ml/internal/quasi_newton.h"
#include "ml/mlp.h"
#include "ml/svm.h"
#include "tests/ml/text_datasets.h"
#include "tests/scratch.h"

namespace faultbench::ml {

using internal::Logistic;
using internal::LogisticOptions;

namespace {

using test_data::arff_text;

// Two classes split at x = 5, with a nominal input that says nothing and a missing value.
constexpr const char* kLine = R"(@relation line
@attribute x numeric
@attribute colour {red, green, blue}
@attribute c {low, high}
@data
1,red,low
2,green,low
3,blue,low
4,?,low
6,red,high
7,green,high
8,blue,high
?,red,high
9,green,high
)";

template <typename T>
void expect_separates_the_line(T& model) {
  model.train(arff_text(kLine));
  for (double x : {0.0, 1.0, 2.5, 4.0}) {
    EXPECT_EQ(model.predict({x, 0, kMissing}), 0u) << model.algorithm() << " x=" << x;
  }
  for (double x : {6.0, 7.5, 9.0, 12.0}) {
    EXPECT_EQ(model.predict({x, 2, kMissing}), 1u) << model.algorithm() << " x=" << x;
  }
  const auto d = model.distribution({5.0, kMissing, kMissing});
  EXPECT_NEAR(d[0] + d[1], 1.0, 1e-12);
}

TEST(Logistic, SeparatesALineAndItsProbabilityRisesWithX) {
  Logistic model;
  expect_separates_the_line(model);
  double last = 0.0;
  for (double x = 0; x <= 10; x += 0.5) {
    const double p = model.distribution({x, 0, kMissing})[1];
    EXPECT_GE(p, last);
    last = p;
  }
}

// Without a ridge the unpenalised fit on overlapping classes is the closed form: one binary
// input, P(high | flag) equals the observed share of high among rows with that flag.
TEST(Logistic, UnpenalisedFitReproducesObservedShares) {
  const Dataset d = arff_text(
      "@relation r\n@attribute f {no,yes}\n@attribute c {a,b}\n@data\n"
      "no,a\nno,a\nno,a\nno,b\nyes,a\nyes,b\nyes,b\n");
  Logistic model(LogisticOptions{0.0, -1});
  model.train(d);
  // Weka's search stops at a relative gradient of sqrt(machine epsilon): the shares to 1e-5.
  EXPECT_NEAR(model.distribution({0, kMissing})[1], 1.0 / 4, 1e-5);
  EXPECT_NEAR(model.distribution({1, kMissing})[1], 2.0 / 3, 1e-5);
}

// The minimiser on Rosenbrock's valley from its classic start, and on a quadratic whose Hessian
// the BFGS factor must learn: both to the minimum, the quadratic in a few steps.
TEST(QuasiNewton, FindsTheMinimaOfRosenbrocksValleyAndOfAQuadratic) {
  using internal::minimise_quasi_newton;
  const auto rosenbrock = [](const Eigen::VectorXd& v) {
    return 100.0 * std::pow(v(1) - v(0) * v(0), 2) + std::pow(1.0 - v(0), 2);
  };
  const auto rosenbrock_gradient = [](const Eigen::VectorXd& v) {
    Eigen::VectorXd g(2);
    g(0) = -400.0 * v(0) * (v(1) - v(0) * v(0)) - 2.0 * (1.0 - v(0));
    g(1) = 200.0 * (v(1) - v(0) * v(0));
    return g;
  };
  const auto r =
      minimise_quasi_newton(rosenbrock, rosenbrock_gradient, Eigen::Vector2d(-1.2, 1.0), 1000);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 1.0, 1e-4);
  EXPECT_NEAR(r.x(1), 1.0, 1e-4);
  EXPECT_LT(r.value, 1e-8);

  Eigen::MatrixXd a(3, 3);
  a << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d b(1, -2, 3);
  const auto quadratic = [&](const Eigen::VectorXd& v) { return 0.5 * v.dot(a * v) - b.dot(v); };
  const auto quadratic_gradient = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return a * v - b;
  };
  const auto q = minimise_quasi_newton(quadratic, quadratic_gradient, Eigen::Vector3d::Zero());
  EXPECT_TRUE(q.converged);
  EXPECT_LT((q.x - a.ldlt().solve(b)).norm(), 1e-6);
  EXPECT_LE(q.iterations, 10);
}

TEST(Svm, SeparatesALine) {
  Svm model;
  expect_separates_the_line(model);
  // Platt scaling fits on LIBSVM's internal 5-fold CV, which needs more than nine rows.
  Dataset more = arff_text(kLine);
  const Dataset once = more;
  for (int rep = 0; rep < 5; ++rep) {
    for (const auto& row : once.rows) more.add_row(row);
  }
  SvmOptions probabilistic;
  probabilistic.probability = true;
  Svm with_probabilities(probabilistic);
  with_probabilities.train(more);
  EXPECT_GT(with_probabilities.distribution({9.0, 0, kMissing})[1], 0.8);
  EXPECT_LT(with_probabilities.distribution({1.0, 0, kMissing})[1], 0.2);
}

// LIBSVM's C-SVC has no instance weights: weighted data is refused, never trained unweighted.
TEST(SvmBadInput, InstanceWeightsAreRefusedSayingWhy) {
  Dataset weighted = arff_text(kLine);
  weighted.weights[3] = 2.0;
  Svm model;
  try {
    model.train(weighted);
    FAIL() << "trained on weighted data";
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "line: an instance has weight 2; the SVM (LIBSVM's C-SVC) takes no instance "
              "weights: use j48, nb, logistic or mlp, or data without weights");
  }
}

TEST(Mlp, SeparatesALineWithWekasDefaultLayout) {
  Mlp model;
  expect_separates_the_line(model);
  // x, two indicator columns... three for three colours; (4 inputs + 2 classes) / 2 = 3 hidden.
  EXPECT_EQ(model.layer_sizes(), (std::vector<int>{4, 3, 2}));
}

// XOR needs the hidden layer: a linear model cannot separate it.
TEST(Mlp, LearnsXor) {
  std::string text =
      "@relation xor\n@attribute a numeric\n@attribute b numeric\n@attribute c {f,t}\n@data\n";
  for (int rep = 0; rep < 5; ++rep) text += "0,0,f\n0,1,t\n1,0,t\n1,1,f\n";
  MlpOptions o;
  o.hidden = {4};
  o.epochs = 2000;
  Mlp model(o);
  model.train(arff_text(text));
  EXPECT_EQ(model.predict({0, 0, kMissing}), 0u);
  EXPECT_EQ(model.predict({0, 1, kMissing}), 1u);
  EXPECT_EQ(model.predict({1, 0, kMissing}), 1u);
  EXPECT_EQ(model.predict({1, 1, kMissing}), 0u);
}

TEST(Mlp, SameSeedGivesTheSameModelAndBatchesAlsoLearn) {
  const Dataset d = arff_text(kLine);
  Mlp a, b;
  a.train(d);
  b.train(d);
  for (const auto& row : d.rows) EXPECT_EQ(a.distribution(row), b.distribution(row));
  MlpOptions batched;
  batched.batch_size = 4;
  batched.epochs = 3000;
  Mlp c(batched);
  c.train(d);
  EXPECT_EQ(c.predict({1.0, 0, kMissing}), 0u);
  EXPECT_EQ(c.predict({9.0, 0, kMissing}), 1u);
}

TEST(MlpBadInput, OptionsOutOfRange) {
  MlpOptions o;
  o.batch_size = 0;
  Mlp model(o);
  EXPECT_THROW(model.train(arff_text(kLine)), base::InputError);
}

TEST(NumericLearners, SavedModelsPredictIdentically) {
  const Dataset d = arff_text(kLine);
  for (const char* name : {"logistic", "svm", "mlp"}) {
    auto model = make_classifier(name);
    model->train(d);
    const std::string path = test_scratch::scratch_path(std::string("line_") + name + ".model");
    model->save(path);
    const auto loaded = load_classifier(path);
    EXPECT_EQ(loaded->algorithm(), name);
    for (const auto& row : d.rows)
      EXPECT_EQ(loaded->distribution(row), model->distribution(row)) << name;
  }
  SvmOptions p;
  p.probability = true;
  Svm svm(p);
  svm.train(d);
  svm.save(test_scratch::scratch_path("line_svm_p.model"));
  const auto loaded = load_classifier(test_scratch::scratch_path("line_svm_p.model"));
  for (const auto& row : d.rows) EXPECT_EQ(loaded->distribution(row), svm.distribution(row));
}

TEST(NumericLearnersBadInput, StringAttributesAndNumericClassesAreRejected) {
  const Dataset s = arff_text("@relation r\n@attribute s string\n@attribute c {a,b}\n@data\nx,a\n");
  const Dataset n =
      arff_text("@relation r\n@attribute x numeric\n@attribute y numeric\n@data\n1,2\n");
  for (const char* name : {"j48", "nb", "logistic", "svm", "mlp"}) {
    EXPECT_THROW(make_classifier(name)->train(s), base::InputError) << name;
    EXPECT_THROW(make_classifier(name)->train(n), base::InputError) << name;
  }
  EXPECT_THROW(make_classifier("c45"), base::InputError);
}

}  // namespace
}  // namespace faultbench::ml
