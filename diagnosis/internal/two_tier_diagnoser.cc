#include "diagnosis/internal/two_tier_diagnoser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/dataset.h"
#include "diagnosis/fault_rules.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/swrl.h"
#include "kb/tree_rules.h"
#include "robots/diagnoser_arrays.h"
#include "robots/topics.h"

namespace faultbench::diagnosis::internal {

namespace {

std::string j(const char* local) { return std::string(kJackalNs).append(local); }

struct MlResult {
  std::string fault_class = kNormal;
  double confidence = 0.0;
  std::vector<double> distribution;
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
  // Per carried class (State::carried_runs order): how many ticks in a row just before this one
  // were of it.
  std::vector<std::int64_t> runs_before;
};

constexpr const char* kTreeNodePrefix = "tree_node_";

// The tree's rules, one per leaf, test the whole path from the root: evaluated semi-naively,
// each new feature of a tick re-runs every rule that tests it, and a tick costs the rules'
// atoms times their depth (several ms for a 54-leaf tree). Evaluated as the tree itself, one
// rule per edge (`tree_node_<parent>(?x) ^ has_feature_a(?x, ?v) ^ test(?v) ->
// tree_node_<child>(?x)`, the root being jackal:Tick) and each leaf's own rule from its last
// node to its class, a tick derives only its path. Same conclusions, each class explained by
// the leaf's rule; other rules pass through unchanged.
std::vector<kb::DatalogRule> chained_tree_rules(std::vector<kb::DatalogRule> rules,
                                                kb::Store& store) {
  const kb::TermId type = store.intern(kb::Term::iri(kb::kRdfType));
  const kb::TermId root = store.intern(kb::Term::iri(std::string(kJackalNs).append("Tick")));
  std::map<std::tuple<kb::TermId, kb::TermId, int, kb::TermId>, kb::TermId> edges;
  std::vector<kb::DatalogRule> out;
  const auto x = kb::RuleTerm::var(0), v = kb::RuleTerm::var(1);
  for (kb::DatalogRule& rule : rules) {
    const bool tree = rule.name.rfind("tree_rule_", 0) == 0 && rule.head.size() == 1 &&
                      rule.head[0].s.is_variable && !rule.builtins.empty();
    bool chainable = tree;
    for (const kb::TripleAtom& a : rule.body) {
      chainable &= a.s == rule.head[0].s && !a.p.is_variable && a.o.is_variable;
    }
    for (const kb::BuiltinAtom& b : rule.builtins) {
      chainable &= b.args.size() == 2 && b.args[0].is_variable && !b.args[1].is_variable;
    }
    if (!chainable) {
      out.push_back(std::move(rule));
      continue;
    }
    kb::TermId node = root;
    for (const kb::BuiltinAtom& b : rule.builtins) {
      kb::TermId property = kb::kAnyTerm;
      for (const kb::TripleAtom& a : rule.body) {
        if (a.o.variable == b.args[0].variable) property = a.p.constant;
      }
      const auto key = std::make_tuple(node, property, static_cast<int>(b.op), b.args[1].constant);
      auto it = edges.find(key);
      if (it == edges.end()) {
        const std::string name = std::string(kTreeNodePrefix).append(std::to_string(edges.size()));
        const kb::TermId child = store.intern(kb::Term::iri(std::string(kJackalNs).append(name)));
        kb::DatalogRule edge;
        edge.name = name;
        edge.body = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(node)},
                     {x, kb::RuleTerm::term(property), v}};
        edge.builtins = {{b.op, {v, b.args[1]}}};
        edge.head = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(child)}};
        edge.variable_names = {"x", "v"};
        out.push_back(std::move(edge));
        it = edges.emplace(key, child).first;
      }
      node = it->second;
    }
    kb::DatalogRule leaf;
    leaf.name = rule.name;
    leaf.body = {{x, kb::RuleTerm::term(type), kb::RuleTerm::term(node)}};
    leaf.head = {{x, rule.head[0].p, rule.head[0].o}};
    leaf.variable_names = {"x"};
    out.push_back(std::move(leaf));
  }
  return out;
}

Action parse_action(const std::string& name) {
  for (Action a : {Action::kContinue, Action::kSlowDown, Action::kChangePlan,
                   Action::kReturnToEmergencyWaypoint, Action::kStop}) {
    if (action_name(a) == name) return a;
  }
  return Action::kContinue;
}

Action ml_only_action(const std::string& fault_class) {
  if (fault_class == "AbNormalFlatyre" || fault_class == "AbNormalOdomDrift") {
    return Action::kReturnToEmergencyWaypoint;
  }
  if (fault_class == "AbNormalLidarIntercept") return Action::kSlowDown;
  if (fault_class == "AbNormalUnseenObstacle") return Action::kChangePlan;
  return Action::kContinue;
}

}  // namespace

const char* diagnoser_mode_name(DiagnoserMode mode) {
  switch (mode) {
    case DiagnoserMode::kTwoTier:
      return "two_tier";
    case DiagnoserMode::kMlOnly:
      return "ml_only";
    case DiagnoserMode::kKbOnly:
      return "kb_only";
  }
  return "two_tier";
}

DiagnoserMode parse_diagnoser_mode(const std::string& name) {
  for (DiagnoserMode m :
       {DiagnoserMode::kTwoTier, DiagnoserMode::kMlOnly, DiagnoserMode::kKbOnly}) {
    if (name == diagnoser_mode_name(m)) return m;
  }
  throw base::InputError(std::string("unknown diagnoser mode ")
                             .append(name)
                             .append(" (two_tier, ml_only or kb_only)"));
}

std::string component_of_class(const std::string& fault_class) {
  static const std::map<std::string, std::string> kTable = {
      {"AbNormalLidarIntercept", "lidar"},
      {"AbNormalImuIntercept", "imu"},
      {"AbNormalOdomDrift", "left_encoder"},
      {"AbNormalFlatyre", "front_right_wheel"},
      {"AbNormalUnseenObstacle", "node_move_base"}};
  const auto it = kTable.find(fault_class);
  return it == kTable.end() ? std::string() : it->second;
}

struct TwoTierDiagnoser::State {
  const ModelBundle& bundle;
  DiagnoserMode mode;
  TwoTierOptions options;
  const ml::Classifier* classifier = nullptr;
  FeatureExtractor extractor;
  std::vector<FeatureRow> pending;
  std::vector<DiagnosisEvent> events_out;
  std::vector<robots::TopicMessage> published;
  std::vector<double> seconds;

  // The knowledge base.
  std::unique_ptr<kb::Store> store;
  std::unique_ptr<kb::Reasoner> reasoner;
  std::size_t base_terms = 0;
  std::map<std::string, double> leaf_accuracy;  // tree rule label -> share of its leaf correct
  std::deque<TickRecord> window;
  std::uint64_t seq = 0;
  std::map<kb::TermId, std::int64_t> tick_time;        // slot -> its tick's time, for fact text
  std::map<std::string, std::int64_t> last_backed_ns;  // fault mode IRI -> last backed tick
  // Classes whose run length over the ticks before is asserted on each new tick (the ontology's
  // jackal:run_length_property), so a rule can ask "for N ticks" without joining N ticks.
  struct CarriedRun {
    std::string class_iri;  // the key across rebuilds, whose term ids change
    kb::TermId class_id = 0, property_id = 0;
    std::int64_t run = 0;  // ticks in a row of the class, up to the newest
  };
  std::vector<CarriedRun> carried_runs;
  struct Ids {
    kb::TermId type, tick, stamp, follows, ml_class, ml_confidence, tree_suggests, ml_suggests,
        symptom_suggests, confirms, backed, recently_backed, intermittent, component, recommends,
        action_name, data_label, leads_to, may_degrade, may_fail;
    std::vector<kb::TermId> features;
    std::vector<std::pair<kb::TermId, std::string>> symptoms;  // class, local name
  } ids{};

  State(const ModelBundle& b, DiagnoserMode m, TwoTierOptions o)
      : bundle(b),
        mode(m),
        options(o),
        extractor(b.feature_set, b.feature_params,
                  [this](const FeatureRow& row) { pending.push_back(row); }) {}

  kb::TermId iri(const std::string& v) { return store->intern(kb::Term::iri(v)); }

  // A fresh individual per tick rather than a ring of reused ones: the store's per-subject lists
  // keep removed rows until it compacts, so a reused subject's list would grow tick by tick.
  kb::TermId tick_iri(std::uint64_t n) { return iri(j("tick_").append(std::to_string(n))); }

  void build_kb() {
    store = std::make_unique<kb::Store>();
    for (const std::string& file : bundle.ontology_files) {
      kb::read_rdf_file(*store, kb::Graph::kAsserted, file);
    }
    const std::vector<kb::SwrlRule> rules = kb::read_swrl_rules(*store, kb::Graph::kAsserted);
    leaf_accuracy.clear();
    for (const kb::SwrlRule& r : rules) {
      // Tree rules carry Weka's leaf counts as comment: "(weight)" or "(weight/errors)".
      double weight = 0.0, errors = 0.0;
      if (r.label.rfind("tree_rule_", 0) == 0 &&
          std::sscanf(r.comment.c_str(), "(%lf/%lf)", &weight, &errors) >= 1 && weight > 0.0) {
        leaf_accuracy[r.label] = std::clamp(1.0 - errors / weight, 0.0, 1.0);
      }
    }
    // The features some rule reads: only they go into the live graph (options.all_features
    // puts every one in), since each triple costs the OWL 2 RL rules a join when it comes and
    // when it goes.
    std::set<kb::TermId> read_by_rules;
    for (const kb::SwrlRule& r : rules) {
      for (const kb::TripleAtom& atom : r.rule.body) {
        if (!atom.p.is_variable) read_by_rules.insert(atom.p.constant);
      }
    }
    reasoner = std::make_unique<kb::Reasoner>(*store);
    reasoner->add_rules(chained_tree_rules(kb::enabled_rules(rules), *store));
    reasoner->materialise();
    // Found again after each rebuild; the run lengths live on, by class IRI.
    const kb::TermId run_length = iri(j("run_length_property"));
    std::vector<CarriedRun> carried;
    for (const kb::Triple& t :
         store->match(kb::Graph::kAsserted, {kb::kAnyTerm, run_length, kb::kAnyTerm})) {
      CarriedRun c{store->dictionary().term(t.s).value, t.s, t.o, 0};
      for (const CarriedRun& old : carried_runs) {
        if (old.class_iri == c.class_iri) c.run = old.run;
      }
      carried.push_back(std::move(c));
    }
    std::sort(carried.begin(), carried.end(),
              [](const CarriedRun& a, const CarriedRun& b) { return a.class_iri < b.class_iri; });
    carried_runs = std::move(carried);
    ids.type = iri(kb::kRdfType);
    ids.tick = iri(j("Tick"));
    ids.stamp = iri(j("has_stamp_ns"));
    ids.follows = iri(j("follows"));
    ids.ml_class = iri(j("has_ml_class"));
    ids.ml_confidence = iri(j("has_ml_confidence"));
    ids.tree_suggests = iri(j("tree_suggests_fault"));
    ids.ml_suggests = iri(j("ml_suggests_fault"));
    ids.symptom_suggests = iri(j("symptom_suggests_fault"));
    ids.confirms = iri(j("confirms_fault"));
    ids.backed = iri(j("backed_by_symptom"));
    ids.recently_backed = iri(j("recently_backed_by_symptom"));
    ids.intermittent = iri(j("intermittent_fault"));
    ids.component = iri(j("diagnoses_component"));
    ids.recommends = iri(j("recommends"));
    ids.action_name = iri(j("has_action_name"));
    ids.data_label = iri(j("has_data_label"));
    ids.leads_to = iri(j("leads_to_state"));
    ids.may_degrade = iri(j("may_cause_degradation_of"));
    ids.may_fail = iri(j("may_cause_failure_of"));
    ids.features.clear();
    for (const FeatureDefinition& d : extractor.definitions()) {
      const kb::TermId p = iri(feature_property_iri(d.name));
      ids.features.push_back(options.all_features || read_by_rules.count(p) ? p : kb::kAnyTerm);
    }
    ids.symptoms.clear();
    for (const char* s :
         {"TelemetryGap", "LidarFaulty", "ImuDataInterrupted", "ImuDataLost", "ImuDrift"}) {
      ids.symptoms.emplace_back(iri(j(s)), s);
    }
    base_terms = store->dictionary().size();
  }

  MlResult run_ml(const FeatureRow& row) const {
    const ml::Dataset& header = classifier->header();
    std::vector<double> x(header.attributes.size(), std::numeric_limits<double>::quiet_NaN());
    std::size_t f = 0;
    for (std::size_t a = 0; a < x.size() && f < row.values.size(); ++a) {
      if (a == header.class_index) continue;
      const double v = row.values[f++];
      x[a] = std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
    }
    MlResult out;
    out.distribution = classifier->distribution(x);
    const auto best = static_cast<std::size_t>(
        std::max_element(out.distribution.begin(), out.distribution.end()) -
        out.distribution.begin());
    out.fault_class = header.class_attribute().values.at(best);
    out.confidence = out.distribution[best];
    return out;
  }

  double ml_probability(const TickRecord& rec, const std::string& fault_class) const {
    if (!rec.ml) return 0.0;
    const auto& values = classifier->header().class_attribute().values;
    for (std::size_t i = 0; i < values.size() && i < rec.ml->distribution.size(); ++i) {
      if (values[i] == fault_class) return rec.ml->distribution[i];
    }
    return 0.0;
  }

  // The tick's own triples (its link to the tick before is made by the caller).
  void make_triples(TickRecord& rec) {
    rec.own.clear();
    rec.own.push_back({rec.id, ids.type, ids.tick});
    rec.own.push_back(
        {rec.id, ids.stamp,
         store->intern(kb::Term::literal(std::to_string(rec.time_ns), kb::kXsdInteger))});
    for (std::size_t i = 0; i < rec.values.size() && i < ids.features.size(); ++i) {
      // Missing: no value, so no rule tests it.
      if (ids.features[i] == kb::kAnyTerm || !std::isfinite(rec.values[i])) continue;
      rec.own.push_back({rec.id, ids.features[i],
                         store->intern(kb::number_literal(rec.values[i], kb::kXsdDouble))});
    }
    for (const std::string& mode_iri : rec.recently_backed) {
      rec.own.push_back({rec.id, ids.recently_backed, iri(mode_iri)});
    }
    for (std::size_t i = 0; i < rec.runs_before.size() && i < carried_runs.size(); ++i) {
      rec.own.push_back(
          {rec.id, carried_runs[i].property_id,
           store->intern(kb::Term::literal(std::to_string(rec.runs_before[i]), kb::kXsdInteger))});
    }
    if (rec.ml) {
      rec.own.push_back(
          {rec.id, ids.ml_class, store->intern(kb::Term::literal(rec.ml->fault_class))});
      rec.own.push_back({rec.id, ids.ml_confidence,
                         store->intern(kb::number_literal(rec.ml->confidence, kb::kXsdDouble))});
    }
  }

  void add_tick(TickRecord& rec) {
    make_triples(rec);
    std::vector<kb::Triple> batch = rec.own;
    rec.incoming.reset();
    if (!window.empty()) {
      window.back().incoming = kb::Triple{rec.id, ids.follows, window.back().id};
      batch.push_back(*window.back().incoming);
    }
    reasoner->add(kb::Graph::kLive, batch);
    tick_time[rec.id] = rec.time_ns;
  }

  void rebuild() {
    std::deque<TickRecord> kept = std::move(window);
    window.clear();
    tick_time.clear();
    build_kb();
    std::uint64_t s = seq - kept.size();
    for (TickRecord& rec : kept) {
      rec.id = tick_iri(s++);
      add_tick(rec);
      window.push_back(std::move(rec));
    }
  }

  std::string text(kb::TermId id) const {
    const auto it = tick_time.find(id);
    if (it != tick_time.end()) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "tick@%.1fs", base::seconds(it->second));
      return buf;
    }
    const kb::Term& t = store->dictionary().term(id);
    return t.is_literal() ? t.value : kb::local_name(t.value);
  }

  std::string fact_text(const kb::Triple& t) const {
    if (t.p == ids.type) return text(t.o) + "(" + text(t.s) + ")";
    return text(t.p) + "(" + text(t.s) + ", " + text(t.o) + ")";
  }

  std::vector<kb::TermId> objects(kb::Graph g, kb::TermId s, kb::TermId p) const {
    std::vector<kb::TermId> out;
    store->for_each_match(g, {s, p, kb::kAnyTerm},
                          [&](const kb::Triple& t) { out.push_back(t.o); });
    std::sort(out.begin(), out.end());
    return out;
  }
  bool holds(kb::TermId s, kb::TermId p, kb::TermId o) const {
    for (kb::Graph g : kb::kAllGraphs) {
      if (store->contains(g, {s, p, o})) return true;
    }
    return false;
  }

  // The rules and the stated facts under `roots`, walking their explanations breadth first.
  void explain(const std::vector<kb::Triple>& roots, DiagnosisEvent& event) const {
    std::set<kb::Triple> seen;
    std::deque<kb::Triple> queue(roots.begin(), roots.end());
    std::set<std::string> rules_seen;
    while (!queue.empty() && event.facts.size() < options.max_facts) {
      const kb::Triple t = queue.front();
      queue.pop_front();
      if (!seen.insert(t).second) continue;
      const kb::Explanation* why = reasoner->explain(t);
      if (why == nullptr) {
        event.facts.push_back(fact_text(t));
        continue;
      }
      // The tree's edge steps are how its rules are evaluated, not rules of the model: the
      // leaf's rule names the tree's part.
      if (why->rule.rfind(kTreeNodePrefix, 0) != 0 && rules_seen.insert(why->rule).second) {
        event.rules.push_back(why->rule);
      }
      for (const kb::Triple& premise : why->premises) queue.push_back(premise);
    }
  }

  std::vector<std::string> cause_chain(kb::TermId fault) const {
    std::vector<std::string> chain{text(fault)};
    std::set<kb::TermId> visited;
    std::vector<kb::TermId> next = objects(kb::Graph::kAsserted, fault, ids.leads_to);
    while (!next.empty() && visited.insert(next.front()).second && chain.size() < 8) {
      const kb::TermId state = next.front();
      chain.push_back(text(state));
      next = objects(kb::Graph::kAsserted, state, ids.may_degrade);
      if (next.empty()) next = objects(kb::Graph::kAsserted, state, ids.may_fail);
    }
    return chain;
  }

  // Conflict resolution among the confirmed faults of a tick: agreement of the two tiers, then
  // either tier with an expert symptom, then persistence; ties by the ML probability.
  int evidence_rank(kb::TermId tick, kb::TermId fault) const {
    const bool by_ml = holds(tick, ids.ml_suggests, fault);
    const bool by_tree = holds(tick, ids.tree_suggests, fault);
    const bool by_symptom = holds(tick, ids.symptom_suggests, fault);
    if (by_ml && by_tree) return 4;
    if (by_ml && by_symptom) return 3;
    if (by_tree && by_symptom) return 2;
    return 1;
  }

  DiagnosisEvent conclude(const TickRecord& rec) {
    DiagnosisEvent event;
    event.time = base::seconds(rec.time_ns);
    event.diagnoser = diagnoser_mode_name(mode);
    const kb::TermId tick = rec.id;
    std::vector<kb::Triple> roots;

    std::optional<kb::TermId> chosen;
    std::pair<int, double> best{0, -1.0};
    for (kb::TermId f : objects(kb::Graph::kInferred, tick, ids.confirms)) {
      const auto labels = objects(kb::Graph::kAsserted, f, ids.data_label);
      if (labels.empty()) continue;
      const std::pair<int, double> key{evidence_rank(tick, f),
                                       ml_probability(rec, text(labels.front()))};
      if (key > best) {
        best = key;
        chosen = f;
      }
    }
    const kb::TermId tree_class = [&] {
      for (const std::string& label : dataset_class_labels()) {
        const kb::TermId c = store->intern(kb::Term::iri(row_class_iri(label)));
        if (holds(tick, ids.type, c)) return c;
      }
      return kb::kAnyTerm;
    }();
    if (chosen) {
      event.fault_class = text(objects(kb::Graph::kAsserted, *chosen, ids.data_label).front());
      roots.push_back({tick, ids.confirms, *chosen});
      for (kb::TermId c : objects(kb::Graph::kInferred, tick, ids.component)) {
        event.component = text(c);
        roots.push_back({tick, ids.component, c});
        break;
      }
      event.intermittent = holds(tick, ids.intermittent, *chosen);
      if (event.intermittent) roots.push_back({tick, ids.intermittent, *chosen});
      event.cause_chain = cause_chain(*chosen);
    } else if (tree_class != kb::kAnyTerm) {
      roots.push_back({tick, ids.type, tree_class});
    }
    for (const auto& [symptom, name] : ids.symptoms) {
      if (holds(tick, ids.type, symptom)) roots.push_back({tick, ids.type, symptom});
    }
    // The action: the most severe recommended, but the mildest for an intermittent fault, so the
    // mission continues through a fault that comes and goes.
    std::vector<Action> actions;
    for (kb::TermId a : objects(kb::Graph::kInferred, tick, ids.recommends)) {
      const auto names = objects(kb::Graph::kAsserted, a, ids.action_name);
      if (names.empty()) continue;
      actions.push_back(parse_action(text(names.front())));
      roots.push_back({tick, ids.recommends, a});
    }
    if (!actions.empty()) {
      event.action = event.intermittent ? *std::min_element(actions.begin(), actions.end())
                                        : *std::max_element(actions.begin(), actions.end());
    }
    // Confidence: the ML tier's probability of the class (two_tier); the tree leaf's share of
    // correct training rows when the tree agrees with the class (kb_only), its complement if not.
    if (mode == DiagnoserMode::kTwoTier) {
      event.confidence = ml_probability(rec, event.fault_class);
    } else if (tree_class != kb::kAnyTerm) {
      const kb::Explanation* why = reasoner->explain({tick, ids.type, tree_class});
      const auto it = why ? leaf_accuracy.find(why->rule) : leaf_accuracy.end();
      const double accuracy = it == leaf_accuracy.end() ? 0.5 : it->second;
      event.confidence = text(tree_class) == event.fault_class ? accuracy : 1.0 - accuracy;
    }
    explain(roots, event);
    return event;
  }

  DiagnosisEvent ml_only_event(const FeatureRow& row, const MlResult& ml) const {
    DiagnosisEvent event;
    event.time = base::seconds(row.time_ns);
    event.diagnoser = diagnoser_mode_name(mode);
    event.fault_class = ml.fault_class;
    event.component = component_of_class(ml.fault_class);
    event.action = ml_only_action(ml.fault_class);
    event.confidence = ml.confidence;
    event.rules.push_back(std::string("ml:").append(bundle.chosen_algorithm));
    char buf[96];
    std::snprintf(buf, sizeof buf, "p(%s) = %.3f", ml.fault_class.c_str(), ml.confidence);
    event.facts.emplace_back(buf);
    return event;
  }

  void publish(const DiagnosisEvent& e, std::int64_t time_ns, bool stale) {
    robots::DiagnosticStatus status;
    status.level = stale                      ? robots::DiagnosticStatus::kStale
                   : e.fault_class == kNormal ? robots::DiagnosticStatus::kOk
                   : e.intermittent           ? robots::DiagnosticStatus::kWarn
                                              : robots::DiagnosticStatus::kError;
    status.name = std::string(robots::kDiagnoserStatusPrefix).append(e.diagnoser);
    status.message = e.fault_class + " -> " + std::string(action_name(e.action));
    status.hardware_id = e.component;
    auto join = [](const std::vector<std::string>& v) {
      std::string out;
      for (const std::string& s : v) out.append(out.empty() ? "" : ", ").append(s);
      return out;
    };
    char conf[32];
    std::snprintf(conf, sizeof conf, "%.3f", e.confidence);
    status.values = {{"class", e.fault_class},
                     {"component", e.component},
                     {"action", std::string(action_name(e.action))},
                     {"confidence", conf},
                     {"intermittent", e.intermittent ? "true" : "false"},
                     {"cause_chain", join(e.cause_chain)},
                     {"rules", join(e.rules)}};
    robots::DiagnosticArray array;
    array.header.stamp_ns = time_ns;
    array.status.push_back(std::move(status));
    robots::TopicMessage msg;
    msg.topic = robots::topics::kDiagnostics;
    msg.time_ns = time_ns;
    msg.message = std::move(array);
    published.push_back(std::move(msg));
  }

  void process(const FeatureRow& row) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<MlResult> ml;
    if (classifier != nullptr && mode != DiagnoserMode::kKbOnly) ml = run_ml(row);
    DiagnosisEvent event;
    bool stale = false;
    if (mode == DiagnoserMode::kMlOnly) {
      event = ml_only_event(row, *ml);
    } else {
      if (store->dictionary().size() > base_terms + options.rebuild_after_terms) rebuild();
      if (window.size() >= options.window_ticks) {
        std::vector<kb::Triple> gone = window.front().own;
        if (window.front().incoming) gone.push_back(*window.front().incoming);
        reasoner->remove(kb::Graph::kLive, gone);
        tick_time.erase(window.front().id);
        window.pop_front();
      }
      TickRecord rec;
      rec.time_ns = row.time_ns;
      rec.values = row.values;
      rec.ml = ml;
      rec.id = tick_iri(seq);
      const std::int64_t window_ns =
          static_cast<std::int64_t>(options.window_ticks) * extractor.tick_ns();
      for (const auto& [mode_iri, at_ns] : last_backed_ns) {
        if (at_ns < rec.time_ns && rec.time_ns - at_ns < window_ns) {
          rec.recently_backed.push_back(mode_iri);
        }
      }
      for (const CarriedRun& c : carried_runs) rec.runs_before.push_back(c.run);
      add_tick(rec);
      window.push_back(std::move(rec));
      event = conclude(window.back());
      for (kb::TermId f : objects(kb::Graph::kInferred, window.back().id, ids.backed)) {
        last_backed_ns[store->dictionary().term(f).value] = window.back().time_ns;
      }
      for (CarriedRun& c : carried_runs) {
        c.run = holds(window.back().id, ids.type, c.class_id) ? c.run + 1 : 0;
      }
      stale = holds(window.back().id, ids.type, ids.symptoms.front().first);
    }
    ++seq;
    publish(event, row.time_ns, stale);
    events_out.push_back(std::move(event));
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }

  std::vector<DiagnosisEvent> drain() {
    for (const FeatureRow& row : pending) process(row);
    pending.clear();
    return std::exchange(events_out, {});
  }
};

TwoTierDiagnoser::TwoTierDiagnoser(const ModelBundle& bundle, DiagnoserMode mode,
                                   TwoTierOptions options)
    : state_(std::make_unique<State>(bundle, mode, options)) {
  const std::string expected = feature_fingerprint(bundle.feature_set, bundle.feature_params);
  if (bundle.fingerprint != expected) {
    throw base::InputError(std::string("model bundle: feature fingerprint ")
                               .append(bundle.fingerprint)
                               .append(" is not this feature set's ")
                               .append(expected));
  }
  if (options.window_ticks < 3) {
    throw base::InputError("two-tier diagnoser: the window must hold at least 3 ticks");
  }
  if (mode != DiagnoserMode::kKbOnly) {
    const auto it = bundle.classifiers.find(bundle.chosen_algorithm);
    if (it == bundle.classifiers.end() || !it->second || !it->second->trained()) {
      throw base::InputError(
          std::string("model bundle: no trained classifier ").append(bundle.chosen_algorithm));
    }
    state_->classifier = it->second.get();
    const ml::Dataset& header = state_->classifier->header();
    if (header.attributes.size() != state_->extractor.definitions().size() + 1) {
      throw base::InputError(std::string("model bundle: classifier ")
                                 .append(bundle.chosen_algorithm)
                                 .append(" was not trained on the ")
                                 .append(feature_set_name(bundle.feature_set))
                                 .append(" features"));
    }
  }
  if (mode != DiagnoserMode::kMlOnly) state_->build_kb();
}

TwoTierDiagnoser::~TwoTierDiagnoser() = default;

std::string_view TwoTierDiagnoser::name() const { return diagnoser_mode_name(state_->mode); }

std::vector<DiagnosisEvent> TwoTierDiagnoser::on_message(const robots::TopicMessage& msg) {
  state_->extractor.on_message(msg);
  return state_->drain();
}

std::vector<DiagnosisEvent> TwoTierDiagnoser::advance_to(std::int64_t time_ns) {
  state_->extractor.advance_to(time_ns);
  return state_->drain();
}

std::vector<robots::TopicMessage> TwoTierDiagnoser::take_published() {
  return std::exchange(state_->published, {});
}

const std::vector<double>& TwoTierDiagnoser::tick_seconds() const { return state_->seconds; }

std::size_t TwoTierDiagnoser::live_triples() const {
  return state_->store ? state_->store->size(kb::Graph::kLive) : 0;
}

std::size_t TwoTierDiagnoser::inferred_triples() const {
  return state_->store ? state_->store->size(kb::Graph::kInferred) : 0;
}

std::size_t TwoTierDiagnoser::dictionary_terms() const {
  return state_->store ? state_->store->dictionary().size() : 0;
}

}  // namespace faultbench::diagnosis::internal
