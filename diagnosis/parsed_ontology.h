#pragma once
// The knowledge tier's ontology files, parsed once and shared. Every knowledge-tier diagnoser
// built from a model bundle starts from a copy of this asserted graph and its SWRL rules rather
// than parsing the files again: a campaign builds two such diagnosers per run, and a learned
// tree's rules run to megabytes of Turtle. A campaign's parallel runs share one bundle, so
// access is locked.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kb/swrl.h"

namespace faultbench::kb {
class Store;
}

namespace faultbench::diagnosis {

class ParsedOntology {
 public:
  struct Parsed {
    // The asserted graph of the files, read in order (kb::read_rdf_file), then the SWRL rules
    // read from it (kb::read_swrl_rules, which may intern terms: they are in the store).
    std::shared_ptr<const kb::Store> store;
    std::shared_ptr<const std::vector<kb::SwrlRule>> rules;
  };
  // `files` parsed: on the first call, and again only when called with another list. Throws
  // what the parsers throw.
  Parsed get(const std::vector<std::string>& files);

 private:
  std::mutex mutex_;
  std::vector<std::string> files_;
  Parsed parsed_;
};

}  // namespace faultbench::diagnosis
