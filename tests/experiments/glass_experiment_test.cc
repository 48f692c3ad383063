#include "experiments/glass_experiment.h"

#include <gtest/gtest.h>

#include <string>

#include "experiments/glass_ontology.h"
#include "kb/reasoner.h"
#include "kb/swrl.h"
#include "ml/arff.h"
#include "ml/j48.h"

namespace faultbench::experiments {
namespace {

ml::Dataset glass() { return ml::read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"); }

// Experiment One's check: the knowledge base classifies every glass sample as the tree does.
TEST(GlassExperiment, TheKnowledgeBaseAgreesWithTheTreeOnAll214Samples) {
  kb::Store store;
  const GlassRun run = classify_glass(glass(), store);
  EXPECT_EQ(run.instances, 214u);
  ml::J48 tree;
  tree.train(glass());
  EXPECT_EQ(run.rules, tree.num_leaves());
  ASSERT_EQ(run.kb_classes.size(), 214u);
  for (std::size_t i = 0; i < run.instances; ++i) {
    EXPECT_EQ(run.kb_classes[i], run.tree_classes[i]) << "glass_" << i + 1;
  }
  EXPECT_EQ(run.agreement, 214u);
  // Weka 3.6 `J48 -t glass.arff -no-cv`, error on training data: 206 of 214 (96.2617 %) correct.
  EXPECT_EQ(run.tree_correct, 206u);
  EXPECT_GT(run.inferred, 0u);
}

TEST(GlassExperiment, RulesAreInTheOntologyAndPrintAsProtegeShowsThem) {
  kb::Store store;
  const GlassRun run = classify_glass(glass(), store);
  EXPECT_EQ(kb::read_swrl_rules(store, kb::Graph::kAsserted).size(), run.rules);
  ASSERT_FALSE(run.rules_text.empty());
  // Weka's glass tree's first leaf: Ba <= 0.27, Mg <= 2.41, K <= 0.03, Na <= 13.75 ->
  // build wind non-float (3.0).
  EXPECT_EQ(run.rules_text[0].rfind("has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ "
                                    "has_Mg(?x, ?mg) ^ swrlb:lessThanOrEqual(?mg, 2.41)",
                                    0),
            0u)
      << run.rules_text[0];
}

TEST(GlassExperiment, TheInferredClassIsExplainedByItsRule) {
  kb::Store store;
  const GlassRun run = classify_glass(glass(), store);
  // Reason again to ask for an explanation of one sample's class.
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(kb::read_swrl_rules(store, kb::Graph::kAsserted)));
  reasoner.materialise();
  const kb::TermId sample =
      *store.dictionary().find(kb::Term::iri(std::string(kGlassNs) + "glass_1"));
  const kb::TermId type =
      *store.dictionary().find(kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  const kb::TermId cls =
      *store.dictionary().find(kb::Term::iri(glass_class_iri(run.kb_classes[0])));
  const kb::Explanation* why = reasoner.explain({sample, type, cls});
  ASSERT_NE(why, nullptr);
  EXPECT_EQ(why->rule.rfind("rule_", 0), 0u) << why->rule;
  for (const kb::Triple& premise : why->premises) EXPECT_EQ(premise.s, sample);
}

}  // namespace
}  // namespace faultbench::experiments
