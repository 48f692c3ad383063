#include "app/kb_loading.h"

#include <chrono>
#include <cstdio>

#include "kb/rdf_io.h"

namespace faultbench::app {

std::string triple_text(const kb::Store& store, const kb::Triple& t) {
  const kb::Dictionary& d = store.dictionary();
  return kb::to_ntriples(d.term(t.s)) + " " + kb::to_ntriples(d.term(t.p)) + " " +
         kb::to_ntriples(d.term(t.o)) + " .";
}

nlohmann::json triple_json(const kb::Store& store, const kb::Triple& t) {
  const kb::Dictionary& d = store.dictionary();
  return nlohmann::json::array(
      {kb::to_ntriples(d.term(t.s)), kb::to_ntriples(d.term(t.p)), kb::to_ntriples(d.term(t.o))});
}

std::unique_ptr<ReasonedOntology> load_and_reason(const std::string& file) {
  auto r = std::make_unique<ReasonedOntology>();
  r->closure = kb::read_ontology_closure(r->store, kb::Graph::kAsserted, file);
  for (const std::string& iri : r->closure.unresolved) {
    std::fprintf(stderr,
                 "faultbench: warning: import not resolved: %s (no %s entry beside the file "
                 "importing it)\n",
                 iri.c_str(), kb::kCatalogFileName);
  }
  r->rules = kb::read_swrl_rules(r->store, kb::Graph::kAsserted, &r->rules_left_out);
  for (const std::string& why : r->rules_left_out) {
    std::fprintf(stderr, "faultbench: warning: %s (the rule is left out)\n", why.c_str());
  }
  r->unapplied = kb::unapplied_axioms(r->store, kb::Graph::kAsserted);
  for (const kb::UnappliedAxiom& a : r->unapplied) {
    std::string triple = triple_text(r->store, a.triple);
    triple.resize(triple.size() - 2);  // its " ."
    std::fprintf(stderr, "faultbench: warning: not applied: %s (%s)\n", triple.c_str(),
                 a.why.c_str());
  }
  r->reasoner = std::make_unique<kb::Reasoner>(r->store);
  r->reasoner->add_rules(kb::enabled_rules(r->rules));
  const auto start = std::chrono::steady_clock::now();
  r->stats = r->reasoner->materialise();
  r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace faultbench::app
