#include "diagnosis/tick_segments.h"

#include <nlohmann/json.hpp>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::diagnosis {

std::vector<TickSegment> tick_segments(const std::vector<DiagnosisEvent>& events) {
  std::vector<TickSegment> out;
  for (std::size_t i = 0; i < events.size();) {
    const double time = events[i].time;
    FB_CHECK(out.empty() || time > out.back().last_s);  // in time order
    std::vector<std::pair<std::string, std::string>> tick;
    for (; i < events.size() && events[i].time == time; ++i)
      tick.emplace_back(events[i].fault_class, events[i].component);
    if (!out.empty() && out.back().events == tick) {
      out.back().last_s = time;
      ++out.back().ticks;
    } else {
      out.push_back({time, time, 1, std::move(tick)});
    }
  }
  return out;
}

std::vector<DiagnosisEvent> replay_events(const std::string& diagnoser,
                                          const std::vector<TickSegment>& segments) {
  std::vector<DiagnosisEvent> out;
  for (const TickSegment& s : segments) {
    for (int k = 0; k < s.ticks; ++k) {
      // The last tick is last_s itself: no rounding moves a segment's end.
      const double time = k + 1 == s.ticks
                              ? s.last_s
                              : s.first_s + (s.last_s - s.first_s) * k / std::max(1, s.ticks - 1);
      for (const auto& [fault_class, component] : s.events) {
        DiagnosisEvent e;
        e.time = time;
        e.diagnoser = diagnoser;
        e.fault_class = fault_class;
        e.component = component;
        out.push_back(std::move(e));
      }
    }
  }
  return out;
}

std::string tick_segments_json(const std::vector<TickSegment>& segments) {
  nlohmann::json j = nlohmann::json::array();
  for (const TickSegment& s : segments) {
    nlohmann::json events = nlohmann::json::array();
    for (const auto& [c, component] : s.events) events.push_back({c, component});
    j.push_back({s.first_s, s.last_s, s.ticks, events});
  }
  return j.dump();
}

std::vector<TickSegment> tick_segments_from_json(const std::string& text,
                                                 const std::string& source) {
  std::vector<TickSegment> out;
  try {
    for (const auto& s : nlohmann::json::parse(text)) {
      TickSegment t;
      t.first_s = s.at(0).get<double>();
      t.last_s = s.at(1).get<double>();
      t.ticks = s.at(2).get<int>();
      for (const auto& e : s.at(3)) t.events.emplace_back(e.at(0), e.at(1));
      if (t.ticks < 1) throw base::InputError("a segment of no ticks");
      out.push_back(std::move(t));
    }
  } catch (const std::exception& e) {
    throw base::InputError(source + ": not tick segments: " + e.what());
  }
  return out;
}

}  // namespace faultbench::diagnosis
