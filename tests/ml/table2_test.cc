// The reference experiment's Table 2 on glass, 10-fold cross-validation (Weka 3.6): each
// algorithm's accuracy within 3 points and Kappa within 0.05 of the reference. J48 and Naive
// Bayes reproduce Weka exactly and are held to that in their own tests.

#include <gtest/gtest.h>

#include "ml/arff.h"
#include "ml/evaluation.h"

namespace faultbench::ml {
namespace {

struct Reference {
  const char* algorithm;
  double correct_pct;
  double kappa;
};

class Table2 : public ::testing::TestWithParam<Reference> {};

TEST_P(Table2, GlassCrossValidationIsNearTheReference) {
  const Reference ref = GetParam();
  const Dataset glass = read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
  const Evaluation e = cross_validate([&] { return make_classifier(ref.algorithm); }, glass, 10, 1);
  EXPECT_NEAR(e.correct_pct(), ref.correct_pct, 3.0) << ref.algorithm;
  EXPECT_NEAR(e.kappa(), ref.kappa, 0.05) << ref.algorithm;
  EXPECT_NEAR(e.correct_pct() + e.incorrect_pct(), 100.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Glass, Table2,
                         ::testing::Values(Reference{"j48", 66.82, 0.55},
                                           Reference{"nb", 48.60, 0.32},
                                           Reference{"svm", 56.07, 0.36},
                                           Reference{"logistic", 64.49, 0.51},
                                           Reference{"mlp", 67.76, 0.55}),
                         [](const auto& info) { return std::string(info.param.algorithm); });

TEST(Table2, MlpRootMeanSquaredErrorIsNearTheReference) {
  const Dataset glass = read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
  const Evaluation e = cross_validate([] { return make_classifier("mlp"); }, glass, 10, 1);
  EXPECT_NEAR(e.root_mean_squared_error(), 0.26, 0.01);
}

}  // namespace
}  // namespace faultbench::ml
