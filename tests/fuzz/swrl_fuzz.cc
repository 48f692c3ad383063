// SWRL rules as Protégé writes them, in Turtle (a model's ontology/tree_rules.ttl): read from
// the graph, compiled to datalog, and materialised with the OWL 2 RL rules. The rules' encoding
// alone must read as the same rules, and a reasoner copied onto a copy of the store must hold
// the same clashes (what a diagnoser's knowledge base is built from: diagnosis/parsed_ontology.h).

#include <set>
#include <string>

#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/store.h"
#include "kb/swrl.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace faultbench::kb;
  faultbench::fuzz::refused_or_done([&] {
    Store store;
    read_rdf_string(store, Graph::kAsserted, faultbench::fuzz::as_text(data, size),
                    RdfSyntax::kTurtle, "fuzz.ttl", "http://example.org/fuzz");
    const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
    Store encoding;
    for (const Triple& t : swrl_rule_encoding(store, Graph::kAsserted)) {
      const Dictionary& d = store.dictionary();
      encoding.add(Graph::kAsserted, d.term(t.s), d.term(t.p), d.term(t.o));
    }
    const auto names = [](const std::vector<SwrlRule>& of) {
      std::multiset<std::string> out;
      for (const SwrlRule& r : of) out.insert(r.rule.name);
      return out;
    };
    if (names(read_swrl_rules(encoding, Graph::kAsserted)) != names(rules)) __builtin_trap();
    Reasoner reasoner(store);
    reasoner.add_rules(enabled_rules(rules));
    reasoner.materialise();
    Store copied = store;
    const Reasoner copy(reasoner, copied);
    if (copy.inconsistencies() != reasoner.inconsistencies()) __builtin_trap();
  });
  return 0;
}
