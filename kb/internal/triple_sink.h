#pragma once
// What both RDF readers hand their triples to: it interns terms, gives each document blank
// label one fresh store blank node, and counts the triples added.

#include <cstddef>
#include <string>
#include <unordered_map>

#include "kb/store.h"

namespace faultbench::kb::internal {

class TripleSink {
 public:
  TripleSink(Store& store, Graph graph) : store_(store), graph_(graph) {}
  // The store id of the document's blank node `label`.
  TermId blank(const std::string& label);
  // The store id of a non-blank term.
  TermId term(const Term& term) { return store_.intern(term); }
  // Adds one triple of ids to the graph.
  void add(TermId s, TermId p, TermId o) {
    if (store_.add(graph_, Triple{s, p, o})) ++added_;
  }
  // How many new triples were added.
  std::size_t added() const { return added_; }

 private:
  Store& store_;
  Graph graph_;
  std::unordered_map<std::string, TermId> blanks_;
  std::size_t added_ = 0;
};

}  // namespace faultbench::kb::internal
