#include "diagnosis/route_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/error.h"
#include "base/sim_time.h"

namespace faultbench::diagnosis {
namespace {

constexpr std::int64_t kS = base::kNsPerSecond;

TEST(RouteReference, ARecordJoinsItsCellOnlyOnceOlderThanTheDelay) {
  RouteReference route(
      {.cell_m = 0.1, .heading_sectors = 8, .delay_s = 5.0, .records_per_cell = 6});
  route.record(10 * kS, 0.31, -0.52, 0.0, 2.0);
  route.commit(14 * kS);
  EXPECT_TRUE(std::isnan(route.mean_at(0.31, -0.52, 0.0)));  // 4 s old: still the same pass
  route.commit(15 * kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.31, -0.52, 0.0), 2.0);
}

TEST(RouteReference, ACellIsTheGridSquareAndTheHeadingSector) {
  RouteReference route(
      {.cell_m = 0.1, .heading_sectors = 4, .delay_s = 1.0, .records_per_cell = 6});
  route.record(0, 0.50, 0.50, 0.1, 1.0);
  route.record(0, 0.52, 0.48, -0.2, 3.0);  // the same square, the sector centred on yaw 0
  route.commit(kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.49, 0.51, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(route.mean_at(0.49, 0.51, 2 * std::numbers::pi), 2.0);  // yaw wraps
  EXPECT_TRUE(std::isnan(route.mean_at(0.70, 0.50, 0.0)));                 // two cells along
  EXPECT_TRUE(std::isnan(route.mean_at(0.50, 0.50, std::numbers::pi)));    // driven the other way
}

TEST(RouteReference, ACellLearnsFromItsFirstRecordsOnlySoALastingChangeStaysVisible) {
  RouteReference route(
      {.cell_m = 0.1, .heading_sectors = 8, .delay_s = 1.0, .records_per_cell = 2});
  route.record(0, 0.0, 0.0, 0.0, 1.0);
  route.record(0, 0.0, 0.0, 0.0, 3.0);
  route.record(0, 0.0, 0.0, 0.0, 50.0);  // a fault on a later pass
  route.commit(kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.0, 0.0, 0.0), 2.0);
}

TEST(RouteReference, NonFiniteValuesAndPosesAreLeftOut) {
  RouteReference route({});
  route.record(0, 0.0, 0.0, 0.0, std::nan(""));
  route.record(0, std::nan(""), 0.0, 0.0, 1.0);
  route.commit(100 * kS);
  EXPECT_TRUE(std::isnan(route.mean_at(0.0, 0.0, 0.0)));
  EXPECT_TRUE(std::isnan(route.mean_at(std::nan(""), 0.0, 0.0)));
}

TEST(RouteReference, ParametersThatAreNotPositiveAreNamed) {
  try {
    RouteReference route({.cell_m = 0.0});
    FAIL() << "a zero cell was taken";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("route_cell_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RouteReference({.records_per_cell = 0}), base::InputError);
  EXPECT_THROW(RouteReference({.delay_s = -1.0}), base::InputError);
}

}  // namespace
}  // namespace faultbench::diagnosis
