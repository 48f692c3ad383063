#include "ml/evaluation.h"

#include <gtest/gtest.h>

#include <sstream>

#include "base/error.h"
#include "ml/arff.h"
#include "ml/internal/java_random.h"
#include "ml/j48.h"
#include "tests/ml/text_datasets.h"

namespace faultbench::ml {
namespace {

using test_data::arff_text;

Dataset glass() { return read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"); }

ClassifierFactory j48() {
  return [] { return std::make_unique<J48>(); };
}

TEST(JavaRandom, MatchesJavaUtilRandom) {
  // Printed by Java 17: new Random(1) nextInt(10) x3, nextInt(16), nextInt(1000000007);
  // new Random(42).nextDouble().
  internal::JavaRandom r(1);
  EXPECT_EQ(r.next_int(10), 5);
  EXPECT_EQ(r.next_int(10), 8);
  EXPECT_EQ(r.next_int(10), 7);
  EXPECT_EQ(r.next_int(16), 6);
  EXPECT_EQ(r.next_int(1000000007), 446064254);
  internal::JavaRandom d(42);
  EXPECT_DOUBLE_EQ(d.next_double(), 0.7275636800328681);
}

// Figures worked by hand: priors (3 + 1, 1 + 1) / 6 from the training data, three predictions.
TEST(Evaluation, SevenFiguresAgainstTheClassPriorPredictor) {
  const Dataset train = arff_text("@relation r\n@attribute c {a,b}\n@data\na\na\na\nb\n");
  Evaluation e(train);
  e.set_priors(train);
  e.add({0.8, 0.2}, 0);
  e.add({0.4, 0.6}, 0);
  e.add({0.3, 0.7}, 1);
  EXPECT_NEAR(e.correct_pct(), 200.0 / 3, 1e-12);
  EXPECT_NEAR(e.incorrect_pct(), 100.0 / 3, 1e-12);
  EXPECT_NEAR(e.kappa(), 0.4, 1e-12);
  EXPECT_NEAR(e.mean_absolute_error(), 1.1 / 3, 1e-12);
  EXPECT_NEAR(e.root_mean_squared_error(), std::sqrt(0.49 / 3), 1e-12);
  EXPECT_NEAR(e.relative_absolute_error_pct(), 82.5, 1e-10);
  EXPECT_NEAR(e.root_relative_squared_error_pct(), 100 * std::sqrt(0.49 / 3) / std::sqrt(2.0 / 9),
              1e-10);
  EXPECT_EQ(e.confusion(), (std::vector<std::vector<double>>{{1, 1}, {0, 1}}));
  EXPECT_DOUBLE_EQ(e.precision(0), 1.0);
  EXPECT_DOUBLE_EQ(e.recall(0), 0.5);
  EXPECT_NEAR(e.f_measure(0), 2.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(e.precision(1), 0.5);
  EXPECT_DOUBLE_EQ(e.recall(1), 1.0);
}

TEST(Evaluation, StratifiedFoldsPartitionTheDataAndKeepClassShares) {
  const Dataset g = glass();
  const auto order = weka_cv_order(g, 10, 1);
  ASSERT_EQ(order.size(), 214u);
  std::vector<int> seen(214, 0);
  for (auto i : order) ++seen[i];
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 214);
  // 76 'build wind non-float' over 10 folds: 7 or 8 in each fold of 21 or 22.
  for (std::size_t fold = 0; fold < 10; ++fold) {
    const std::size_t begin = fold * 21 + std::min<std::size_t>(fold, 4);
    const std::size_t end = (fold + 1) * 21 + std::min<std::size_t>(fold + 1, 4);
    int count = 0;
    for (std::size_t k = begin; k < end; ++k) count += g.class_of(order[k]) == 1;
    EXPECT_GE(count, 7);
    EXPECT_LE(count, 8);
  }
}

// Weka 3.6, `J48 -t glass.arff -x 10 -s 1`: the reference experiment's Table 2 row, which a
// faithful C4.5 on Weka's folds reproduces to the last printed digit.
TEST(Evaluation, J48CrossValidationOnGlassIsWekas) {
  const Evaluation e = cross_validate(j48(), glass(), 10, 1);
  EXPECT_EQ(e.correct(), 143.0);
  EXPECT_NEAR(e.correct_pct(), 66.8224, 5e-5);
  EXPECT_NEAR(e.incorrect_pct(), 33.1776, 5e-5);
  EXPECT_NEAR(e.kappa(), 0.55, 5e-5);
  EXPECT_NEAR(e.mean_absolute_error(), 0.1026, 5e-5);
  EXPECT_NEAR(e.root_mean_squared_error(), 0.2897, 5e-5);
  EXPECT_NEAR(e.relative_absolute_error_pct(), 48.4507, 5e-5);
  EXPECT_NEAR(e.root_relative_squared_error_pct(), 89.2727, 5e-5);
  const std::vector<std::vector<double>> weka_confusion = {
      {50, 15, 3, 0, 0, 1, 1}, {16, 47, 6, 0, 2, 3, 2}, {5, 5, 6, 0, 0, 1, 0},
      {0, 0, 0, 0, 0, 0, 0},   {0, 2, 0, 0, 10, 0, 1},  {1, 1, 0, 0, 0, 7, 0},
      {3, 2, 0, 0, 0, 1, 23}};
  EXPECT_EQ(e.confusion(), weka_confusion);
  // Weka's "Detailed Accuracy By Class" (-i): precision, recall, F-measure per class.
  const double weka_prf[7][3] = {
      {0.667, 0.714, 0.69}, {0.653, 0.618, 0.635}, {0.4, 0.353, 0.375},  {0, 0, 0},
      {0.833, 0.769, 0.8},  {0.538, 0.778, 0.636}, {0.852, 0.793, 0.821}};
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(e.precision(k), weka_prf[k][0], 5e-4) << k;
    EXPECT_NEAR(e.recall(k), weka_prf[k][1], 5e-4) << k;
    EXPECT_NEAR(e.f_measure(k), weka_prf[k][2], 5e-4) << k;
  }
}

// Weka 3.6's 10-fold CV (-s 1) where missing values and nominal attributes decide the result.
struct WekaFigures {
  const char* data;
  const char* algorithm;
  double correct, kappa, mae, rmse, rae_pct, rrse_pct;
};

class WekaCrossValidation : public ::testing::TestWithParam<WekaFigures> {};

TEST_P(WekaCrossValidation, FiguresAreWekas) {
  const WekaFigures w = GetParam();
  const Evaluation e =
      cross_validate([&] { return make_classifier(w.algorithm); },
                     read_arff(std::string(FAULTBENCH_SOURCE_DIR "/ml/data/") + w.data), 10, 1);
  EXPECT_EQ(e.correct(), w.correct);
  EXPECT_NEAR(e.kappa(), w.kappa, 5e-5);
  EXPECT_NEAR(e.mean_absolute_error(), w.mae, 5e-5);
  EXPECT_NEAR(e.root_mean_squared_error(), w.rmse, 5e-5);
  EXPECT_NEAR(e.relative_absolute_error_pct(), w.rae_pct, 5e-4);
  EXPECT_NEAR(e.root_relative_squared_error_pct(), w.rrse_pct, 5e-5);
}

INSTANTIATE_TEST_SUITE_P(
    MissingValues, WekaCrossValidation,
    ::testing::Values(
        WekaFigures{"vote.arff", "j48", 419, 0.9224, 0.0611, 0.1748, 12.887, 35.9085},
        WekaFigures{"vote.arff", "nb", 392, 0.7949, 0.0995, 0.2977, 20.9815, 61.1406},
        WekaFigures{"labor.arff", "j48", 42, 0.4415, 0.3192, 0.4669, 69.7715, 97.7888},
        WekaFigures{"labor.arff", "nb", 51, 0.7741, 0.1042, 0.2637, 22.7763, 55.2266}),
    [](const auto& info) {
      std::string name = std::string(info.param.data).substr(0, 4);
      name.push_back('_');
      return name.append(info.param.algorithm);
    });

TEST(Evaluation, PercentageSplitAndTestSetUseTrainingPriors) {
  const Dataset g = glass();
  const Evaluation split = percentage_split(j48(), g, 66, 1);
  EXPECT_EQ(split.total_weight(), 214.0 - 141.0);
  const Evaluation self = train_test(j48(), g, g);
  // Weka's "error on training data" for J48 on glass: 206 correct, Kappa 0.9492.
  EXPECT_EQ(self.correct(), 206.0);
  EXPECT_NEAR(self.kappa(), 0.9492, 5e-5);
  EXPECT_NEAR(self.mean_absolute_error(), 0.0169, 5e-5);
  EXPECT_NEAR(self.relative_absolute_error_pct(), 8.005, 5e-4);
}

TEST(EvaluationBadInput, FoldsAndSplitsOutOfRange) {
  const Dataset g = glass();
  EXPECT_THROW(cross_validate(j48(), g, 1, 1), base::InputError);
  EXPECT_THROW(cross_validate(j48(), g, 215, 1), base::InputError);
  EXPECT_THROW(percentage_split(j48(), g, 100, 1), base::InputError);
  Dataset other = g;
  other.attributes[0].name = "ri";
  EXPECT_THROW(train_test(j48(), g, other), base::InputError);
}

}  // namespace
}  // namespace faultbench::ml
