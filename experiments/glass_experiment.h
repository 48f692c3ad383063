#pragma once
// Experiment One end to end, with no human step: train J48 on the glass data, turn its leaves
// into SWRL rules in the glass ontology, populate the ontology with every sample, reason, and
// read each sample's glass type back from its inferred class.

#include <cstddef>
#include <string>
#include <vector>

#include "kb/store.h"
#include "ml/dataset.h"

namespace faultbench::experiments {

// Wall-clock seconds of each step of one run.
struct GlassSeconds {
  double train = 0.0;           // J48 on the data set
  double generate_rules = 0.0;  // leaves -> SWRL rules written into the ontology and read back
  double populate = 0.0;        // the ontology (T, A) and one individual per sample (I)
  double reason = 0.0;          // materialisation: OWL 2 RL and the SWRL rules
  double read_back = 0.0;       // each individual's most specific inferred glass class
};

// What one run found.
struct GlassRun {
  std::size_t instances = 0;
  std::size_t agreement = 0;              // instances whose inferred class is the tree's prediction
  std::size_t tree_correct = 0;           // instances the tree itself classifies as recorded
  std::size_t rules = 0;                  // SWRL rules, one per leaf
  std::size_t inferred = 0;               // triples the reasoner added
  std::vector<std::string> tree_classes;  // per instance: the tree's prediction (class value)
  // Per instance: the inferred glass class (class value), "" when none was inferred, the values
  // joined by '|' when several were.
  std::vector<std::string> kb_classes;
  std::vector<std::string> rules_text;  // each rule in Protégé's syntax
  GlassSeconds seconds;
};

// Runs Experiment One on `data` (the class its last attribute), leaving the populated ontology
// with its rules in the asserted graph of `store` and the reasoner's conclusions in its inferred
// graph. The most specific class of an individual is the one of its types that is a value of
// the class attribute (the leaves of the glass hierarchy). Throws base::InputError when the
// data cannot train the tree.
GlassRun classify_glass(const ml::Dataset& data, kb::Store& store);

}  // namespace faultbench::experiments
