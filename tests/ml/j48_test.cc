#include "ml/j48.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "ml/arff.h"
#include "ml/evaluation.h"
#include "ml/internal/c45.h"
#include "tests/ml/text_datasets.h"
#include "tests/scratch.h"

namespace faultbench::ml {
namespace {

using test_data::arff_text;

Dataset glass() { return read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"); }

// Weka 3.6's `java weka.classifiers.trees.J48 -t glass.arff` (default options -C 0.25 -M 2),
// the reference experiment's Table 3. A fact about C4.5 on this data set.
constexpr const char* kWekaGlassTree = R"(J48 pruned tree
------------------

Ba <= 0.27
|   Mg <= 2.41
|   |   K <= 0.03
|   |   |   Na <= 13.75: build wind non-float (3.0)
|   |   |   Na > 13.75: tableware (9.0)
|   |   K > 0.03
|   |   |   Na <= 13.49
|   |   |   |   RI <= 1.5241: containers (13.0/1.0)
|   |   |   |   RI > 1.5241: build wind non-float (3.0)
|   |   |   Na > 13.49: build wind non-float (7.0/1.0)
|   Mg > 2.41
|   |   Al <= 1.41
|   |   |   RI <= 1.51707
|   |   |   |   RI <= 1.51596: build wind float (3.0)
|   |   |   |   RI > 1.51596
|   |   |   |   |   Fe <= 0.12
|   |   |   |   |   |   Mg <= 3.54: vehic wind float (5.0)
|   |   |   |   |   |   Mg > 3.54
|   |   |   |   |   |   |   RI <= 1.51667: build wind non-float (2.0)
|   |   |   |   |   |   |   RI > 1.51667: vehic wind float (2.0)
|   |   |   |   |   Fe > 0.12: build wind non-float (2.0)
|   |   |   RI > 1.51707
|   |   |   |   K <= 0.23
|   |   |   |   |   Mg <= 3.34: build wind non-float (2.0)
|   |   |   |   |   Mg > 3.34
|   |   |   |   |   |   Si <= 72.64
|   |   |   |   |   |   |   Na <= 14.01: build wind float (14.0)
|   |   |   |   |   |   |   Na > 14.01
|   |   |   |   |   |   |   |   RI <= 1.52211
|   |   |   |   |   |   |   |   |   Na <= 14.32: vehic wind float (3.0)
|   |   |   |   |   |   |   |   |   Na > 14.32: build wind float (2.0)
|   |   |   |   |   |   |   |   RI > 1.52211: build wind float (3.0)
|   |   |   |   |   |   Si > 72.64: vehic wind float (3.0)
|   |   |   |   K > 0.23
|   |   |   |   |   Mg <= 3.75
|   |   |   |   |   |   Fe <= 0.14
|   |   |   |   |   |   |   RI <= 1.52043: build wind float (36.0)
|   |   |   |   |   |   |   RI > 1.52043: build wind non-float (2.0/1.0)
|   |   |   |   |   |   Fe > 0.14
|   |   |   |   |   |   |   Al <= 1.17: build wind non-float (5.0)
|   |   |   |   |   |   |   Al > 1.17: build wind float (6.0/1.0)
|   |   |   |   |   Mg > 3.75: build wind non-float (10.0)
|   |   Al > 1.41
|   |   |   Si <= 72.49
|   |   |   |   Ca <= 8.28: build wind non-float (6.0)
|   |   |   |   Ca > 8.28: vehic wind float (5.0/1.0)
|   |   |   Si > 72.49
|   |   |   |   RI <= 1.51732
|   |   |   |   |   Fe <= 0.22: build wind non-float (30.0/1.0)
|   |   |   |   |   Fe > 0.22
|   |   |   |   |   |   RI <= 1.51629: build wind float (2.0)
|   |   |   |   |   |   RI > 1.51629: build wind non-float (2.0)
|   |   |   |   RI > 1.51732
|   |   |   |   |   RI <= 1.51789: build wind float (3.0)
|   |   |   |   |   RI > 1.51789: build wind non-float (2.0)
Ba > 0.27
|   Si <= 70.16: build wind non-float (2.0/1.0)
|   Si > 70.16: headlamps (27.0/1.0)

Number of Leaves  : 	30

Size of the tree : 	59
)";

TEST(J48, GlassTreeIsWekasTree) {
  J48 j48;
  j48.train(glass());
  EXPECT_EQ(j48.num_leaves(), 30u);
  EXPECT_EQ(j48.tree_size(), 59u);
  EXPECT_EQ(j48.to_string(), kWekaGlassTree);
}

TEST(J48, GlassLeavesCarryTheirPathsClassesAndCounts) {
  J48 j48;
  j48.train(glass());
  const auto leaves = j48.leaves();
  ASSERT_EQ(leaves.size(), 30u);
  const TreeLeaf& first = leaves[0];
  ASSERT_EQ(first.conditions.size(), 4u);
  EXPECT_EQ(first.conditions[0].text(), "Ba <= 0.27");
  EXPECT_EQ(first.conditions[1].text(), "Mg <= 2.41");
  EXPECT_EQ(first.conditions[3].text(), "Na <= 13.75");
  EXPECT_EQ(first.conditions[0].attribute, 7u);
  EXPECT_EQ(first.conditions[0].op, TreeCondition::Op::kLessOrEqual);
  EXPECT_EQ(first.conditions[0].threshold, 0.27);
  EXPECT_EQ(first.class_name, "build wind non-float");
  EXPECT_EQ(first.weight, 3.0);
  const TreeLeaf& last = leaves.back();
  EXPECT_EQ(last.class_name, "headlamps");
  EXPECT_EQ(last.weight, 27.0);
  EXPECT_EQ(last.errors, 1.0);
  double total = 0;
  for (const auto& l : leaves) total += l.weight;
  EXPECT_DOUBLE_EQ(total, 214.0);
}

// Quinlan's weather data (C4.5 book, chapter 1): gain ratio picks outlook, then humidity under
// sunny (split at 70, an actual value), windy under rain. Worked by hand.
constexpr const char* kWeather = R"(@relation weather
@attribute outlook {sunny, overcast, rainy}
@attribute temperature numeric
@attribute humidity numeric
@attribute windy {TRUE, FALSE}
@attribute play {yes, no}
@data
sunny,85,85,FALSE,no
sunny,80,90,TRUE,no
overcast,83,86,FALSE,yes
rainy,70,96,FALSE,yes
rainy,68,80,FALSE,yes
rainy,65,70,TRUE,no
overcast,64,65,TRUE,yes
sunny,72,95,FALSE,no
sunny,69,70,FALSE,yes
rainy,75,80,FALSE,yes
sunny,75,70,TRUE,yes
overcast,72,90,TRUE,yes
overcast,81,75,FALSE,yes
rainy,71,91,TRUE,no
)";

TEST(J48, WeatherTreeIsQuinlans) {
  J48 j48;
  j48.train(arff_text(kWeather));
  EXPECT_EQ(j48.to_string(), R"(J48 pruned tree
------------------

outlook = sunny
|   humidity <= 75: yes (2.0)
|   humidity > 75: no (3.0)
outlook = overcast: yes (4.0)
outlook = rainy
|   windy = TRUE: no (2.0)
|   windy = FALSE: yes (3.0)

Number of Leaves  : 	5

Size of the tree : 	8
)");
}

// Missing values go down every branch as fractional instances: the row with outlook missing
// counts 5/13 under sunny, 3/13 under overcast and 5/13 under rainy (Quinlan's section 3.3),
// and a row to classify with outlook missing gets the branches' distributions so weighted.
TEST(J48, MissingValuesAreFractionalInstances) {
  std::string text = kWeather;
  text.replace(text.find("overcast,83,86"), 8, 1, '?');  // C4.5 book's example: row 3 unknown
  J48 j48;
  j48.train(arff_text(text));
  const auto leaves = j48.leaves();
  ASSERT_FALSE(leaves.empty());
  EXPECT_EQ(leaves[0].conditions[0].text(), "outlook = sunny");
  double total = 0;
  for (const auto& l : leaves) total += l.weight;
  EXPECT_NEAR(total, 14.0, 1e-9);
  // Under overcast: 3 known yes plus 3/13 of the unknown (a yes).
  bool found = false;
  for (const auto& l : leaves) {
    if (l.conditions.size() == 1 && l.conditions[0].value_name == "overcast") {
      EXPECT_NEAR(l.weight, 3.0 + 3.0 / 13.0, 1e-9);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  const auto d = j48.distribution({kMissing, 70, 70, 0, kMissing});
  EXPECT_NEAR(d[0] + d[1], 1.0, 1e-12);
  EXPECT_GT(d[0], 0.0);
  EXPECT_GT(d[1], 0.0);
}

TEST(J48, TooFewInstancesGiveALeaf) {
  J48 j48;
  j48.train(
      arff_text("@relation r\n@attribute x numeric\n@attribute c {a,b}\n@data\n1,a\n2,b\n3,a\n"));
  EXPECT_EQ(j48.num_leaves(), 1u);
  EXPECT_EQ(j48.to_string(),
            "J48 pruned tree\n------------------\n: a (3.0/1.0)\n\nNumber of Leaves  : \t1\n\n"
            "Size of the tree : \t1\n");
  const auto d = j48.distribution({5, kMissing});
  EXPECT_DOUBLE_EQ(d[0], 2.0 / 3.0);
}

// Two values 9e-16 apart (features averaged in another order): Weka's tolerant comparison would
// put the threshold on the smaller one, below this node's left rows, and split nothing for ever.
TEST(J48, ValuesCloserThanWekasToleranceStillSplit) {
  J48 j48;
  j48.train(arff_text(
      "@relation r\n@attribute y numeric\n@attribute x numeric\n@attribute c {A,B,C}\n@data\n"
      "0,-0.030260419845581588,C\n0,-0.030260419845581588,C\n0,-0.030260419845581588,C\n"
      "1,-0.030260419845580699,A\n1,-0.030260419845580699,A\n"
      "1,-0.030190038681030096,B\n1,-0.030190038681030096,B\n1,-0.030190038681030096,B\n"));
  EXPECT_EQ(j48.num_leaves(), 3u);
  EXPECT_EQ(j48.predict({1, -0.030260419845580699, kMissing}), 0u);
  EXPECT_EQ(j48.predict({1, -0.030190038681030096, kMissing}), 1u);
  EXPECT_EQ(j48.predict({0, -0.030260419845581588, kMissing}), 2u);
}

TEST(J48, SavedModelPredictsIdentically) {
  const Dataset g = glass();
  J48 j48;
  j48.train(g);
  const std::string path = test_scratch::scratch_path("glass_j48.model");
  j48.save(path);
  const auto loaded = load_classifier(path);
  ASSERT_EQ(loaded->algorithm(), "j48");
  EXPECT_EQ(dynamic_cast<const J48&>(*loaded).to_string(), j48.to_string());
  for (std::size_t i = 0; i < g.num_rows(); ++i) {
    EXPECT_EQ(loaded->distribution(g.rows[i]), j48.distribution(g.rows[i]));
  }
}

TEST(J48, ModelOfAnUnknownAlgorithmNamesTheFile) {
  const std::string path = test_scratch::scratch_path("c45.model");
  std::ofstream(path) << "faultbench-ml-model 1 c45\n";
  try {
    load_classifier(path);
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":1: unknown algorithm 'c45'", 0), 0u) << e.what();
  }
}

TEST(J48, CorruptModelFileNamesFileAndLine) {
  const std::string path = test_scratch::scratch_path("bad.model");
  std::ofstream(path) << "faultbench-ml-model 1 j48\nclass_index 0\nheader_lines 1\n@relation x\n";
  try {
    load_classifier(path);
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":4: no @data section");
  }
}

TEST(C45, PessimisticErrorsMatchWeka) {
  // Stats.addErrs(6, 0, 0.25) = 6 (1 - 0.25^(1/6)) and the normal quantile at 0.75.
  EXPECT_NEAR(internal::add_errs(6, 0, 0.25), 6 * (1 - std::pow(0.25, 1.0 / 6)), 1e-12);
  EXPECT_NEAR(internal::normal_inverse(0.75), 0.6744897501960817, 1e-14);
  EXPECT_NEAR(internal::normal_inverse(0.025), -1.959963984540054, 1e-12);
  EXPECT_EQ(internal::add_errs(2, 2, 0.25), 0.0);
}

TEST(WekaDecimal, RoundsAndDropsTrailingZeros) {
  EXPECT_EQ(weka_decimal(0.27, 6), "0.27");
  EXPECT_EQ(weka_decimal(1.51707, 6), "1.51707");
  EXPECT_EQ(weka_decimal(75.0, 6), "75");
  EXPECT_EQ(weka_decimal(-0.0000004, 6), "0");
  EXPECT_EQ(weka_decimal(-2.5, 6), "-2.5");
  EXPECT_EQ(weka_decimal(0.0012345678, 6), "0.001235");
}

}  // namespace
}  // namespace faultbench::ml

namespace faultbench::ml {
namespace {

// Weka 3.6 on the UCI voting records (nominal attributes, many missing values): the counts at
// the leaves are fractional instances. `J48 -t vote.arff -x 10 -s 1`.
TEST(J48, VoteTreeWithMissingValuesIsWekas) {
  J48 j48;
  j48.train(read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/vote.arff"));
  EXPECT_EQ(j48.to_string(), R"(J48 pruned tree
------------------

physician-fee-freeze = n: democrat (253.41/3.75)
physician-fee-freeze = y
|   synfuels-corporation-cutback = n: republican (145.71/4.0)
|   synfuels-corporation-cutback = y
|   |   mx-missile = n
|   |   |   adoption-of-the-budget-resolution = n: republican (22.61/3.32)
|   |   |   adoption-of-the-budget-resolution = y
|   |   |   |   anti-satellite-test-ban = n: democrat (5.04/0.02)
|   |   |   |   anti-satellite-test-ban = y: republican (2.21)
|   |   mx-missile = y: democrat (6.03/1.03)

Number of Leaves  : 	6

Size of the tree : 	11
)");
}

// Weka 3.6 on the UCI labour relations (numeric and nominal, a third of the values missing).
TEST(J48, LaborTreeWithMissingValuesIsWekas) {
  J48 j48;
  j48.train(read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/labor.arff"));
  EXPECT_EQ(j48.to_string(), R"(J48 pruned tree
------------------

wage-increase-first-year <= 2.5: bad (15.27/2.27)
wage-increase-first-year > 2.5
|   statutory-holidays <= 10: bad (10.77/4.77)
|   statutory-holidays > 10: good (30.96/1.0)

Number of Leaves  : 	3

Size of the tree : 	5
)");
}

}  // namespace
}  // namespace faultbench::ml

namespace faultbench::ml {
namespace {

// Weka 3.6 `J48 -S` (no subtree raising) on labour: raising is what keeps the default's third
// leaf, so without it the tree is Weka's two-leaf one.
TEST(J48, WithoutSubtreeRaisingLaborTreeIsWekas) {
  J48Options o;
  o.subtree_raising = false;
  J48 j48(o);
  j48.train(read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/labor.arff"));
  EXPECT_EQ(j48.to_string(), R"(J48 pruned tree
------------------

wage-increase-first-year <= 2.5: bad (15.27/2.27)
wage-increase-first-year > 2.5: good (41.73/7.0)

Number of Leaves  : 	2

Size of the tree : 	3
)");
}

// Weka 3.6 `J48 -C 0.1 -M 5 -x 10 -s 1` on the voting records: 5 leaves, size 9, 416 correct.
TEST(J48, ConfidenceAndMinimumLeafSizeAreWekas) {
  J48Options o;
  o.confidence = 0.1;
  o.min_num_obj = 5;
  const Dataset vote = read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/vote.arff");
  J48 j48(o);
  j48.train(vote);
  EXPECT_EQ(j48.num_leaves(), 5u);
  EXPECT_EQ(j48.tree_size(), 9u);
  const Evaluation e = cross_validate([&] { return std::make_unique<J48>(o); }, vote, 10, 1);
  EXPECT_EQ(e.correct(), 416.0);
  EXPECT_NEAR(e.kappa(), 0.908, 5e-5);
  EXPECT_NEAR(e.root_relative_squared_error_pct(), 39.0424, 5e-5);
}

}  // namespace
}  // namespace faultbench::ml
