#pragma once
// The knowledge tier's ontology files, parsed and reasoned over once and shared. Every
// knowledge-tier diagnoser built from a model bundle starts from a copy of this knowledge base
// (the files' asserted graph, its rules compiled and its closure materialised) rather than
// parsing the files and materialising again: a campaign builds two such diagnosers per run, and
// a learned tree's rules run to megabytes of Turtle. A campaign's parallel runs share one bundle,
// so access is locked.

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "kb/reasoner.h"
#include "kb/store.h"
#include "kb/swrl.h"

namespace faultbench::diagnosis {

class ParsedOntology {
 public:
  // The knowledge base before any tick: the files' asserted graph, read in order
  // (kb::read_rdf_file), the terms the rules and the reasoner intern, and the inferred graph of
  // the enabled SWRL rules (the tree's evaluated edge by edge, internal/chained_tree_rules.h)
  // and OWL 2 RL over it. Copy `store`, then the reasoner onto the copy (kb::Reasoner's copy).
  struct Knowledge {
    kb::Store store;
    std::unique_ptr<const kb::Reasoner> reasoner;  // over `store`, materialised
    // What the rules say of themselves, for the diagnosers: the predicates some rule's body
    // names (only those features enter a tick's graph), and each tree rule's share of correct
    // training rows at its leaf, by label (from Weka's "(weight)" or "(weight/errors)" in its
    // comment).
    std::set<kb::TermId> read_by_rules;
    std::map<std::string, double> leaf_accuracy;
  };
  struct Parsed {
    std::shared_ptr<const std::vector<kb::SwrlRule>> rules;  // kb::read_swrl_rules of the files
    std::shared_ptr<const Knowledge> knowledge;
  };
  // `files` parsed and reasoned over: on the first call, and again only when called with
  // another list. Throws what the parsers and the reasoner throw.
  Parsed get(const std::vector<std::string>& files);

 private:
  std::mutex mutex_;
  std::vector<std::string> files_;
  Parsed parsed_;
};

}  // namespace faultbench::diagnosis
