#pragma once
// Features from telemetry: a FeatureExtractor is fed robots::TopicMessage values one at a time
// and, at a fixed tick rate on the message clock, emits a row of doubles. Ticks fall on the
// multiples of the tick period (0, 100 ms, 200 ms, ... at 10 Hz); the row of tick T sees every
// message with time_ns <= T, and is emitted when the first message after T arrives (or on
// advance_to). Live and recorded runs therefore give the same rows. Every feature is computed
// from per-topic state at the tick, so the order of messages of different topics with equal
// stamps does not matter.
//
// Missing data: a held value stays at its last message and the topic's age_s grows; before a
// topic's first message its features are NaN (ARFF '?'). docs/diagnosis.md lists each set.

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "diagnosis/route_reference.h"
#include "robots/messages.h"

namespace faultbench::diagnosis {

// The two feature sets: the reference experiment's three topics, and the bench's own.
enum class FeatureSetKind { kPaper, kExtended };

// "paper" or "extended".
const char* feature_set_name(FeatureSetKind kind);
// The kind of a name; throws base::InputError naming the name otherwise.
FeatureSetKind parse_feature_set(const std::string& name);

struct FeatureParams {
  double tick_hz = 10.0;              // rows per second of message time
  double rate_window_s = 2.0;         // s, sliding window of the message rates
  double residual_window_s = 1.0;     // s, sliding window of the means and residuals
  RouteReferenceParams route{};       // the route residuals' places and learning
  double route_pose_max_age_s = 1.0;  // s; an older amcl_pose places the robot nowhere
};

// One column of a row.
struct FeatureDefinition {
  std::string name;     // ARFF attribute name
  std::string unit;     // "rad/s", "s", "1" ...
  std::string meaning;  // one line
};

// One tick's row: values[i] is definitions()[i]; NaN is missing.
struct FeatureRow {
  std::int64_t time_ns = 0;
  std::vector<double> values;
};

// The ordered definitions of a feature set.
std::vector<FeatureDefinition> feature_definitions(FeatureSetKind kind);

// The topics a feature set reads (a recorded run needs only these files).
std::set<std::string> feature_topics(FeatureSetKind kind);

// A stable identity of a set and its parameters: "<name>-<16 hex digits>", a 64-bit FNV-1a hash
// of the names, units and parameters. A model trained on one fingerprint must refuse another.
std::string feature_fingerprint(FeatureSetKind kind, const FeatureParams& params);

class FeatureExtractor {
 public:
  using RowCallback = std::function<void(const FeatureRow&)>;

  // on_row receives each row as its tick closes (the reference is valid during the call).
  FeatureExtractor(FeatureSetKind kind, FeatureParams params, RowCallback on_row);
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) noexcept;
  FeatureExtractor& operator=(FeatureExtractor&&) noexcept;

  // Emits the rows of the ticks before msg.time_ns, then takes the message in. A message older
  // than a tick already emitted (out-of-order stamp) is taken as it comes; it never crashes.
  void on_message(const robots::TopicMessage& msg);
  // Emits every tick <= now_ns not yet emitted: the caller promises no message with time_ns <=
  // now_ns is still to come (the end of a run, or a live clock with no traffic).
  void advance_to(std::int64_t now_ns);
  // The row as it would be at now_ns, without emitting or changing anything.
  FeatureRow row_at(std::int64_t now_ns) const;

  FeatureSetKind kind() const;
  const std::vector<FeatureDefinition>& definitions() const;
  std::string fingerprint() const;
  // The tick period (ns).
  std::int64_t tick_ns() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace faultbench::diagnosis
