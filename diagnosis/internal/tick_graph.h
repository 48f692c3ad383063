#pragma once
// The knowledge tier's live graph: the ontology, the rules (the tree's evaluated edge by edge)
// and a sliding window of ticks, each a jackal:Tick individual with its features, its ML facts
// and a jackal:follows link to the tick before. Adding a tick removes the one leaving the
// window, lets the incremental reasoner derive the new conclusions, and carries two of them
// forward as facts of the next ticks (so no rule joins across the window): the fault modes a
// symptom backed within the window, and the run lengths of the classes the ontology names
// (jackal:run_length_property). tick_conclusions.h reads a tick's conclusions back.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "diagnosis/internal/two_tier_diagnoser.h"
#include "diagnosis/model_bundle.h"
#include "kb/reasoner.h"
#include "kb/store.h"

namespace faultbench::diagnosis::internal {

// The name prefix of the rules that evaluate the tree edge by edge (tree_node_<n>).
inline constexpr const char* kTreeNodePrefix = "tree_node_";

// The learning tier's answer for one tick.
struct MlResult {
  std::string fault_class = kNormal;
  double confidence = 0.0;
  std::vector<double> distribution;  // per class of the classifier's header
};

// One tick of the window, kept as data so the KB can be rebuilt with the window in it.
struct TickRecord {
  std::int64_t time_ns = 0;
  std::vector<double> values;
  std::optional<MlResult> ml;
  kb::TermId id = 0;
  std::vector<kb::Triple> own;         // its features, type, stamp, ML facts
  std::optional<kb::Triple> incoming;  // the next tick's follows link to it
  // Fault modes (IRIs) a symptom backed at an earlier tick of the window: the knowledge tier's
  // own conclusions, carried forward by the diagnoser as facts of this tick.
  std::vector<std::string> recently_backed;
  // Per carried class (TickGraph's carried-run order): how many ticks in a row just before this
  // one were of it.
  std::vector<std::int64_t> runs_before;
};

// The terms the diagnoser reads and writes, found again after each rebuild.
struct TickGraphIds {
  kb::TermId type, tick, stamp, follows, ml_class, ml_confidence, tree_suggests, ml_suggests,
      symptom_suggests, confirms, backed, recently_backed, intermittent, component, recommends,
      action_name, data_label, leads_to, may_degrade, may_fail;
  std::vector<kb::TermId> features;  // per feature; kb::kAnyTerm for one no rule reads
  std::vector<std::pair<kb::TermId, std::string>> symptoms;  // class, local name
  std::vector<kb::TermId> row_classes;                       // per dataset_class_labels()
};

class TickGraph {
 public:
  // Reads the bundle's ontology files and rules; throws base::InputError when one is malformed.
  TickGraph(const ModelBundle& bundle, std::vector<std::string> feature_names, std::int64_t tick_ns,
            TwoTierOptions options);

  // Adds the tick at `time_ns` and derives its conclusions; returns it (valid until the next add).
  const TickRecord& add(std::int64_t time_ns, std::vector<double> values,
                        std::optional<MlResult> ml);

  const TickGraphIds& ids() const { return ids_; }
  const kb::Store& store() const { return *store_; }
  const kb::Reasoner& reasoner() const { return *reasoner_; }
  // The share of correct training rows at a tree rule's leaf, if the rule is a tree's.
  std::optional<double> leaf_accuracy(const std::string& rule) const;

  // A term for people: "tick@12.3s" for a tick of the window, a literal's value, an IRI's
  // local name.
  std::string text(kb::TermId id) const;
  // "Class(subject)" or "property(subject, object)".
  std::string fact_text(const kb::Triple& t) const;
  // The objects of (s, p, ?) in graph g, in term order.
  std::vector<kb::TermId> objects(kb::Graph g, kb::TermId s, kb::TermId p) const;
  // Whether (s, p, o) is in any graph.
  bool holds(kb::TermId s, kb::TermId p, kb::TermId o) const;

 private:
  // Classes whose run length over the ticks before is asserted on each new tick, so a rule can
  // ask "for N ticks" without joining N ticks.
  struct CarriedRun {
    std::string class_iri;  // the key across rebuilds, whose term ids change
    kb::TermId class_id = 0, property_id = 0;
    std::int64_t run = 0;  // ticks in a row of the class, up to the newest
  };

  void build();
  void find_ids(const std::set<kb::TermId>& read_by_rules);
  void make_triples(TickRecord& rec);
  void assert_tick(TickRecord& rec);
  void rebuild();
  void carry_forward(const TickRecord& rec);
  kb::TermId iri(const std::string& v);
  kb::TermId tick_iri(std::uint64_t n);

  const ModelBundle& bundle_;
  std::vector<std::string> feature_names_;
  std::int64_t tick_ns_;
  TwoTierOptions options_;
  std::unique_ptr<kb::Store> store_;
  std::unique_ptr<kb::Reasoner> reasoner_;
  TickGraphIds ids_{};
  std::size_t base_terms_ = 0;
  std::map<std::string, double> leaf_accuracy_;  // tree rule label -> share of its leaf correct
  std::deque<TickRecord> window_;
  std::uint64_t seq_ = 0;                               // ticks added so far
  std::map<kb::TermId, std::int64_t> tick_time_;        // slot -> its tick's time, for text
  std::map<std::string, std::int64_t> last_backed_ns_;  // fault mode IRI -> last backed tick
  std::vector<CarriedRun> carried_runs_;
};

}  // namespace faultbench::diagnosis::internal
