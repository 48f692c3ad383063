#pragma once
// A diagnoser's output on one run, kept compactly so that it can be scored again under another
// persistence rule without simulating again (the operating curve, diagnosis/sweep_curves.h).
// A segment is a maximal run of consecutive ticks that carry the same (class, component) events
// in the same order; its ticks lie evenly from first_s to last_s, as a diagnoser's fixed tick
// rate puts them. Replayed, a segment gives back each tick's events, and score_run gives the
// figures it gave live (the tests compare them).

#include <string>
#include <utility>
#include <vector>

#include "diagnosis/diagnosis_event.h"

namespace faultbench::diagnosis {

struct TickSegment {
  double first_s = 0.0, last_s = 0.0;  // s, the first and last tick's times
  int ticks = 0;
  std::vector<std::pair<std::string, std::string>> events;  // (class, component) per event
  bool operator==(const TickSegment&) const = default;
};

// The segments of events (in time order, a tick = the events of one time).
std::vector<TickSegment> tick_segments(const std::vector<DiagnosisEvent>& events);

// The ticks' events back: each segment's ticks evenly from first_s to last_s, each with its
// (class, component) events named for `diagnoser`.
std::vector<DiagnosisEvent> replay_events(const std::string& diagnoser,
                                          const std::vector<TickSegment>& segments);

// The segments as JSON text ([[first_s, last_s, ticks, [[class, component], ...]], ...]) and
// back; base::InputError naming `source` for text that is not such a list.
std::string tick_segments_json(const std::vector<TickSegment>& segments);
std::vector<TickSegment> tick_segments_from_json(const std::string& text,
                                                 const std::string& source);

}  // namespace faultbench::diagnosis
