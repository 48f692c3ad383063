#include "diagnosis/internal/tick_conclusions.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <set>
#include <utility>

#include "base/sim_time.h"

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

// Conflict resolution among the confirmed faults of a tick: agreement of the two tiers, then
// either tier with an expert symptom, then persistence; ties by the ML probability.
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

std::optional<kb::TermId> chosen_fault(const TickGraph& graph, const TickRecord& rec,
                                       const std::vector<std::string>& ml_classes) {
  const TickGraphIds& ids = graph.ids();
  std::optional<kb::TermId> chosen;
  std::pair<int, double> best{0, -1.0};
  for (kb::TermId f : graph.objects(kb::Graph::kInferred, rec.id, ids.confirms)) {
    const auto labels = graph.objects(kb::Graph::kAsserted, f, ids.data_label);
    if (labels.empty()) continue;
    const std::pair<int, double> key{evidence_rank(graph, rec.id, f),
                                     ml_probability(rec, ml_classes, graph.text(labels.front()))};
    if (key > best) {
      best = key;
      chosen = f;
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

  const std::optional<kb::TermId> chosen = chosen_fault(graph, rec, ml_classes);
  kb::TermId tree_class = kb::kAnyTerm;
  for (kb::TermId c : ids.row_classes) {
    if (graph.holds(tick, ids.type, c)) {
      tree_class = c;
      break;
    }
  }
  if (chosen) {
    event.fault_class =
        graph.text(graph.objects(kb::Graph::kAsserted, *chosen, ids.data_label).front());
    roots.push_back({tick, ids.confirms, *chosen});
    for (kb::TermId c : graph.objects(kb::Graph::kInferred, tick, ids.component)) {
      event.component = graph.text(c);
      roots.push_back({tick, ids.component, c});
      break;
    }
    event.intermittent = graph.holds(tick, ids.intermittent, *chosen);
    if (event.intermittent) roots.push_back({tick, ids.intermittent, *chosen});
    event.cause_chain = cause_chain(graph, *chosen);
  } else if (tree_class != kb::kAnyTerm) {
    roots.push_back({tick, ids.type, tree_class});
  }
  for (const auto& symptom : ids.symptoms) {
    if (graph.holds(tick, ids.type, symptom.first))
      roots.push_back({tick, ids.type, symptom.first});
  }
  // The action: the most severe recommended, but the mildest for an intermittent fault, so the
  // mission continues through a fault that comes and goes.
  std::vector<Action> actions;
  for (kb::TermId a : graph.objects(kb::Graph::kInferred, tick, ids.recommends)) {
    const auto names = graph.objects(kb::Graph::kAsserted, a, ids.action_name);
    if (names.empty()) continue;
    actions.push_back(parse_action(graph.text(names.front())));
    roots.push_back({tick, ids.recommends, a});
  }
  if (!actions.empty()) {
    event.action = event.intermittent ? *std::min_element(actions.begin(), actions.end())
                                      : *std::max_element(actions.begin(), actions.end());
  }
  // Confidence: the ML tier's probability of the class (two_tier); the tree leaf's share of
  // correct training rows when the tree agrees with the class (kb_only), its complement if not.
  if (mode == DiagnoserMode::kTwoTier) {
    event.confidence = ml_probability(rec, ml_classes, event.fault_class);
  } else if (tree_class != kb::kAnyTerm) {
    const kb::Explanation* why = graph.reasoner().explain({tick, ids.type, tree_class});
    const double accuracy = why ? graph.leaf_accuracy(why->rule).value_or(0.5) : 0.5;
    event.confidence = graph.text(tree_class) == event.fault_class ? accuracy : 1.0 - accuracy;
  }
  explain(graph, roots, max_facts, event);
  return event;
}

}  // namespace faultbench::diagnosis::internal
