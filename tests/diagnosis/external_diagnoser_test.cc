// A diagnoser run as a process: it reads the telemetry as JSON lines and a tick line every
// 0.1 s of the message clock, and its answers become the ticks' events; one that crashes, hangs,
// never reads or answers with garbage never stops the caller: those ticks are Normal, and the
// problem is counted and named. The diagnosers here are small Python programs.
#include "diagnosis/external_diagnoser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "base/error.h"
#include "robots/messages.h"
#include "robots/topics.h"

namespace faultbench::diagnosis {
namespace {

using ::testing::HasSubstr;

// A diagnoser from a Python program's text (/usr/bin/python3: Debian's, whatever the PATH has).
ExternalDiagnoser python(const std::string& program, double timeout_s = 10.0) {
  std::string quoted;
  for (char c : program) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  ExternalDiagnoserOptions o;
  o.command = "/usr/bin/python3 -u -c '" + quoted + "'";
  o.answer_timeout_s = timeout_s;
  return ExternalDiagnoser(o);
}

// An IMU message at t_ms, its angular velocity z = z.
robots::TopicMessage imu(int t_ms, double z = 0.0) {
  robots::Imu m;
  m.header.stamp_ns = t_ms * 1'000'000LL;
  m.angular_velocity.z = z;
  return {robots::topics::kImu, t_ms * 1'000'000LL, m};
}

// The events of a second of IMU messages at 50 Hz, the last tick closed at 1.0 s.
std::vector<DiagnosisEvent> one_second(ExternalDiagnoser& d, double z = 0.0) {
  std::vector<DiagnosisEvent> out;
  for (int t = 0; t <= 1000; t += 20) {
    for (DiagnosisEvent& e : d.on_message(imu(t, z))) out.push_back(std::move(e));
  }
  for (DiagnosisEvent& e : d.advance_to(1'000'000'000LL)) out.push_back(std::move(e));
  return out;
}

// Answers each tick with the messages it saw since the last one as confidence / 100, and a
// fault once the yaw rate it last read is above 1.
constexpr const char* kCounting = R"(
import json, sys
seen, z = 0, 0.0
for line in sys.stdin:
    m = json.loads(line)
    if "tick" in m:
        fault = "AbNormalImuIntercept" if z > 1 else "Normal"
        print(json.dumps({"time": m["tick"], "class": fault, "component": "imu",
                          "action": "change_plan" if z > 1 else "continue",
                          "confidence": seen / 100}))
        seen = 0
    else:
        assert m["topic"] == "imu/data" and m["fields"]["header.stamp"] == m["time_ns"]
        seen, z = seen + 1, m["fields"]["angular_velocity.z"]
)";

TEST(ExternalDiagnoser, ItsAnswersAreTheTicksEventsOnTheMessageClock) {
  ExternalDiagnoser d = python(kCounting);
  const std::vector<DiagnosisEvent> events = one_second(d, 2.0);
  // Ticks every 0.1 s from the first message: 0.1 to 1.0 s.
  ASSERT_EQ(events.size(), 10u);
  EXPECT_DOUBLE_EQ(events.front().time, 0.1);
  EXPECT_DOUBLE_EQ(events.back().time, 1.0);
  for (const DiagnosisEvent& e : events) {
    EXPECT_EQ(e.diagnoser, "external");
    EXPECT_EQ(e.fault_class, "AbNormalImuIntercept");
    EXPECT_EQ(e.component, "imu");
    EXPECT_EQ(e.action, Action::kChangePlan);
  }
  // The messages before each tick: 0, 20, ..., 100 ms before the first (6), 5 after.
  EXPECT_DOUBLE_EQ(events[0].confidence, 0.06);
  EXPECT_DOUBLE_EQ(events[1].confidence, 0.05);
  EXPECT_EQ(d.tick_times().size(), 10u);
  EXPECT_EQ(d.take_published().size(), 10u) << "an array on diagnostics per tick";
  EXPECT_TRUE(d.problems().notes.empty());
}

TEST(ExternalDiagnoser, OneThatCrashesLeavesItsLaterTicksNormalAndIsNamed) {
  ExternalDiagnoser d = python(R"(
import json, sys
for n, line in enumerate(l for l in sys.stdin if "tick" in l):
    if n == 3: sys.exit(3)
    print(json.dumps({"time": json.loads(line)["tick"], "class": "AbNormalFlatyre"}))
)");
  const std::vector<DiagnosisEvent> events = one_second(d);
  ASSERT_EQ(events.size(), 10u);
  EXPECT_EQ(events[2].fault_class, "AbNormalFlatyre");
  for (std::size_t i = 3; i < events.size(); ++i) EXPECT_EQ(events[i].fault_class, kNormal) << i;
  EXPECT_EQ(d.problems().unanswered_ticks, 7);
  ASSERT_EQ(d.problems().notes.size(), 1u);
  EXPECT_THAT(d.problems().notes[0], HasSubstr("external: ended before the tick at 0.400 s"));
  EXPECT_THAT(d.problems().notes[0], HasSubstr("exit status 3"));
}

TEST(ExternalDiagnoser, OneThatHangsIsGivenUpAfterItsTimeout) {
  ExternalDiagnoser d = python("import time\ntime.sleep(60)\n", 0.3);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<DiagnosisEvent> events = one_second(d);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(events.size(), 10u);
  for (const DiagnosisEvent& e : events) EXPECT_EQ(e.fault_class, kNormal);
  EXPECT_LT(took, 5.0) << "one timeout, then no more waiting";
  ASSERT_EQ(d.problems().notes.size(), 1u);
  EXPECT_THAT(d.problems().notes[0], HasSubstr("did not answer the tick at 0.100 s"));
  EXPECT_THAT(d.problems().notes[0], HasSubstr("(hung)"));
  EXPECT_THAT(d.problems().notes[0], HasSubstr("killed by signal 9"));
}

TEST(ExternalDiagnoser, GarbageAnswersAreNormalTicksCountedAndTheFirstNamed) {
  ExternalDiagnoser d = python(R"(
import json, sys
answers = ["hello", "[1]", '{"time": 99, "class": "Normal"}', '{"time": T, "class": "Broken"}',
           '{"time": T, "class": "Normal", "action": "dance"}', '{"time": T, "class": "AbNormalOdomDrift"}']
for n, line in enumerate(l for l in sys.stdin if "tick" in l):
    tick = json.loads(line)["tick"]
    print(answers[min(n, len(answers) - 1)].replace("T", repr(tick)), flush=True)
)");
  const std::vector<DiagnosisEvent> events = one_second(d);
  ASSERT_EQ(events.size(), 10u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(events[i].fault_class, kNormal) << i;
  for (std::size_t i = 5; i < 10; ++i) EXPECT_EQ(events[i].fault_class, "AbNormalOdomDrift") << i;
  EXPECT_EQ(d.problems().bad_answers, 5);
  EXPECT_EQ(d.problems().unanswered_ticks, 0);
  ASSERT_EQ(d.problems().notes.size(), 1u);
  EXPECT_THAT(d.problems().notes[0], HasSubstr("answer 1 'hello': not JSON"));
}

TEST(ExternalDiagnoser, OneThatNeverReadsIsGivenUpAndTheCallerGoesOn) {
  ExternalDiagnoserOptions o;
  o.command = "exec sleep 60";
  o.answer_timeout_s = 0.3;
  ExternalDiagnoser d(o);
  std::vector<DiagnosisEvent> events;
  // A scan-sized message a tick for 20 s: far more than a socket's buffer.
  robots::LaserScan scan;
  scan.ranges.assign(512, 1.5f);
  for (int t = 0; t <= 20000; t += 100) {
    for (DiagnosisEvent& e : d.on_message({robots::topics::kScan, t * 1'000'000LL, scan}))
      events.push_back(std::move(e));
  }
  EXPECT_EQ(events.size(), 199u);
  for (const DiagnosisEvent& e : events) EXPECT_EQ(e.fault_class, kNormal);
  ASSERT_FALSE(d.problems().notes.empty());
  EXPECT_THAT(d.problems().notes[0], HasSubstr("(hung)"));
}

TEST(ExternalDiagnoser, ABuiltInNameIsRefused) {
  ExternalDiagnoserOptions o;
  o.command = "cat";
  o.name = "two_tier";
  EXPECT_THROW(ExternalDiagnoser{o}, base::InputError);
}

}  // namespace
}  // namespace faultbench::diagnosis
