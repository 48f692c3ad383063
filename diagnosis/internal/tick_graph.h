#pragma once
// The knowledge tier's live graph: the ontology, the rules (the tree's evaluated edge by edge)
// and a sliding window of ticks, each a jackal:Tick individual with its features, its ML facts
// and a jackal:follows link to the tick before. Adding a tick removes the one leaving the
// window, lets the incremental reasoner derive the new conclusions, and carries three of them
// forward as facts of the next ticks (so no rule joins across the window): the fault modes a
// symptom backed within the window, the run lengths of the classes the ontology names
// (jackal:run_length_property), and each fault mode's episode (jackal.ttl model 8: one
// FaultAssessment per fault mode and tick, with the state before it and its run lengths).
// tick_conclusions.h reads a tick's conclusions back.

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

#include "diagnosis/internal/chained_tree_rules.h"
#include "diagnosis/internal/two_tier_diagnoser.h"
#include "diagnosis/model_bundle.h"
#include "kb/reasoner.h"
#include "kb/store.h"

namespace faultbench::diagnosis::internal {

// The learning tier's answer for one tick.
struct MlResult {
  std::string fault_class = kNormal;
  double confidence = 0.0;
  std::vector<double> distribution;  // per class of the classifier's header
};

// A fault mode's episode as the expert rules left it after a tick: what the next tick's
// FaultAssessment states. Counts stop at kEpisodeCountCap, so a long run adds no new literals.
struct Episode {
  std::string fault_iri;
  std::string state_iri;           // an EpisodeState individual
  std::int64_t evidence_run = 0;   // observable ticks in a row with evidence (confirms_fault)
  std::int64_t quiet_run = 0;      // observable ticks without evidence since the last evidence
  std::int64_t symptom_quiet = 0;  // ticks in a row without a symptom (symptom_suggests_fault)
  std::int64_t open_ticks = 0;     // ticks in a row confirmed or intermittent
};
inline constexpr std::int64_t kEpisodeCountCap = 100000;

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
  // Per fault mode (TickGraphIds::fault_modes order): its episode before this tick, the
  // FaultAssessment individual stating it, and the state the rules concluded (an index into
  // TickGraphIds::states).
  std::vector<Episode> episodes_before;
  std::vector<kb::TermId> assessments;
  std::vector<std::size_t> states_after;
};

// An EpisodeState individual and its jackal:has_precedence.
struct EpisodeStateId {
  kb::TermId id = 0;
  std::string iri;
  std::int64_t precedence = 0;
  bool open = false;  // an OpenEpisodeState: diagnosed and acted on
};

// The terms the diagnoser reads and writes, found again after each rebuild.
struct TickGraphIds {
  kb::TermId type, tick, stamp, follows, ml_class, ml_confidence, tree_suggests, ml_suggests,
      symptom_suggests, confirms, backed, recently_backed, component, recommends, action_name,
      data_label, leads_to, may_degrade, may_fail;
  // The episodes (model 8).
  kb::TermId assessment, assesses_tick, assesses_fault, state_before, in_state, evidence_run,
      quiet_run, symptom_quiet, open_ticks, observable;
  std::vector<kb::TermId> fault_modes;  // the individuals with a data label, by IRI
  std::vector<EpisodeStateId> states;   // by precedence, nominal first
  std::vector<kb::TermId> features;     // per feature; kb::kAnyTerm for one no rule reads
  std::vector<std::pair<kb::TermId, std::string>> symptoms;  // class, local name
  std::vector<kb::TermId> row_classes;                       // per dataset_class_labels()
};

class TickGraph {
 public:
  // Reads the bundle's ontology files and rules; throws base::InputError when one is malformed or
  // the ontology lacks the episode states (jackal.ttl model 8).
  TickGraph(const ModelBundle& bundle, std::vector<std::string> feature_names, std::int64_t tick_ns,
            TwoTierOptions options);

  // Adds the tick at `time_ns` and derives its conclusions; returns it (valid until the next add).
  const TickRecord& add(std::int64_t time_ns, std::vector<double> values,
                        std::optional<MlResult> ml);

  const TickGraphIds& ids() const { return ids_; }
  // The ticks in the live graph, oldest first.
  const std::deque<TickRecord>& window() const { return window_; }
  const kb::Store& store() const { return *store_; }
  const kb::Reasoner& reasoner() const { return *reasoner_; }
  // The share of correct training rows at a tree rule's leaf, if the rule is a tree's.
  std::optional<double> leaf_accuracy(const std::string& rule) const;

  // The state an assessment of the window is in after its tick (the highest precedence derived).
  const EpisodeStateId& state_after(const TickRecord& rec, std::size_t fault) const {
    return ids_.states[rec.states_after[fault]];
  }

  // A term for people: "tick@12.3s" for a tick of the window, "lidar_loss@12.3s" for its
  // assessment of a fault mode, a literal's value, an IRI's local name.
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
  void find_ids();
  void make_triples(TickRecord& rec);
  void assert_tick(TickRecord& rec);
  void rebuild();
  void carry_forward(TickRecord& rec);
  void carry_episodes(TickRecord& rec);
  kb::TermId iri(const std::string& v);
  kb::TermId tick_iri(std::uint64_t n);
  kb::TermId integer(std::int64_t v);
  void find_episode_ids();

  const ModelBundle& bundle_;
  std::vector<std::string> feature_names_;
  std::int64_t tick_ns_;
  TwoTierOptions options_;
  std::unique_ptr<kb::Store> store_;
  std::unique_ptr<kb::Reasoner> reasoner_;
  TickGraphIds ids_{};
  std::size_t base_terms_ = 0;
  std::shared_ptr<const ParsedOntology::Knowledge> knowledge_;  // what store_ was copied from
  std::deque<TickRecord> window_;
  std::uint64_t seq_ = 0;                               // ticks added so far
  std::map<kb::TermId, std::string> live_names_;        // a tick or assessment -> its text
  std::map<std::string, std::int64_t> last_backed_ns_;  // fault mode IRI -> last backed tick
  std::vector<CarriedRun> carried_runs_;
  std::vector<Episode> episodes_;  // per fault mode, after the newest tick
};

}  // namespace faultbench::diagnosis::internal
