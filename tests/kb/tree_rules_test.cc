#include "kb/tree_rules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "base/error.h"
#include "kb/rdf_io.h"

namespace faultbench::kb {
namespace {

using Op = PathCondition::Op;

const TreeRuleOptions kGlass{"http://example.org/glass#", "has_", "rule_", kXsdFloat, ""};

// A hand-made tree of three leaves, one attribute tested twice on a path, one nominal test.
std::vector<DecisionPath> hand_made_tree() {
  return {
      {{{"Ba", Op::kLessOrEqual, 0.27, ""},
        {"Mg", Op::kLessOrEqual, 2.41, ""},
        {"Ba", Op::kGreater, 0.2, ""}},
       "tableware",
       9.0,
       1.0},
      {{{"Ba", Op::kLessOrEqual, 0.27, ""}, {"Mg", Op::kGreater, 2.41, ""}},
       "build wind float",
       70.0,
       0.0},
      {{{"Ba", Op::kGreater, 0.27, ""}, {"finish", Op::kEquals, 0.0, "matt"}},
       "headlamps",
       2.0 / 3.0,
       0.0},
  };
}

TEST(TreeRules, OneRulePerLeafInProtegeSyntax) {
  Store store;
  const std::vector<SwrlRule> rules = rules_from_tree(store, hand_made_tree(), kGlass);
  ASSERT_EQ(rules.size(), 3u);
  EXPECT_EQ(to_protege_syntax(rules[0].rule, store.dictionary()),
            "has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ has_Mg(?x, ?mg) ^ "
            "swrlb:lessThanOrEqual(?mg, 2.41) ^ swrlb:greaterThan(?ba, 0.2) -> tableware(?x)");
  EXPECT_EQ(to_protege_syntax(rules[1].rule, store.dictionary()),
            "has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ has_Mg(?x, ?mg) ^ "
            "swrlb:greaterThan(?mg, 2.41) -> build_wind_float(?x)");
  EXPECT_EQ(to_protege_syntax(rules[2].rule, store.dictionary()),
            "has_Ba(?x, ?ba) ^ swrlb:greaterThan(?ba, 0.27) ^ has_finish(?x, ?finish) ^ "
            "swrlb:equal(?finish, \"matt\") -> headlamps(?x)");
}

TEST(TreeRules, NamesRulesAndKeepsTheLeafCountsAsWekaPrintsThem) {
  Store store;
  const std::vector<SwrlRule> rules = rules_from_tree(store, hand_made_tree(), kGlass);
  EXPECT_TRUE(rules[0].iri.empty());  // a blank node, as Protégé writes rules
  EXPECT_EQ(rules[0].label, "rule_1");
  EXPECT_EQ(rules[0].rule.name, "rule_1");
  EXPECT_EQ(rules[0].comment, "(9.0/1.0)");
  EXPECT_EQ(rules[1].comment, "(70.0)");
  EXPECT_EQ(rules[2].comment, "(0.67)");
  EXPECT_TRUE(rules[0].enabled);
  // Attribute Ba repeats on the first path: one variable for it.
  EXPECT_EQ(rules[0].rule.variable_names, (std::vector<std::string>{"x", "ba", "mg"}));
  EXPECT_EQ(rules[0].rule.body.size(), 2u);
  EXPECT_EQ(rules[0].rule.builtins.size(), 3u);
  const Term& limit = store.dictionary().term(rules[0].rule.builtins[0].args[1].constant);
  EXPECT_EQ(limit, Term::literal("0.27", kXsdFloat));
}

TEST(TreeRules, ReadsEachLeafsAccuracyBackFromItsRulesComment) {
  Store store;
  const std::vector<SwrlRule> rules = rules_from_tree(store, hand_made_tree(), kGlass);
  ASSERT_TRUE(leaf_accuracy(rules[0].comment).has_value());
  EXPECT_DOUBLE_EQ(*leaf_accuracy(rules[0].comment), 1.0 - 1.0 / 9.0);  // (9.0/1.0)
  EXPECT_EQ(leaf_accuracy(rules[1].comment), 1.0);                      // (70.0)
  EXPECT_EQ(leaf_accuracy("(0.0)"), std::nullopt);                      // no weight, no share of it
  EXPECT_EQ(leaf_accuracy("an expert's note"), std::nullopt);
  EXPECT_EQ(leaf_accuracy("(2.0/3.0)"), 0.0);  // more errors than weight cannot be below 0
}

TEST(TreeRules, SurvivesARoundTripThroughTheStore) {
  Store store;
  const std::vector<SwrlRule> rules = rules_from_tree(store, hand_made_tree(), kGlass);
  write_swrl_rules(store, Graph::kAsserted, rules, kGlass.ns);
  const std::string turtle = write_rdf_string(store, Graph::kAsserted, RdfSyntax::kTurtle);
  Store other;
  read_rdf_string(other, Graph::kAsserted, turtle, RdfSyntax::kTurtle, "rules.ttl", kGlass.ns);
  const std::vector<SwrlRule> back = read_swrl_rules(other, Graph::kAsserted);
  ASSERT_EQ(back.size(), rules.size());
  for (std::size_t i = 0; i < rules.size(); ++i) {
    EXPECT_EQ(back[i].comment, rules[i].comment);
    EXPECT_EQ(to_protege_syntax(back[i].rule, other.dictionary()),
              to_protege_syntax(rules[i].rule, store.dictionary()));
  }
}

TEST(TreeRules, WritesNumbersThatReadBackAsTheSameDouble) {
  for (double v : {0.27, 1.51761, 1e-05, 0.1 + 0.2, 72.61, 3.0, 0.0, -2.5e300}) {
    const Term t = number_literal(v, kXsdFloat);
    ASSERT_TRUE(numeric_value(t).has_value()) << t.value;
    EXPECT_EQ(*numeric_value(t), v) << t.value;
  }
  EXPECT_EQ(number_literal(0.27, kXsdFloat).value, "0.27");
  EXPECT_EQ(number_literal(13.0, kXsdFloat).value, "13.0");
  EXPECT_EQ(number_literal(0.0, kXsdFloat).value, "0.0");
  EXPECT_EQ(number_literal(0.1 + 0.2, kXsdDouble).value, "0.30000000000000004");
  EXPECT_EQ(number_literal(-INFINITY, kXsdDouble).value, "-INF");
}

TEST(TreeRules, AOneLeafTreeNeedsASubjectClass) {
  Store store;
  const std::vector<DecisionPath> single = {{{}, "yes", 14.0, 5.0}};
  EXPECT_THROW(rules_from_tree(store, single, kGlass), base::InputError);
  TreeRuleOptions options = kGlass;
  options.subject_class = kGlass.ns + "Day";
  const std::vector<SwrlRule> rules = rules_from_tree(store, single, options);
  EXPECT_EQ(to_protege_syntax(rules[0].rule, store.dictionary()), "Day(?x) -> yes(?x)");
}

}  // namespace
}  // namespace faultbench::kb
