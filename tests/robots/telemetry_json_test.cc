// Telemetry as JSON lines for an external diagnoser: the CSV's field names without "field.",
// cells that read as numbers as numbers, non-finite ones named, the rest as strings.
#include "robots/telemetry_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "robots/topics.h"

namespace faultbench::robots {
namespace {

TEST(TelemetryJson, AScanHasItsRangesByTheirCsvNamesAndNonFiniteOnesNamed) {
  LaserScan scan;
  scan.header.stamp_ns = 2'500'000'000LL;
  scan.header.frame_id = "front_laser";
  scan.ranges = {1.25f, std::numeric_limits<float>::infinity(), std::nanf("")};
  const nlohmann::json j =
      nlohmann::json::parse(message_json_line({topics::kScan, 2'500'000'000LL, scan}));
  EXPECT_EQ(j["topic"], "scan");
  EXPECT_EQ(j["time_ns"], 2'500'000'000LL);
  EXPECT_DOUBLE_EQ(j["stamp"].get<double>(), 2.5);
  const nlohmann::json& f = j["fields"];
  EXPECT_EQ(f["header.stamp"], 2'500'000'000LL);
  EXPECT_EQ(f["header.frame_id"], "front_laser");
  EXPECT_DOUBLE_EQ(f["ranges0"].get<double>(), 1.25);
  EXPECT_EQ(f["ranges1"], "inf");
  EXPECT_EQ(f["ranges2"], "nan");
  EXPECT_FALSE(f.contains("ranges3"));
  EXPECT_FALSE(f.contains("%time"));
}

// A cell is read as the CSV reads: text fields that hold a number (a DiagnosticStatus value)
// come as that number, as pandas reads the CSV; other text as strings.
TEST(TelemetryJson, CellsAreNumbersWhenTheyReadAsNumbersAndTextOtherwise) {
  DiagnosticArray a;
  DiagnosticStatus s;
  s.name = "jackal_node: General";
  s.message = "12";
  s.values = {{"battery", "27.5"}};
  a.status.push_back(s);
  const nlohmann::json j =
      nlohmann::json::parse(message_json_line({topics::kDiagnostics, 1'000'000'000LL, a}));
  const nlohmann::json& f = j["fields"];
  EXPECT_EQ(f["status0.name"], "jackal_node: General");
  EXPECT_EQ(f["status0.values0.key"], "battery");
  EXPECT_DOUBLE_EQ(f["status0.values0.value"].get<double>(), 27.5);
  EXPECT_EQ(f["status0.message"], 12);
}

}  // namespace
}  // namespace faultbench::robots
