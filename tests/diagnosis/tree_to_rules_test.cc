#include "diagnosis/tree_to_rules.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kb/term.h"
#include "ml/arff.h"

namespace faultbench::diagnosis {
namespace {

ml::Dataset glass() { return ml::read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"); }

bool holds(const kb::PathCondition& c, const ml::Dataset& data, std::size_t row) {
  for (std::size_t a = 0; a < data.num_attributes(); ++a) {
    if (data.attributes[a].name != c.attribute) continue;
    const double v = data.rows[row][a];
    switch (c.op) {
      case kb::PathCondition::Op::kLessOrEqual:
        return v <= c.threshold;
      case kb::PathCondition::Op::kGreater:
        return v > c.threshold;
      case kb::PathCondition::Op::kEquals:
        return data.attributes[a].values.at(static_cast<std::size_t>(v)) == c.value;
    }
  }
  ADD_FAILURE() << "no attribute " << c.attribute;
  return false;
}

TEST(TreeToRules, OnePathPerLeafWithTheLeafsCounts) {
  ml::J48 tree;
  tree.train(glass());
  const std::vector<kb::DecisionPath> paths = decision_paths(tree);
  const std::vector<ml::TreeLeaf> leaves = tree.leaves();
  ASSERT_EQ(paths.size(), tree.num_leaves());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    EXPECT_EQ(paths[i].class_name, leaves[i].class_name);
    EXPECT_EQ(paths[i].weight, leaves[i].weight);
    EXPECT_EQ(paths[i].errors, leaves[i].errors);
    ASSERT_EQ(paths[i].conditions.size(), leaves[i].conditions.size());
  }
  // Weka's glass tree starts with Ba <= 0.27 on its first leaf's path.
  EXPECT_EQ(paths[0].conditions[0].attribute, "Ba");
  EXPECT_EQ(paths[0].conditions[0].op, kb::PathCondition::Op::kLessOrEqual);
  EXPECT_EQ(paths[0].conditions[0].threshold, 0.27);
}

TEST(TreeToRules, EachSampleFollowsExactlyOnePathToTheTreesPrediction) {
  const ml::Dataset data = glass();
  ml::J48 tree;
  tree.train(data);
  const std::vector<kb::DecisionPath> paths = decision_paths(tree);
  for (std::size_t row = 0; row < data.num_rows(); ++row) {
    std::vector<std::string> reached;
    for (const kb::DecisionPath& p : paths) {
      bool all = true;
      for (const kb::PathCondition& c : p.conditions) all = all && holds(c, data, row);
      if (all) reached.push_back(p.class_name);
    }
    ASSERT_EQ(reached.size(), 1u) << "row " << row;
    EXPECT_EQ(reached[0], data.class_attribute().values[tree.predict(data.rows[row])])
        << "row " << row;
  }
}

// The data values and thresholds are written as xsd:float literals. A reasoner may read them as
// doubles (kb::numeric_value does) or, as Pellet does, round them to floats: each comparison the
// tree makes must come out the same either way.
TEST(TreeToRules, ThresholdLiteralsCompareAsTheTreeDoesReadAsDoubleOrAsFloat) {
  const ml::Dataset data = glass();
  ml::J48 tree;
  tree.train(data);
  std::size_t comparisons = 0;
  for (const kb::DecisionPath& p : decision_paths(tree)) {
    for (const kb::PathCondition& c : p.conditions) {
      std::size_t a = 0;
      while (data.attributes[a].name != c.attribute) ++a;
      const double t = *kb::numeric_value(kb::number_literal(c.threshold, kb::kXsdFloat));
      ASSERT_EQ(t, c.threshold);
      for (std::size_t row = 0; row < data.num_rows(); ++row) {
        const double v = data.rows[row][a];
        const double read = *kb::numeric_value(kb::number_literal(v, kb::kXsdFloat));
        EXPECT_EQ(read <= t, v <= c.threshold) << c.attribute << " " << v;
        EXPECT_EQ(static_cast<float>(read) <= static_cast<float>(t), v <= c.threshold)
            << c.attribute << " " << v << " as float";
        ++comparisons;
      }
    }
  }
  EXPECT_GT(comparisons, 1000u);
}

}  // namespace
}  // namespace faultbench::diagnosis
