#include "diagnosis/internal/two_tier_diagnoser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/internal/tick_conclusions.h"
#include "diagnosis/internal/tick_graph.h"
#include "robots/diagnoser_arrays.h"
#include "robots/topics.h"

namespace faultbench::diagnosis::internal {

namespace {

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
  std::vector<std::string> ml_classes;  // the classifier's class values
  FeatureExtractor extractor;
  std::unique_ptr<TickGraph> graph;  // the knowledge tier (two_tier, kb_only)
  std::vector<FeatureRow> pending;
  std::vector<DiagnosisEvent> events_out;
  std::vector<robots::TopicMessage> published;
  std::vector<base::CpuWallSeconds> tick_times;

  State(const ModelBundle& b, DiagnoserMode m, TwoTierOptions o)
      : bundle(b),
        mode(m),
        options(o),
        extractor(b.feature_set, b.feature_params,
                  [this](const FeatureRow& row) { pending.push_back(row); }) {}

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
    const base::Stopwatch stopwatch;
    std::optional<MlResult> ml;
    if (classifier != nullptr && mode != DiagnoserMode::kKbOnly) ml = run_ml(row);
    DiagnosisEvent event;
    bool stale = false;
    if (mode == DiagnoserMode::kMlOnly) {
      event = ml_only_event(row, *ml);
    } else {
      const TickRecord& tick = graph->add(row.time_ns, row.values, std::move(ml));
      event = conclude(*graph, tick, mode, ml_classes, options.max_facts);
      // TelemetryGap, the first symptom: the diagnosis is stale.
      stale = graph->holds(tick.id, graph->ids().type, graph->ids().symptoms.front().first);
    }
    publish(event, row.time_ns, stale);
    events_out.push_back(std::move(event));
    tick_times.push_back(stopwatch.elapsed());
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
    state_->ml_classes = header.class_attribute().values;
    if (header.attributes.size() != state_->extractor.definitions().size() + 1) {
      throw base::InputError(std::string("model bundle: classifier ")
                                 .append(bundle.chosen_algorithm)
                                 .append(" was not trained on the ")
                                 .append(feature_set_name(bundle.feature_set))
                                 .append(" features"));
    }
  }
  if (mode != DiagnoserMode::kMlOnly) {
    std::vector<std::string> feature_names;
    for (const FeatureDefinition& d : state_->extractor.definitions()) {
      feature_names.push_back(d.name);
    }
    state_->graph = std::make_unique<TickGraph>(bundle, std::move(feature_names),
                                                state_->extractor.tick_ns(), options);
  }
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

const std::vector<base::CpuWallSeconds>& TwoTierDiagnoser::tick_times() const {
  return state_->tick_times;
}

std::size_t TwoTierDiagnoser::live_triples() const {
  return state_->graph ? state_->graph->store().size(kb::Graph::kLive) : 0;
}

std::size_t TwoTierDiagnoser::inferred_triples() const {
  return state_->graph ? state_->graph->store().size(kb::Graph::kInferred) : 0;
}

std::size_t TwoTierDiagnoser::dictionary_terms() const {
  return state_->graph ? state_->graph->store().dictionary().size() : 0;
}

}  // namespace faultbench::diagnosis::internal
