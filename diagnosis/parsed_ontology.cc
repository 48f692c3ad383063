#include "diagnosis/parsed_ontology.h"

#include <algorithm>
#include <optional>

#include "diagnosis/internal/chained_tree_rules.h"
#include "kb/rdf_io.h"
#include "kb/tree_rules.h"

namespace faultbench::diagnosis {

namespace {

// Ids of `from`'s dictionary as terms of `to`'s.
class TermCopier {
 public:
  TermCopier(const kb::Dictionary& from, kb::Store& to) : from_(from), to_(to) {}
  kb::TermId operator()(kb::TermId id) { return to_.intern(from_.term(id)); }
  void rule_term(kb::RuleTerm& t) {
    if (!t.is_variable) t.constant = (*this)(t.constant);
  }
  void rule(kb::DatalogRule& r) {
    for (std::vector<kb::TripleAtom>* atoms : {&r.body, &r.head}) {
      for (kb::TripleAtom& a : *atoms) {
        rule_term(a.s);
        rule_term(a.p);
        rule_term(a.o);
      }
    }
    for (kb::BuiltinAtom& b : r.builtins) {
      for (kb::RuleTerm& t : b.args) rule_term(t);
    }
  }

 private:
  const kb::Dictionary& from_;
  kb::Store& to_;
};

}  // namespace

ParsedOntology::Parsed ParsedOntology::get(const std::vector<std::string>& files) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (parsed_.knowledge == nullptr || files != files_) {
    kb::Store parsed;
    for (const std::string& file : files) kb::read_rdf_file(parsed, kb::Graph::kAsserted, file);
    std::vector<kb::SwrlRule> rules = kb::read_swrl_rules(parsed, kb::Graph::kAsserted);
    // The rules' own triples (most of a learned tree's file) and their blank nodes stay behind:
    // every copy of the store would carry them, and the term ids they take would size the
    // per-term tables of every graph of every copy.
    const std::vector<kb::Triple> encoding = kb::swrl_rule_encoding(parsed, kb::Graph::kAsserted);
    auto knowledge = std::make_shared<Knowledge>();
    kb::Store& store = knowledge->store;
    TermCopier copy(parsed.dictionary(), store);
    for (const kb::Triple& t : parsed.triples(kb::Graph::kAsserted)) {
      if (!std::binary_search(encoding.begin(), encoding.end(), t))
        store.add(kb::Graph::kAsserted, {copy(t.s), copy(t.p), copy(t.o)});
    }
    for (kb::SwrlRule& r : rules) {
      copy.rule(r.rule);
      for (const kb::TripleAtom& atom : r.rule.body) {
        if (!atom.p.is_variable) knowledge->read_by_rules.insert(atom.p.constant);
      }
      if (r.label.rfind("tree_rule_", 0) != 0) continue;
      if (const std::optional<double> accuracy = kb::leaf_accuracy(r.comment))
        knowledge->leaf_accuracy[r.label] = *accuracy;
    }
    auto shared_rules = std::make_shared<const std::vector<kb::SwrlRule>>(std::move(rules));
    auto reasoner = std::make_unique<kb::Reasoner>(store);
    reasoner->add_rules(internal::chained_tree_rules(kb::enabled_rules(*shared_rules), store));
    reasoner->materialise();
    knowledge->reasoner = std::move(reasoner);
    parsed_ = {std::move(shared_rules), std::move(knowledge)};
    files_ = files;
  }
  return parsed_;
}

}  // namespace faultbench::diagnosis
