#include "diagnosis/internal/tick_conclusions.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "base/sim_time.h"
#include "diagnosis/fault_rules.h"

namespace faultbench::diagnosis::internal {

namespace {

Action parse_action(const std::string& name) {
  for (Action a : {Action::kContinue, Action::kSlowDown, Action::kChangePlan,
                   Action::kReturnToEmergencyWaypoint, Action::kStop}) {
    if (action_name(a) == name) return a;
  }
  return Action::kContinue;
}

double ml_probability(const TickRecord& tick, const std::vector<std::string>& ml_classes,
                      const std::string& fault_class) {
  if (!tick.ml) return 0.0;
  for (std::size_t i = 0; i < ml_classes.size() && i < tick.ml->distribution.size(); ++i) {
    if (ml_classes[i] == fault_class) return tick.ml->distribution[i];
  }
  return 0.0;
}

// The rules and the stated facts under `roots`, walking their explanations breadth first.
void explain(const TickGraph& graph, const std::vector<kb::Triple>& roots, std::size_t max_facts,
             DiagnosisEvent& event) {
  std::set<kb::Triple> seen;
  std::deque<kb::Triple> queue(roots.begin(), roots.end());
  std::set<std::string> rules_seen;
  while (!queue.empty() && event.facts.size() < max_facts) {
    const kb::Triple t = queue.front();
    queue.pop_front();
    if (!seen.insert(t).second) continue;
    const kb::Explanation* why = graph.reasoner().explain(t);
    if (why == nullptr) {
      event.facts.push_back(graph.fact_text(t));
      continue;
    }
    // The tree's edge steps are how its rules are evaluated, not rules of the model: the leaf's
    // rule names the tree's part.
    if (why->rule.rfind(kTreeNodePrefix, 0) != 0 && rules_seen.insert(why->rule).second) {
      event.rules.push_back(why->rule);
    }
    for (const kb::Triple& premise : why->premises) queue.push_back(premise);
  }
}

// The fault, the state it leads to, and the states that state may degrade or fail in turn.
std::vector<std::string> cause_chain(const TickGraph& graph, kb::TermId fault) {
  const TickGraphIds& ids = graph.ids();
  std::vector<std::string> chain{graph.text(fault)};
  std::set<kb::TermId> visited;
  std::vector<kb::TermId> next = graph.objects(kb::Graph::kAsserted, fault, ids.leads_to);
  while (!next.empty() && visited.insert(next.front()).second && chain.size() < 8) {
    const kb::TermId state = next.front();
    chain.push_back(graph.text(state));
    next = graph.objects(kb::Graph::kAsserted, state, ids.may_degrade);
    if (next.empty()) next = graph.objects(kb::Graph::kAsserted, state, ids.may_fail);
  }
  return chain;
}

// The strength of a tick's evidence for a fault: the two tiers agree, then either tier with an
// expert symptom.
int evidence_rank(const TickGraph& graph, kb::TermId tick, kb::TermId fault) {
  const TickGraphIds& ids = graph.ids();
  const bool by_ml = graph.holds(tick, ids.ml_suggests, fault);
  const bool by_tree = graph.holds(tick, ids.tree_suggests, fault);
  const bool by_symptom = graph.holds(tick, ids.symptom_suggests, fault);
  if (by_ml && by_tree) return 4;
  if (by_ml && by_symptom) return 3;
  if (by_tree && by_symptom) return 2;
  return 1;
}

// Conflict resolution among the open episodes of a tick: the oldest (the first fault confirmed
// explains what follows it), then the strongest evidence at the tick, then the ML probability.
// The index (into TickGraphIds::fault_modes) of the fault mode diagnosed, if an episode is open.
std::optional<std::size_t> chosen_fault(const TickGraph& graph, const TickRecord& rec,
                                        const std::vector<std::string>& ml_classes) {
  const TickGraphIds& ids = graph.ids();
  std::optional<std::size_t> chosen;
  std::tuple<std::int64_t, int, double> best{-1, 0, -1.0};
  for (std::size_t i = 0; i < rec.assessments.size(); ++i) {
    if (!graph.state_after(rec, i).open) continue;
    const kb::TermId f = ids.fault_modes[i];
    const auto labels = graph.objects(kb::Graph::kAsserted, f, ids.data_label);
    const std::tuple<std::int64_t, int, double> key{
        rec.episodes_before[i].open_ticks, evidence_rank(graph, rec.id, f),
        ml_probability(rec, ml_classes, graph.text(labels.front()))};
    if (key > best) {
      best = key;
      chosen = i;
    }
  }
  return chosen;
}

}  // namespace

DiagnosisEvent conclude(const TickGraph& graph, const TickRecord& rec, DiagnoserMode mode,
                        const std::vector<std::string>& ml_classes, std::size_t max_facts) {
  const TickGraphIds& ids = graph.ids();
  DiagnosisEvent event;
  event.time = base::seconds(rec.time_ns);
  event.diagnoser = diagnoser_mode_name(mode);
  const kb::TermId tick = rec.id;
  std::vector<kb::Triple> roots;

  const std::optional<std::size_t> chosen = chosen_fault(graph, rec, ml_classes);
  kb::TermId tree_class = kb::kAnyTerm;
  for (kb::TermId c : ids.row_classes) {
    if (graph.holds(tick, ids.type, c)) {
      tree_class = c;
      break;
    }
  }
  // The episodes' states: the open one chosen is the diagnosis; a suspicion is only explained.
  std::vector<kb::TermId> acting;  // whose recommendations stand
  if (chosen) {
    const kb::TermId fault = ids.fault_modes[*chosen], a = rec.assessments[*chosen];
    const EpisodeStateId& state = graph.state_after(rec, *chosen);
    event.fault_class =
        graph.text(graph.objects(kb::Graph::kAsserted, fault, ids.data_label).front());
    roots.push_back({a, ids.in_state, state.id});
    for (kb::TermId c : graph.objects(kb::Graph::kInferred, a, ids.component)) {
      event.component = graph.text(c);
      roots.push_back({a, ids.component, c});
      break;
    }
    event.intermittent = state.iri == std::string(kJackalNs).append("episode_intermittent");
    event.cause_chain = cause_chain(graph, fault);
    acting.push_back(a);
  } else {
    if (tree_class != kb::kAnyTerm) roots.push_back({tick, ids.type, tree_class});
    for (std::size_t i = 0; i < rec.assessments.size(); ++i) {
      const EpisodeStateId& state = graph.state_after(rec, i);
      if (state.precedence > 0) roots.push_back({rec.assessments[i], ids.in_state, state.id});
    }
  }
  acting.push_back(tick);  // the symptoms' own actions (stop on a telemetry gap, ...)
  for (const auto& symptom : ids.symptoms) {
    if (graph.holds(tick, ids.type, symptom.first))
      roots.push_back({tick, ids.type, symptom.first});
  }
  // The action: the most severe the diagnosed episode and the tick's symptoms recommend, but the
  // mildest for an intermittent fault, so the mission continues through a fault that comes and
  // goes. An episode's recommendation follows from its state alone, so it stands, unchanged,
  // for as long as the episode does.
  std::vector<Action> actions;
  for (kb::TermId subject : acting) {
    for (kb::TermId a : graph.objects(kb::Graph::kInferred, subject, ids.recommends)) {
      const auto names = graph.objects(kb::Graph::kAsserted, a, ids.action_name);
      if (names.empty()) continue;
      actions.push_back(parse_action(graph.text(names.front())));
      roots.push_back({subject, ids.recommends, a});
    }
  }
  if (!actions.empty()) {
    event.action = event.intermittent ? *std::min_element(actions.begin(), actions.end())
                                      : *std::max_element(actions.begin(), actions.end());
  }
  // Confidence: the ML tier's mean probability of the class over the window (two_tier), so an
  // episode that holds through the learner's flicker says how much the learner backs it; the
  // tree leaf's share of correct training rows when the tree agrees with the class (kb_only),
  // its complement if not.
  if (mode == DiagnoserMode::kTwoTier) {
    double sum = 0.0;
    for (const TickRecord& r : graph.window())
      sum += ml_probability(r, ml_classes, event.fault_class);
    event.confidence = sum / static_cast<double>(graph.window().size());
  } else if (tree_class != kb::kAnyTerm) {
    const kb::Explanation* why = graph.reasoner().explain({tick, ids.type, tree_class});
    const double accuracy = why ? graph.leaf_accuracy(why->rule).value_or(0.5) : 0.5;
    event.confidence = graph.text(tree_class) == event.fault_class ? accuracy : 1.0 - accuracy;
  }
  explain(graph, roots, max_facts, event);
  return event;
}

}  // namespace faultbench::diagnosis::internal
