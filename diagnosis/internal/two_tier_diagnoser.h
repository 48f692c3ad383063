#pragma once
// The online two-tier diagnoser (issue 5, part 3), in three modes the bench compares:
//   two_tier  the ML tier's class and confidence become facts of the tick in the knowledge base,
//             where the rules from the tree and the expert rules (kb/ontologies/
//             expert_rules.ttl) confirm, explain and act on them;
//   ml_only   the chosen classifier alone, per tick; component and action from a fixed table;
//   kb_only   the knowledge base alone: tree rules and expert rules over the features.
// At each tick of the FeatureExtractor the tick is added to the live graph incrementally (with
// jackal:follows to the tick before), the tick leaving the sliding window is removed, and the
// conclusions are read back by direct store lookups. Three conclusions are carried forward as
// facts of the next ticks, so no rule joins across the window: the faults a symptom backed within
// it (recently_backed_by_symptom), the run lengths of the classes the ontology names
// (jackal:run_length_property), and each fault mode's episode (nominal, suspected, confirmed,
// intermittent, cleared), of which only an open one is diagnosed and acted on.
// docs/diagnosis.md describes the rules, the episodes, the conflict resolution and the measured
// tick times.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/model_bundle.h"

namespace faultbench::diagnosis::internal {

enum class DiagnoserMode { kTwoTier, kMlOnly, kKbOnly };

// "two_tier", "ml_only", "kb_only".
const char* diagnoser_mode_name(DiagnoserMode mode);
// The mode of a name; throws base::InputError naming it otherwise.
DiagnoserMode parse_diagnoser_mode(const std::string& name);

struct TwoTierOptions {
  std::size_t window_ticks = 20;  // ticks kept in the live graph (2 s at 10 Hz)
  std::size_t max_facts = 24;     // facts listed per event, from the explanation's root down
  bool all_features = false;      // assert every feature, not only those some rule reads
  // The dictionary never forgets a term and every tick brings new literals: past this many new
  // terms the KB is rebuilt from its files with the window in it (about every 100 s at 10 Hz
  // for the extended set), so memory stays flat over a long run.
  std::size_t rebuild_after_terms = 50000;
};

// ml_only's fixed table: the component of a row class ("" for Normal).
std::string component_of_class(const std::string& fault_class);

class TwoTierDiagnoser : public Diagnoser {
 public:
  // `bundle` must outlive the diagnoser. Throws base::InputError when the bundle's fingerprint is
  // not its feature set's, its chosen classifier is missing (two_tier, ml_only) or its class
  // names are not the data sets' labels, or an ontology file or rule is malformed.
  TwoTierDiagnoser(const ModelBundle& bundle, DiagnoserMode mode, TwoTierOptions options = {});
  ~TwoTierDiagnoser() override;

  std::string_view name() const override;
  std::vector<DiagnosisEvent> on_message(const robots::TopicMessage& msg) override;
  std::vector<DiagnosisEvent> advance_to(std::int64_t time_ns) override;
  std::vector<robots::TopicMessage> take_published() override;
  const std::vector<base::CpuWallSeconds>& tick_times() const override;

  // Triples in the live graph now (bounded by the window).
  std::size_t live_triples() const;
  // Triples in the inferred graph now (the ontology's closure plus the window's conclusions).
  std::size_t inferred_triples() const;
  // Terms in the knowledge base's dictionary now (bounded: the KB is rebuilt when it grows).
  std::size_t dictionary_terms() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace faultbench::diagnosis::internal
