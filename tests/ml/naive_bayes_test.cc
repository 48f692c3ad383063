#include "ml/internal/naive_bayes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ml/arff.h"
#include "ml/evaluation.h"
#include "tests/ml/text_datasets.h"
#include "tests/scratch.h"

namespace faultbench::ml {

using internal::NaiveBayes;
using internal::normal_probability;
using internal::NormalEstimator;

namespace {

using test_data::arff_text;

constexpr const char* kSmall = R"(@relation small
@attribute colour {red, blue}
@attribute x numeric
@attribute c {a, b}
@data
red,1,a
red,2,a
blue,3,a
blue,4,b
?,?,b
)";

// By hand, with Laplace counts (1 + weight): P(a) = (1+3)/7, P(b) = (1+2)/7 (the row with both
// inputs missing still counts for its class); P(red|a) = (1+2)/(2+3), P(red|b) = (1+0)/(2+1).
TEST(NaiveBayes, NominalPosteriorsAreLaplaceCorrectedCounts) {
  NaiveBayes nb;
  nb.train(arff_text(kSmall));
  const auto d = nb.distribution({0, kMissing, kMissing});
  const double a = 4.0 / 7 * 3.0 / 5, b = 3.0 / 7 * 1.0 / 3;
  EXPECT_NEAR(d[0], a / (a + b), 1e-12);
  EXPECT_NEAR(d[1], b / (a + b), 1e-12);
}

// x's precision is the mean gap of its distinct values 1, 2, 3, 4: 1. Class a's Gaussian has
// mean 2 and standard deviation sqrt(2/3); class b's single value keeps the default 1/6.
TEST(NaiveBayes, NumericAttributesArePrecisionIntervalsOfAGaussian) {
  NaiveBayes nb;
  nb.train(arff_text(kSmall));
  const NormalEstimator& a = nb.normal(1, 0);
  EXPECT_DOUBLE_EQ(a.precision, 1.0);
  EXPECT_NEAR(a.mean, 2.0, 1e-12);
  EXPECT_NEAR(a.stddev, std::sqrt(2.0 / 3), 1e-12);
  EXPECT_NEAR(nb.normal(1, 1).mean, 4.0, 1e-12);
  EXPECT_NEAR(nb.normal(1, 1).stddev, 1.0 / 6, 1e-12);
  // P(x = 2 | a): the mass of [1.5, 2.5] under N(2, 2/3), i.e. erf(0.5 / sqrt(4/3)).
  EXPECT_NEAR(a.probability(2.2), std::erf(0.5 / std::sqrt(4.0 / 3)), 1e-12);
  EXPECT_NEAR(normal_probability(1.959963984540054), 0.975, 1e-12);
  EXPECT_NEAR(normal_probability(-3.0), 0.0013498980316301, 1e-14);
}

TEST(NaiveBayes, SavedModelPredictsIdentically) {
  const Dataset d = arff_text(kSmall);
  NaiveBayes nb;
  nb.train(d);
  const std::string path = test_scratch::scratch_path("small_nb.model");
  nb.save(path);
  const auto loaded = load_classifier(path);
  for (const auto& row : d.rows) EXPECT_EQ(loaded->distribution(row), nb.distribution(row));
}

// Weka 3.6, `NaiveBayes -t glass.arff -x 10 -s 1` (the reference experiment's Table 2 row).
TEST(NaiveBayes, GlassCrossValidationIsWekas) {
  const Evaluation e =
      cross_validate([] { return std::make_unique<NaiveBayes>(); },
                     read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"), 10, 1);
  EXPECT_EQ(e.correct(), 104.0);
  EXPECT_NEAR(e.kappa(), 0.3168, 5e-5);
  EXPECT_NEAR(e.mean_absolute_error(), 0.1541, 5e-5);
  EXPECT_NEAR(e.root_mean_squared_error(), 0.3399, 5e-5);
  EXPECT_NEAR(e.relative_absolute_error_pct(), 72.7766, 5e-5);
  EXPECT_NEAR(e.root_relative_squared_error_pct(), 104.7431, 5e-5);
}

}  // namespace
}  // namespace faultbench::ml
