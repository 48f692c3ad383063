// A diagnoser's ticks kept as segments and replayed: runs of equal ticks merge, a tick of two
// events stays whole, the replay gives every tick back at its time, and the JSON round trip
// keeps every number; text that is not segments is refused by name.

#include "diagnosis/tick_segments.h"

#include <gtest/gtest.h>

#include "base/error.h"

namespace faultbench::diagnosis {
namespace {

DiagnosisEvent at(double t, const std::string& fault_class, const std::string& component = "") {
  DiagnosisEvent e;
  e.time = t;
  e.diagnoser = "two_tier";
  e.fault_class = fault_class;
  e.component = component;
  e.confidence = 0.7;  // not kept: scoring does not read it
  return e;
}

std::vector<DiagnosisEvent> ticks() {
  std::vector<DiagnosisEvent> e;
  for (int k = 0; k < 5; ++k) e.push_back(at(0.1 * k, kNormal));
  e.push_back(at(0.5, "AbNormalFlatyre", "front_right_wheel"));
  e.push_back(at(0.5, "AbNormalOdomDrift", "left_encoder"));  // one tick, two events
  for (int k = 6; k < 9; ++k) e.push_back(at(0.1 * k, "AbNormalFlatyre", "front_right_wheel"));
  e.push_back(at(0.9, "AbNormalFlatyre", "front_right_tyre"));  // another component
  return e;
}

TEST(TickSegments, EqualTicksMergeAndEveryTickComesBackAtItsTime) {
  const std::vector<TickSegment> s = tick_segments(ticks());
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].ticks, 5);
  EXPECT_DOUBLE_EQ(s[0].first_s, 0.0);
  EXPECT_DOUBLE_EQ(s[0].last_s, 0.4);
  EXPECT_EQ(s[1].ticks, 1);
  EXPECT_EQ(s[1].events.size(), 2u);
  EXPECT_EQ(s[2].ticks, 3);
  EXPECT_EQ(s[3].events[0].second, "front_right_tyre");

  const std::vector<DiagnosisEvent> back = replay_events("two_tier", s);
  const std::vector<DiagnosisEvent> original = ticks();
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_NEAR(back[i].time, original[i].time, 1e-12) << i;
    EXPECT_EQ(back[i].fault_class, original[i].fault_class) << i;
    EXPECT_EQ(back[i].component, original[i].component) << i;
    EXPECT_EQ(back[i].diagnoser, "two_tier");
  }
}

TEST(TickSegments, JsonKeepsEveryNumberAndRefusesOtherText) {
  const std::vector<TickSegment> s = tick_segments(ticks());
  EXPECT_EQ(tick_segments_from_json(tick_segments_json(s), "x"), s);
  EXPECT_TRUE(tick_segments_from_json("[]", "x").empty());
  for (const char* bad : {"{", "[[0, 1]]", "[[0, 1, 0, []]]", "[[0, 1, 2, [[1]]]]"}) {
    try {
      tick_segments_from_json(bad, "results.sqlite");
      FAIL() << bad;
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("results.sqlite"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace faultbench::diagnosis
