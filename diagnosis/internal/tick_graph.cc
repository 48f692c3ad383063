#include "diagnosis/internal/tick_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/dataset.h"
#include "diagnosis/fault_rules.h"
#include "kb/swrl.h"
#include "kb/tree_rules.h"

namespace faultbench::diagnosis::internal {

namespace {

std::string j(const char* local) { return std::string(kJackalNs).append(local); }

}  // namespace

TickGraph::TickGraph(const ModelBundle& bundle, std::vector<std::string> feature_names,
                     std::int64_t tick_ns, TwoTierOptions options)
    : bundle_(bundle),
      feature_names_(std::move(feature_names)),
      tick_ns_(tick_ns),
      options_(options) {
  build();
}

kb::TermId TickGraph::iri(const std::string& v) { return store_->intern(kb::Term::iri(v)); }

// A fresh individual per tick rather than a ring of reused ones: the store's per-subject lists
// keep removed rows until it compacts, so a reused subject's list would grow tick by tick.
kb::TermId TickGraph::tick_iri(std::uint64_t n) {
  return iri(j("tick_").append(std::to_string(n)));
}

kb::TermId TickGraph::integer(std::int64_t v) {
  return store_->intern(kb::Term::literal(std::to_string(v), kb::kXsdInteger));
}

void TickGraph::build() {
  const ParsedOntology::Parsed parsed = bundle_.parsed_ontology->get(bundle_.ontology_files);
  store_ = std::make_unique<kb::Store>(parsed.knowledge->store);
  reasoner_ = std::make_unique<kb::Reasoner>(*parsed.knowledge->reasoner, *store_);
  knowledge_ = parsed.knowledge;
  // Found again after each rebuild; the run lengths live on, by class IRI.
  const kb::TermId run_length = iri(j("run_length_property"));
  std::vector<CarriedRun> carried;
  for (const kb::Triple& t :
       store_->match(kb::Graph::kAsserted, {kb::kAnyTerm, run_length, kb::kAnyTerm})) {
    CarriedRun c{store_->dictionary().term(t.s).value, t.s, t.o, 0};
    for (const CarriedRun& old : carried_runs_) {
      if (old.class_iri == c.class_iri) c.run = old.run;
    }
    carried.push_back(std::move(c));
  }
  std::sort(carried.begin(), carried.end(),
            [](const CarriedRun& a, const CarriedRun& b) { return a.class_iri < b.class_iri; });
  carried_runs_ = std::move(carried);
  find_ids();
  base_terms_ = store_->dictionary().size();
}

void TickGraph::find_ids() {
  ids_.type = iri(kb::kRdfType);
  ids_.tick = iri(j("Tick"));
  ids_.stamp = iri(j("has_stamp_ns"));
  ids_.follows = iri(j("follows"));
  ids_.ml_class = iri(j("has_ml_class"));
  ids_.ml_confidence = iri(j("has_ml_confidence"));
  ids_.tree_suggests = iri(j("tree_suggests_fault"));
  ids_.ml_suggests = iri(j("ml_suggests_fault"));
  ids_.symptom_suggests = iri(j("symptom_suggests_fault"));
  ids_.confirms = iri(j("confirms_fault"));
  ids_.backed = iri(j("backed_by_symptom"));
  ids_.recently_backed = iri(j("recently_backed_by_symptom"));
  ids_.component = iri(j("diagnoses_component"));
  ids_.recommends = iri(j("recommends"));
  ids_.action_name = iri(j("has_action_name"));
  ids_.data_label = iri(j("has_data_label"));
  ids_.leads_to = iri(j("leads_to_state"));
  ids_.may_degrade = iri(j("may_cause_degradation_of"));
  ids_.may_fail = iri(j("may_cause_failure_of"));
  ids_.features.clear();
  for (const std::string& name : feature_names_) {
    const kb::TermId p = iri(feature_property_iri(name));
    // Only the features some rule reads go into the live graph (options.all_features puts every
    // one in): each triple costs the OWL 2 RL rules a join when it comes and when it goes.
    const bool read = options_.all_features || knowledge_->read_by_rules.count(p);
    ids_.features.push_back(read ? p : kb::kAnyTerm);
  }
  ids_.symptoms.clear();
  for (const char* s :
       {"TelemetryGap", "LidarFaulty", "ImuDataInterrupted", "ImuDataLost", "ImuDrift"}) {
    ids_.symptoms.emplace_back(iri(j(s)), s);
  }
  ids_.row_classes.clear();
  for (const std::string& label : dataset_class_labels()) {
    ids_.row_classes.push_back(iri(row_class_iri(label)));
  }
  find_episode_ids();
}

void TickGraph::find_episode_ids() {
  ids_.assessment = iri(j("FaultAssessment"));
  ids_.assesses_tick = iri(j("assesses_tick"));
  ids_.assesses_fault = iri(j("assesses_fault"));
  ids_.state_before = iri(j("state_before"));
  ids_.in_state = iri(j("in_state"));
  ids_.evidence_run = iri(j("evidence_run_before"));
  ids_.quiet_run = iri(j("quiet_run_before"));
  ids_.symptom_quiet = iri(j("symptom_quiet_run_before"));
  ids_.open_ticks = iri(j("open_ticks_before"));
  ids_.observable = iri(j("EvidenceObservable"));
  ids_.fault_modes.clear();
  for (const kb::Triple& t :
       store_->match(kb::Graph::kAsserted, {kb::kAnyTerm, ids_.data_label, kb::kAnyTerm})) {
    ids_.fault_modes.push_back(t.s);
  }
  const auto by_iri = [this](kb::TermId a, kb::TermId b) {
    return store_->dictionary().term(a).value < store_->dictionary().term(b).value;
  };
  std::sort(ids_.fault_modes.begin(), ids_.fault_modes.end(), by_iri);
  ids_.fault_modes.erase(std::unique(ids_.fault_modes.begin(), ids_.fault_modes.end()),
                         ids_.fault_modes.end());
  ids_.states.clear();
  const kb::TermId open = iri(j("OpenEpisodeState"));
  for (const kb::Triple& t : store_->match(
           kb::Graph::kAsserted, {kb::kAnyTerm, iri(j("has_precedence")), kb::kAnyTerm})) {
    const std::optional<double> p = kb::numeric_value(store_->dictionary().term(t.o));
    if (!p) continue;
    ids_.states.push_back({t.s, store_->dictionary().term(t.s).value, static_cast<std::int64_t>(*p),
                           holds(t.s, ids_.type, open)});
  }
  std::sort(
      ids_.states.begin(), ids_.states.end(),
      [](const EpisodeStateId& a, const EpisodeStateId& b) { return a.precedence < b.precedence; });
  if (ids_.states.empty() || ids_.states.front().iri != j("episode_nominal")) {
    throw base::InputError(
        "ontology: jackal:episode_nominal must be the episode state of lowest precedence");
  }
  // Episodes live on across rebuilds, by fault IRI; a fault mode new to the ontology starts
  // nominal.
  std::vector<Episode> episodes;
  for (kb::TermId f : ids_.fault_modes) {
    Episode e{store_->dictionary().term(f).value, ids_.states.front().iri};
    for (const Episode& old : episodes_) {
      if (old.fault_iri == e.fault_iri) e = old;
    }
    episodes.push_back(std::move(e));
  }
  episodes_ = std::move(episodes);
}

std::optional<double> TickGraph::leaf_accuracy(const std::string& rule) const {
  const auto it = knowledge_->leaf_accuracy.find(rule);
  if (it == knowledge_->leaf_accuracy.end()) return std::nullopt;
  return it->second;
}

// The tick's own triples (its link to the tick before is made by assert_tick).
void TickGraph::make_triples(TickRecord& rec) {
  rec.own.clear();
  rec.own.push_back({rec.id, ids_.type, ids_.tick});
  rec.own.push_back({rec.id, ids_.stamp, integer(rec.time_ns)});
  for (std::size_t i = 0; i < rec.values.size() && i < ids_.features.size(); ++i) {
    // Missing: no value, so no rule tests it.
    if (ids_.features[i] == kb::kAnyTerm || !std::isfinite(rec.values[i])) continue;
    rec.own.push_back({rec.id, ids_.features[i],
                       store_->intern(kb::number_literal(rec.values[i], kb::kXsdDouble))});
  }
  for (const std::string& mode_iri : rec.recently_backed) {
    rec.own.push_back({rec.id, ids_.recently_backed, iri(mode_iri)});
  }
  for (std::size_t i = 0; i < rec.runs_before.size() && i < carried_runs_.size(); ++i) {
    rec.own.push_back({rec.id, carried_runs_[i].property_id, integer(rec.runs_before[i])});
  }
  // One assessment per fault mode: the episode before this tick, for the rules to move on.
  const std::string tick_name = store_->dictionary().term(rec.id).value;
  rec.assessments.clear();
  for (std::size_t i = 0; i < rec.episodes_before.size() && i < ids_.fault_modes.size(); ++i) {
    const Episode& e = rec.episodes_before[i];
    const kb::TermId a = iri(tick_name + "_" + kb::local_name(e.fault_iri));
    rec.assessments.push_back(a);
    rec.own.push_back({a, ids_.type, ids_.assessment});
    rec.own.push_back({a, ids_.assesses_tick, rec.id});
    rec.own.push_back({a, ids_.assesses_fault, ids_.fault_modes[i]});
    rec.own.push_back({a, ids_.state_before, iri(e.state_iri)});
    rec.own.push_back({a, ids_.evidence_run, integer(e.evidence_run)});
    rec.own.push_back({a, ids_.quiet_run, integer(e.quiet_run)});
    rec.own.push_back({a, ids_.symptom_quiet, integer(e.symptom_quiet)});
    rec.own.push_back({a, ids_.open_ticks, integer(e.open_ticks)});
  }
  if (rec.ml) {
    rec.own.push_back(
        {rec.id, ids_.ml_class, store_->intern(kb::Term::literal(rec.ml->fault_class))});
    rec.own.push_back({rec.id, ids_.ml_confidence,
                       store_->intern(kb::number_literal(rec.ml->confidence, kb::kXsdDouble))});
  }
}

void TickGraph::assert_tick(TickRecord& rec) {
  make_triples(rec);
  std::vector<kb::Triple> batch = rec.own;
  rec.incoming.reset();
  if (!window_.empty()) {
    window_.back().incoming = kb::Triple{rec.id, ids_.follows, window_.back().id};
    batch.push_back(*window_.back().incoming);
  }
  reasoner_->add(kb::Graph::kLive, batch);
  char at[48];
  std::snprintf(at, sizeof at, "@%.1fs", base::seconds(rec.time_ns));
  live_names_[rec.id] = std::string("tick").append(at);
  for (std::size_t i = 0; i < rec.assessments.size(); ++i) {
    live_names_[rec.assessments[i]] = kb::local_name(rec.episodes_before[i].fault_iri).append(at);
  }
}

void TickGraph::rebuild() {
  std::deque<TickRecord> kept = std::move(window_);
  window_.clear();
  live_names_.clear();
  build();
  std::uint64_t s = seq_ - kept.size();
  for (TickRecord& rec : kept) {
    rec.id = tick_iri(s++);
    assert_tick(rec);
    window_.push_back(std::move(rec));
  }
}

const TickRecord& TickGraph::add(std::int64_t time_ns, std::vector<double> values,
                                 std::optional<MlResult> ml) {
  if (store_->dictionary().size() > base_terms_ + options_.rebuild_after_terms) rebuild();
  if (window_.size() >= options_.window_ticks) {
    std::vector<kb::Triple> gone = window_.front().own;
    if (window_.front().incoming) gone.push_back(*window_.front().incoming);
    reasoner_->remove(kb::Graph::kLive, gone);
    live_names_.erase(window_.front().id);
    for (kb::TermId a : window_.front().assessments) live_names_.erase(a);
    window_.pop_front();
  }
  TickRecord rec;
  rec.time_ns = time_ns;
  rec.values = std::move(values);
  rec.ml = std::move(ml);
  rec.id = tick_iri(seq_++);
  const std::int64_t window_ns = static_cast<std::int64_t>(options_.window_ticks) * tick_ns_;
  for (const auto& [mode_iri, at_ns] : last_backed_ns_) {
    if (at_ns < rec.time_ns && rec.time_ns - at_ns < window_ns) {
      rec.recently_backed.push_back(mode_iri);
    }
  }
  for (const CarriedRun& c : carried_runs_) rec.runs_before.push_back(c.run);
  rec.episodes_before = episodes_;
  assert_tick(rec);
  window_.push_back(std::move(rec));
  carry_forward(window_.back());
  return window_.back();
}

// What the next ticks are told of this one: the faults a symptom backed and the class runs.
void TickGraph::carry_forward(TickRecord& rec) {
  for (kb::TermId f : objects(kb::Graph::kInferred, rec.id, ids_.backed)) {
    last_backed_ns_[store_->dictionary().term(f).value] = rec.time_ns;
  }
  for (CarriedRun& c : carried_runs_) {
    c.run = holds(rec.id, ids_.type, c.class_id) ? c.run + 1 : 0;
  }
  carry_episodes(rec);
}

// The state the rules concluded for each fault mode, and the run lengths the next tick states.
// Absent evidence counts towards clearing only where the fault could have shown.
void TickGraph::carry_episodes(TickRecord& rec) {
  rec.states_after.assign(rec.assessments.size(), 0);
  const auto count = [](std::int64_t n) { return std::min(n + 1, kEpisodeCountCap); };
  for (std::size_t i = 0; i < rec.assessments.size(); ++i) {
    const kb::TermId a = rec.assessments[i], f = ids_.fault_modes[i];
    for (std::size_t s = ids_.states.size(); s-- > 1;) {
      if (holds(a, ids_.in_state, ids_.states[s].id)) {
        rec.states_after[i] = s;
        break;
      }
    }
    const bool observable = holds(a, ids_.type, ids_.observable);
    const bool evidence = observable && holds(rec.id, ids_.confirms, f);
    const EpisodeStateId& state = ids_.states[rec.states_after[i]];
    Episode& e = episodes_[i];
    e.state_iri = state.iri;
    e.evidence_run = evidence ? count(e.evidence_run) : 0;
    e.quiet_run = evidence ? 0 : observable ? count(e.quiet_run) : e.quiet_run;
    e.symptom_quiet = holds(rec.id, ids_.symptom_suggests, f) ? 0 : count(e.symptom_quiet);
    e.open_ticks = state.open ? count(e.open_ticks) : 0;
  }
}

std::string TickGraph::text(kb::TermId id) const {
  const auto it = live_names_.find(id);
  if (it != live_names_.end()) return it->second;
  const kb::Term& t = store_->dictionary().term(id);
  return t.is_literal() ? t.value : kb::local_name(t.value);
}

std::string TickGraph::fact_text(const kb::Triple& t) const {
  if (t.p == ids_.type) return text(t.o) + "(" + text(t.s) + ")";
  return text(t.p) + "(" + text(t.s) + ", " + text(t.o) + ")";
}

std::vector<kb::TermId> TickGraph::objects(kb::Graph g, kb::TermId s, kb::TermId p) const {
  std::vector<kb::TermId> out;
  store_->for_each_match(g, {s, p, kb::kAnyTerm}, [&](const kb::Triple& t) { out.push_back(t.o); });
  std::sort(out.begin(), out.end());
  return out;
}

bool TickGraph::holds(kb::TermId s, kb::TermId p, kb::TermId o) const {
  for (kb::Graph g : kb::kAllGraphs) {
    if (store_->contains(g, {s, p, o})) return true;
  }
  return false;
}

}  // namespace faultbench::diagnosis::internal
