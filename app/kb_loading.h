#pragma once
// An ontology as `kb reason`, `kb check`, `kb explain` and `kb query` read it: the file with the
// ontologies it imports (through catalog-v001.xml), its SWRL rules, and the closure under OWL 2
// RL and those rules. Warnings about what is left out go to stderr.

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "kb/ontology_catalog.h"
#include "kb/owl_rl_profile.h"
#include "kb/reasoner.h"
#include "kb/store.h"
#include "kb/swrl.h"

namespace faultbench::app {

// A triple in N-Triples notation, with its closing " .".
std::string triple_text(const kb::Store& store, const kb::Triple& t);
// A triple as a JSON array of its three terms in N-Triples notation.
nlohmann::json triple_json(const kb::Store& store, const kb::Triple& t);

// An ontology loaded with its SWRL rules and materialised.
struct ReasonedOntology {
  kb::Store store;
  kb::OntologyClosure closure;  // the file and the ontologies it imports
  std::vector<kb::SwrlRule> rules;
  std::vector<std::string> rules_left_out;    // the errors of the rules that could not be read
  std::vector<kb::UnappliedAxiom> unapplied;  // axioms the reasoner does not apply
  std::unique_ptr<kb::Reasoner> reasoner;
  kb::MaterialiseStats stats;
  double seconds = 0.0;  // of the materialisation
};

// Reads `file` and its imports into the asserted graph and materialises; warns on stderr of
// each rule left out, each axiom not applied and each import no catalog resolves. Throws
// base::InputError naming the file for one that cannot be read.
std::unique_ptr<ReasonedOntology> load_and_reason(const std::string& file);

}  // namespace faultbench::app
