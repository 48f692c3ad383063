#include "experiments/glass_experiment.h"

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "base/stopwatch.h"
#include "diagnosis/tree_to_rules.h"
#include "experiments/glass_ontology.h"
#include "kb/reasoner.h"
#include "kb/swrl.h"
#include "kb/tree_rules.h"
#include "ml/j48.h"

namespace faultbench::experiments {

namespace {

using base::seconds_since;
using Clock = std::chrono::steady_clock;

}  // namespace

GlassRun classify_glass(const ml::Dataset& data, kb::Store& store) {
  GlassRun run;
  run.instances = data.num_rows();

  auto start = Clock::now();
  ml::J48 tree;
  tree.train(data);
  run.seconds.train = seconds_since(start);
  const std::vector<std::string>& labels = data.class_attribute().values;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    const std::size_t predicted = tree.predict(data.rows[i]);
    run.tree_classes.push_back(labels[predicted]);
    if (data.class_of(i) == static_cast<int>(predicted)) ++run.tree_correct;
  }

  // The rules go into the ontology as SWRL and the reasoner takes them from there, as it would
  // from a file Protégé saved.
  start = Clock::now();
  const std::vector<kb::SwrlRule> generated =
      kb::rules_from_tree(store, diagnosis::decision_paths(tree), glass_rule_options());
  kb::write_swrl_rules(store, kb::Graph::kAsserted, generated, kGlassNs);
  const std::vector<kb::SwrlRule> rules = kb::read_swrl_rules(store, kb::Graph::kAsserted);
  run.seconds.generate_rules = seconds_since(start);
  run.rules = rules.size();
  for (const kb::SwrlRule& r : rules) {
    run.rules_text.push_back(kb::to_protege_syntax(r.rule, store.dictionary()));
  }

  start = Clock::now();
  add_glass_ontology(store, kb::Graph::kAsserted, data);
  const std::vector<kb::TermId> individuals = populate_glass(store, kb::Graph::kAsserted, data);
  run.seconds.populate = seconds_since(start);

  start = Clock::now();
  kb::Reasoner reasoner(store);
  reasoner.add_rules(kb::enabled_rules(rules));
  run.inferred = reasoner.materialise().inferred;
  run.seconds.reason = seconds_since(start);

  start = Clock::now();
  const kb::TermId type =
      store.intern(kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  std::map<kb::TermId, std::string> class_value;  // glass class -> class value
  for (const std::string& value : labels) {
    class_value.emplace(store.intern(kb::Term::iri(glass_class_iri(value))), value);
  }
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    std::string found;
    for (kb::Graph g : kb::kAllGraphs) {
      for (const kb::Triple& t : store.match(g, {individuals[i], type, kb::kAnyTerm})) {
        const auto known = class_value.find(t.o);
        if (known == class_value.end()) continue;
        if (!found.empty()) found += '|';
        found += known->second;
      }
    }
    run.kb_classes.push_back(found);
    if (found == run.tree_classes[i]) ++run.agreement;
  }
  run.seconds.read_back = seconds_since(start);
  return run;
}

}  // namespace faultbench::experiments
