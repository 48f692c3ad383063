#include "experiments/kb_scale.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "base/random.h"
#include "base/sim_time.h"
#include "base/stopwatch.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/store.h"

namespace faultbench::experiments {

namespace {

using base::seconds_since;

constexpr const char* kJackal = "http://faultbench.org/ontology/jackal#";
constexpr double kBytesPerMb = 1e6;
constexpr double kSampleRateHz = 10.0;  // odometry/filtered's rate, which the rows follow

// One message of a telemetry row as the ontology models it: an observation of its topic.
struct MessageShape {
  const char* observation_class;
  const char* topic;
  std::vector<const char*> readings;  // data properties, in the row's column order
  bool integer_readings = false;      // xsd:integer (a status code) rather than xsd:double
};

// A row holds the three topics the reference experiment kept (cmd_drive, odometry/filtered,
// move_base/status) and the motor feedback: 4 observations, 10 readings.
const std::vector<MessageShape>& row_shape() {
  static const std::vector<MessageShape> kShapes = {
      {"CmdDriveObservation", "topic_cmd_drive", {"has_cmd_drive_left", "has_cmd_drive_right"}},
      {"FeedbackObservation",
       "topic_feedback",
       {"has_feedback_l_current", "has_feedback_r_current", "has_feedback_l_m_temperature",
        "has_feedback_r_m_temperature"}},
      {"FilteredOdometryObservation",
       "topic_odometry_filtered",
       {"has_filtered_linear_x", "has_filtered_angular_z", "has_filtered_yaw_variance"}},
      {"MoveBaseStatusObservation", "topic_move_base_status", {"has_move_base_status"}, true},
  };
  return kShapes;
}

std::string shortest(double value) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return {buf, result.ptr};
}

// Ids of the vocabulary a row uses, interned once.
struct RowVocabulary {
  struct Message {
    kb::TermId observation_class, topic;
    std::vector<kb::TermId> readings;
    bool integer_readings;
  };
  kb::TermId type, observation_of, stamp_ns;
  std::vector<Message> messages;

  explicit RowVocabulary(kb::Store& store) {
    const auto iri = [&store](const char* local) {
      return store.intern(kb::Term::iri(std::string(kJackal).append(local)));
    };
    type = store.intern(kb::Term::iri(kb::kRdfType));
    observation_of = iri("is_observation_of");
    stamp_ns = iri("has_stamp_ns");
    for (const MessageShape& shape : row_shape()) {
      Message message{iri(shape.observation_class), iri(shape.topic), {}, shape.integer_readings};
      for (const char* reading : shape.readings) message.readings.push_back(iri(reading));
      messages.push_back(std::move(message));
    }
  }
};

// Deterministic telemetry of a robot driving at 0.4 m/s with sensor noise, in row_shape()'s
// column order: wheel commands, motor currents and temperatures, filtered velocities and yaw
// variance, goal status (actionlib ACTIVE, an integer).
class SyntheticTelemetry {
 public:
  explicit SyntheticTelemetry(std::uint64_t seed) : rng_(base::Rng(seed).child("kb_scale")) {}

  std::array<double, 10> row() {
    const double wheel = 0.4 / 0.098;  // rad/s for 0.4 m/s on the Jackal's wheels
    return {wheel + rng_.normal(0.0, 0.05),
            wheel + rng_.normal(0.0, 0.05),
            1.2 + rng_.normal(0.0, 0.1),
            1.2 + rng_.normal(0.0, 0.1),
            35.0 + rng_.normal(0.0, 0.5),
            35.0 + rng_.normal(0.0, 0.5),
            0.4 + rng_.normal(0.0, 0.01),
            rng_.normal(0.0, 0.05),
            1e-4 + std::abs(rng_.normal(0.0, 1e-5)),
            1.0};
  }

 private:
  base::Rng rng_;
};

// Builds the triples of row `index`: one observation individual per message, so a new row never
// gives an existing individual a second value. Returns the row's size as a CSV line (stamp and
// readings, comma-separated), the raw data it stands for.
std::size_t row_triples(kb::Store& store, const RowVocabulary& vocabulary,
                        SyntheticTelemetry& telemetry, std::size_t index,
                        std::vector<kb::Triple>* out) {
  const auto values = telemetry.row();
  const std::string stamp = std::to_string(
      static_cast<long long>(base::nanoseconds(static_cast<double>(index) / kSampleRateHz)));
  const kb::TermId stamp_id = store.intern(kb::Term::literal(stamp, kb::kXsdInteger));
  std::size_t csv_bytes = stamp.size() + 1;  // each field and its comma or newline
  std::size_t column = 0;
  for (std::size_t m = 0; m < vocabulary.messages.size(); ++m) {
    const RowVocabulary::Message& message = vocabulary.messages[m];
    const kb::TermId observation = store.intern(kb::Term::iri(std::string(kJackal)
                                                                  .append("obs_")
                                                                  .append(std::to_string(index))
                                                                  .append("_")
                                                                  .append(std::to_string(m))));
    out->push_back({observation, vocabulary.type, message.observation_class});
    out->push_back({observation, vocabulary.observation_of, message.topic});
    out->push_back({observation, vocabulary.stamp_ns, stamp_id});
    for (const kb::TermId reading : message.readings) {
      const double value = values[column++];
      const bool integral = message.integer_readings;
      const std::string lexical =
          integral ? std::to_string(static_cast<long long>(value)) : shortest(value);
      csv_bytes += lexical.size() + 1;
      out->push_back(
          {observation, reading,
           store.intern(kb::Term::literal(lexical, integral ? kb::kXsdInteger : kb::kXsdDouble))});
    }
  }
  return csv_bytes;
}

// The ontology's size as Turtle: the asserted graph (the Jackal ontology) and the live samples.
// Written with the prefixes the ontology file declares, as a user saving it would.
std::size_t turtle_bytes(const kb::Store& store) {
  static const std::vector<kb::Prefix> kPrefixes = {
      {"jackal", kJackal},
      {"rdf", "http://www.w3.org/1999/02/22-rdf-syntax-ns#"},
      {"rdfs", "http://www.w3.org/2000/01/rdf-schema#"},
      {"owl", "http://www.w3.org/2002/07/owl#"},
      {"xsd", "http://www.w3.org/2001/XMLSchema#"}};
  return kb::write_rdf_string(store, kb::Graph::kAsserted, kb::RdfSyntax::kTurtle, kPrefixes)
             .size() +
         kb::write_rdf_string(store, kb::Graph::kLive, kb::RdfSyntax::kTurtle, kPrefixes).size();
}

KbScaleRow run_size(const KbScaleOptions& options, double target_mb) {
  kb::Store store;
  kb::read_rdf_file(store, kb::Graph::kAsserted, options.ontology_path);
  const RowVocabulary vocabulary(store);
  SyntheticTelemetry telemetry(options.seed);
  KbScaleRow row;
  row.target_mb = target_mb;

  std::size_t raw_bytes = 0;
  std::vector<kb::Triple> triples;
  const auto populate = [&](std::size_t until) {
    for (; row.samples < until; ++row.samples) {
      triples.clear();
      raw_bytes += row_triples(store, vocabulary, telemetry, row.samples, &triples);
      for (const kb::Triple& t : triples) store.add(kb::Graph::kLive, t);
    }
  };
  // Turtle bytes per row, measured on a first few rows, say how many rows reach the target;
  // one correction after measuring again absorbs what the first estimate missed.
  const std::size_t empty_bytes = turtle_bytes(store);
  const double target_bytes = target_mb * kBytesPerMb;
  constexpr std::size_t kCalibrationRows = 20;
  populate(kCalibrationRows);
  for (int pass = 0; pass < 2; ++pass) {
    const double filled = static_cast<double>(turtle_bytes(store));
    const double per_row =
        (filled - static_cast<double>(empty_bytes)) / static_cast<double>(row.samples);
    if (filled >= target_bytes) break;
    populate(row.samples + static_cast<std::size_t>(std::ceil((target_bytes - filled) / per_row)));
  }
  row.ontology_mb = static_cast<double>(turtle_bytes(store)) / kBytesPerMb;
  row.raw_mb = static_cast<double>(raw_bytes) / kBytesPerMb;
  row.triples = store.size(kb::Graph::kAsserted) + store.size(kb::Graph::kLive);

  kb::Reasoner reasoner(store);
  const auto start = std::chrono::steady_clock::now();
  row.inferred = reasoner.materialise().inferred;
  row.materialise_seconds = seconds_since(start);

  std::vector<double> times;
  for (std::size_t i = 0; i < options.timed_samples; ++i) {
    triples.clear();
    row_triples(store, vocabulary, telemetry, row.samples + i, &triples);
    const auto added = std::chrono::steady_clock::now();
    reasoner.add(kb::Graph::kLive, triples);
    times.push_back(seconds_since(added));
  }
  if (!times.empty()) {
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    row.incremental_sample_seconds = times[times.size() / 2];
  }
  std::size_t index_bytes = 0;
  std::size_t stored = 0;
  for (const kb::Graph g : kb::kAllGraphs) {
    index_bytes += store.index_bytes(g);
    stored += store.size(g);
  }
  row.index_bytes_per_triple = static_cast<double>(index_bytes) / static_cast<double>(stored);
  return row;
}

}  // namespace

std::vector<KbScaleRow> run_kb_scale(const KbScaleOptions& options,
                                     const std::function<void(const KbScaleRow&)>& on_row) {
  for (const double size : options.sizes_mb) {
    if (!(size > 0.0)) {
      throw base::InputError("kb scale: sizes must be positive numbers of MB, not " +
                             shortest(size));
    }
  }
  std::vector<KbScaleRow> rows;
  for (const double size : options.sizes_mb) {
    rows.push_back(run_size(options, size));
    if (on_row) on_row(rows.back());
  }
  return rows;
}

}  // namespace faultbench::experiments
