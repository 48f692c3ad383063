// Weka's layout and figures. tests/ml/weka36/ holds Weka 3.6.14's own output (Debian's weka
// package: `java -cp /usr/share/java/weka.jar weka.classifiers.trees.J48 -t DATA.arff -i -o`,
// and weka.classifiers.bayes.NaiveBayes and weka.classifiers.functions.Logistic likewise), from
// its cross-validation heading on. Weka 3.8
// prints the summary and the confusion matrix with the same code, so those blocks must match to
// the byte; its per-class table adds MCC and PRC area and prints every figure with three
// decimals, so each figure Weka 3.6 prints must be ours rounded as it rounds.

#include "ml/weka_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ml/arff.h"
#include "ml/class_statistics.h"
#include "ml/evaluation.h"
#include "ml/j48.h"

namespace faultbench::ml {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text between two headings (or to the end).
std::string block(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  EXPECT_NE(a, std::string::npos) << from;
  if (a == std::string::npos) return {};
  const std::size_t b = to.empty() ? std::string::npos : text.find(to, a);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// Weka 3.6's per-class rows: TP rate, FP rate, precision, recall, F-measure, ROC area (NaN for
// "?"), one row per class, then the weighted averages.
std::vector<std::vector<double>> weka36_details(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(block(text, "=== Detailed Accuracy By Class ===", "=== Confusion"));
  std::string line;
  std::getline(in, line);  // heading
  std::getline(in, line);  // blank
  std::getline(in, line);  // column names
  while (std::getline(in, line) && !line.empty()) {
    if (line.rfind("Weighted Avg.", 0) == 0) line = line.substr(13);
    std::istringstream fields(line);
    std::vector<double> row;
    for (int i = 0; i < 6; ++i) {
      std::string f;
      fields >> f;
      row.push_back(f == "?" ? std::nan("") : std::stod(f));
    }
    rows.push_back(row);
  }
  return rows;
}

struct WekaRun {
  const char* file;       // tests/ml/weka36/FILE.txt
  const char* data;       // ml/data/DATA.arff
  const char* algorithm;  // make_classifier's name
};

void PrintTo(const WekaRun& r, std::ostream* os) { *os << r.file; }

class Weka36Output : public ::testing::TestWithParam<WekaRun> {};

TEST_P(Weka36Output, SummaryAndMatrixAreWekasToTheByteAndEveryClassFigureItsRounding) {
  const WekaRun r = GetParam();
  const std::string weka =
      read_file(std::string(FAULTBENCH_SOURCE_DIR "/tests/ml/weka36/") + r.file + ".txt");
  const Evaluation e = cross_validate(
      [&] { return make_classifier(r.algorithm); },
      read_arff(std::string(FAULTBENCH_SOURCE_DIR "/ml/data/") + r.data + ".arff"), 10, 1);
  const std::string ours = weka_evaluation_text(e, kWekaCrossValidationTitle);
  ASSERT_EQ(ours.rfind(kWekaCrossValidationTitle, 0), 0u);
  // From the first figure to the per-class table, and the matrix to the end.
  EXPECT_EQ(block(ours, "Correctly Classified", "=== Detailed"),
            block(weka, "Correctly Classified", "=== Detailed"));
  std::string matrix = block(weka, "=== Confusion Matrix ===", "");
  if (matrix.size() > 1 && matrix.ends_with("\n\n")) matrix.pop_back();  // Weka's CLI adds a line
  EXPECT_EQ(block(ours, "=== Confusion Matrix ===", ""), matrix);

  const std::vector<std::vector<double>> rows = weka36_details(weka);
  ASSERT_EQ(rows.size(), e.num_classes() + 1);
  for (std::size_t k = 0; k <= e.num_classes(); ++k) {
    SCOPED_TRACE(k < e.num_classes() ? e.class_names()[k] : "weighted average");
    const ClassStatistics s =
        k < e.num_classes() ? class_statistics(e, k) : weighted_class_statistics(e);
    const double figures[6] = {s.tp_rate, s.fp_rate,   s.precision,
                               s.recall,  s.f_measure, s.roc_area};
    for (int f = 0; f < 6; ++f) {
      // Weka 3.6 prints 0 for what Weka 3.8 leaves undefined: a class with no instance.
      if (std::isnan(figures[f]) && !std::isnan(rows[k][f])) {
        EXPECT_EQ(rows[k][f], 0.0) << "figure " << f;
        continue;
      }
      if (std::isnan(rows[k][f])) {
        EXPECT_TRUE(std::isnan(figures[f])) << "figure " << f;
        continue;
      }
      EXPECT_EQ(weka_decimal(figures[f], 3), weka_decimal(rows[k][f], 3)) << "figure " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    CrossValidation, Weka36Output,
    ::testing::Values(WekaRun{"j48-glass", "glass", "j48"}, WekaRun{"j48-vote", "vote", "j48"},
                      WekaRun{"j48-labor", "labor", "j48"}, WekaRun{"nb-glass", "glass", "nb"},
                      WekaRun{"nb-vote", "vote", "nb"}, WekaRun{"nb-labor", "labor", "nb"},
                      WekaRun{"logistic-glass", "glass", "logistic"},
                      WekaRun{"logistic-vote", "vote", "logistic"},
                      WekaRun{"logistic-labor", "labor", "logistic"}),
    [](const auto& info) {
      std::string name = info.param.file;
      for (char& c : name) c = c == '-' ? '_' : c;
      return name;
    });

// Weka's own curves: Weka 3.6.14's ThresholdCurve.getCurve over the predictions of its
// crossValidateModel (10 folds, Random(1)), each curve's ROC area by its getROCArea and its PRC
// area by Weka 3.8's getPRCArea loop over the curve's precision and recall (Weka 3.6 has no
// getPRCArea), and the curve's number of points; printed by a Java program against weka.jar.
struct WekaCurve {
  const char* data;
  const char* algorithm;
  std::size_t cls;
  double roc, prc;
  std::size_t points;
};

class Weka36Curve : public ::testing::TestWithParam<WekaCurve> {};

TEST_P(Weka36Curve, PointsAndAreasAreWekas) {
  const WekaCurve w = GetParam();
  const Evaluation e = cross_validate(
      [&] { return make_classifier(w.algorithm); },
      read_arff(std::string(FAULTBENCH_SOURCE_DIR "/ml/data/") + w.data + ".arff"), 10, 1);
  const std::vector<ThresholdPoint> curve = threshold_curve(e.predictions(), w.cls);
  EXPECT_EQ(curve.size(), w.points);
  EXPECT_NEAR(roc_area(curve), w.roc, 1e-12);
  EXPECT_NEAR(prc_area(curve), w.prc, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    CrossValidation, Weka36Curve,
    ::testing::Values(WekaCurve{"glass", "j48", 0, 0.805952380952381, 0.6672948349189409, 31},
                      WekaCurve{"glass", "j48", 1, 0.7679729214340199, 0.6057112101050298, 31},
                      WekaCurve{"glass", "j48", 2, 0.7663481636309346, 0.25124024721088395, 17},
                      WekaCurve{"glass", "j48", 4, 0.8716035208572522, 0.5752907528608463, 8},
                      WekaCurve{"glass", "j48", 6, 0.8691519105312209, 0.7383488940887811, 18},
                      WekaCurve{"glass", "nb", 0, 0.7083333333333334, 0.45891846872875497, 215},
                      WekaCurve{"glass", "nb", 4, 0.8411787217757367, 0.3466782935612747, 213},
                      WekaCurve{"glass", "nb", 5, 0.9848238482384823, 0.720152952624217, 215},
                      WekaCurve{"vote", "j48", 0, 0.9714530943463527, 0.9646342474474937, 51},
                      WekaCurve{"vote", "j48", 1, 0.9714308007847333, 0.9470045369570709, 53},
                      WekaCurve{"vote", "nb", 0, 0.9725566256465132, 0.9835873527549086, 414},
                      WekaCurve{"vote", "nb", 1, 0.9725566256465132, 0.957010243518298, 414}));

// Weka 3.8's table for J48 on glass: its column layout, "?" where a figure is undefined (the
// class with no instance), MCC per class from the confusion matrix.
TEST(WekaText, TheClassTableIsWeka38s) {
  const Evaluation e =
      cross_validate([] { return make_classifier("j48"); },
                     read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"), 10, 1);
  const std::string table = weka_class_details_text(e);
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "=== Detailed Accuracy By Class ===");
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line,
            "                 TP Rate  FP Rate  Precision  Recall   F-Measure  MCC      ROC Area  "
            "PRC Area  Class");
  std::getline(in, line);
  // build wind float: TP 50 of 70, FP 25 of 144: MCC (50*119 - 25*20) / sqrt(75*70*144*139).
  EXPECT_EQ(line.substr(0, 17 + 9 + 9 + 11 + 9 + 11),
            "                 0.714    0.174    0.667      0.714    0.690      ");
  EXPECT_EQ(line.substr(17 + 49, 9),
            java_fixed(5450.0 / std::sqrt(75.0 * 70 * 144 * 139), 3) + std::string(9 - 5, ' '));
  for (int i = 0; i < 3; ++i) std::getline(in, line);
  EXPECT_EQ(line,
            "                 ?        0.000    ?          ?        ?          ?        ?         ?"
            "         vehic wind non-float");
  while (std::getline(in, line) && line.rfind("Weighted Avg.", 0) != 0) {
  }
  EXPECT_EQ(line.substr(0, 17 + 9), "Weighted Avg.    0.668    ");
}

// ThresholdCurve on four instances worked by hand: class 0's probabilities 0.9 (positive), 0.6
// (negative), 0.6 (positive), 0.2 (negative). Above 0.9 nothing is positive.
TEST(ThresholdCurve, PointsAndAreasOfAHandWorkedExample) {
  const std::vector<Prediction> p = {
      {{0.9, 0.1}, 0, 1.0}, {{0.6, 0.4}, 1, 1.0}, {{0.6, 0.4}, 0, 1.0}, {{0.2, 0.8}, 1, 1.0}};
  const std::vector<ThresholdPoint> curve = threshold_curve(p, 0);
  ASSERT_EQ(curve.size(), 4u);
  const double expected[4][5] = {
      {0.2, 2, 0, 2, 0}, {0.6, 2, 0, 1, 1}, {0.9, 1, 1, 0, 2}, {0.9 + 1e-5, 0, 2, 0, 2}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(curve[i].threshold, expected[i][0]) << i;
    EXPECT_EQ(curve[i].true_positives, expected[i][1]) << i;
    EXPECT_EQ(curve[i].false_negatives, expected[i][2]) << i;
    EXPECT_EQ(curve[i].false_positives, expected[i][3]) << i;
    EXPECT_EQ(curve[i].true_negatives, expected[i][4]) << i;
  }
  // Positive 0.9 beats both negatives, positive 0.6 beats 0.2 and ties 0.6: (2 + 1.5) / 4.
  EXPECT_DOUBLE_EQ(roc_area(curve), 3.5 / 4.0);
  // Precision 1 while recall goes 0 -> 0.5 (threshold 0.9), 2/3 for 0.5 -> 1 (threshold 0.6).
  EXPECT_DOUBLE_EQ(prc_area(curve), 0.5 * 1.0 + 0.5 * (2.0 / 3.0));
  // No positive: both areas undefined.
  EXPECT_TRUE(std::isnan(roc_area(threshold_curve({{{0.3, 0.7}, 1, 1.0}}, 0))));
  EXPECT_TRUE(std::isnan(prc_area(threshold_curve({{{0.3, 0.7}, 1, 1.0}}, 0))));
  EXPECT_TRUE(std::isnan(roc_area(threshold_curve({}, 0))));
}

// Printed by Java 17: String.format("%.3f", x), which rounds the shortest decimal form of the
// double half-up (1.0005 is 1.000499999... in binary, yet Java prints 1.001).
TEST(JavaFixed, RoundsAsJava17Does) {
  const std::pair<double, const char*> java[] = {{0.0625, "0.063"},
                                                 {1.0005, "1.001"},
                                                 {0.1235, "0.124"},
                                                 {0.9995, "1.000"},
                                                 {-0.0004, "-0.000"},
                                                 {-0.0, "-0.000"},
                                                 {0.0, "0.000"},
                                                 {2.5e-7, "0.000"},
                                                 {123456.78951, "123456.790"},
                                                 {0.8065, "0.807"},
                                                 {0.7142857142857143, "0.714"},
                                                 {9.9996, "10.000"},
                                                 {1e21, "1000000000000000000000.000"}};
  for (const auto& [value, text] : java) EXPECT_EQ(java_fixed(value, 3), text) << value;
}

// Utils.doubleToString(value, width, decimals): the decimal point at a fixed column.
TEST(WekaAligned, PutsThePointInOneColumn) {
  EXPECT_EQ(weka_aligned(143, 12, 4), "    143     ");
  EXPECT_EQ(weka_aligned(66.8224299, 12, 4), "     66.8224");
  EXPECT_EQ(weka_aligned(0.55, 12, 4), "      0.55  ");
  EXPECT_EQ(weka_aligned(50, 2, 0), "50");
  EXPECT_EQ(weka_aligned(3, 2, 0), " 3");
  EXPECT_EQ(weka_aligned(123456, 3, 0), "123456");  // no room: as it is
}

}  // namespace
}  // namespace faultbench::ml
