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
  RouteReference route({.cell_m = 0.1,
                        .heading_sectors = 8,
                        .delay_s = 5.0,
                        .records_per_cell = 6,
                        .min_passes = 1});
  route.record(10 * kS, 0.31, -0.52, 0.0, 2.0);
  route.commit(14 * kS);
  EXPECT_TRUE(std::isnan(route.mean_at(0.31, -0.52, 0.0)));  // 4 s old: still the same pass
  route.commit(15 * kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.31, -0.52, 0.0), 2.0);
}

TEST(RouteReference, ACellIsTheGridSquareAndTheHeadingSector) {
  RouteReference route({.cell_m = 0.1,
                        .heading_sectors = 4,
                        .delay_s = 1.0,
                        .records_per_cell = 6,
                        .min_passes = 1});
  route.record(0, 0.50, 0.50, 0.1, 1.0);
  route.record(0, 0.52, 0.48, -0.2, 3.0);  // the same square, the sector centred on yaw 0
  route.commit(kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.49, 0.51, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(route.mean_at(0.49, 0.51, 2 * std::numbers::pi), 2.0);  // yaw wraps
  EXPECT_TRUE(std::isnan(route.mean_at(0.70, 0.50, 0.0)));                 // two cells along
  EXPECT_TRUE(std::isnan(route.mean_at(0.50, 0.50, std::numbers::pi)));    // driven the other way
}

TEST(RouteReference, ACellLearnsFromItsFirstRecordsOnlySoALastingChangeStaysVisible) {
  RouteReference route({.cell_m = 0.1,
                        .heading_sectors = 8,
                        .delay_s = 1.0,
                        .records_per_cell = 2,
                        .min_passes = 1});
  route.record(0, 0.0, 0.0, 0.0, 1.0);
  route.record(0, 0.0, 0.0, 0.0, 3.0);
  route.record(0, 0.0, 0.0, 0.0, 50.0);  // a fault on a later pass
  route.commit(kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.0, 0.0, 0.0), 2.0);
}

// One pass is no reference: its mean carries that pass's own wobble. Records close in time are
// one pass; one a pass gap after the cell's last starts another.
TEST(RouteReference, ACellAnswersOnceItHoldsRecordsOfTwoPasses) {
  RouteReference route({.cell_m = 0.1,
                        .heading_sectors = 8,
                        .delay_s = 1.0,
                        .records_per_cell = 6,
                        .min_passes = 2,
                        .pass_gap_s = 5.0});
  route.record(0, 0.0, 0.0, 0.0, 1.0);
  route.record(kS / 5, 0.0, 0.0, 0.0, 2.0);  // 0.2 s later: the same pass
  route.record(3 * kS, 0.0, 0.0, 0.0, 9.0);  // 2.8 s after the last: still the same pass
  route.commit(10 * kS);
  EXPECT_TRUE(std::isnan(route.mean_at(0.0, 0.0, 0.0)));
  route.record(9 * kS, 0.0, 0.0, 0.0, 4.0);  // 6 s after the last: the next lap
  route.commit(10 * kS);
  EXPECT_DOUBLE_EQ(route.mean_at(0.0, 0.0, 0.0), 4.0);
}

TEST(RouteReference, NonFiniteValuesAndPosesAreLeftOut) {
  RouteReference route({.min_passes = 1});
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
  EXPECT_THROW(RouteReference({.min_passes = 0}), base::InputError);
  EXPECT_THROW(RouteReference({.pass_gap_s = 0.0}), base::InputError);
}

}  // namespace
}  // namespace faultbench::diagnosis
