#include "sim/faults.h"

#include <gtest/gtest.h>

namespace faultbench::sim {

TEST(ScheduledFault, IsActiveFromOnsetForItsDuration) {
  FaultSpec spec;
  spec.onset.time = 10.0;
  spec.duration = 5.0;
  const ScheduledFault f(spec);
  EXPECT_FALSE(f.active(9'999'999'999));
  EXPECT_TRUE(f.active(10'000'000'000));
  EXPECT_TRUE(f.active(14'999'999'999));
  EXPECT_FALSE(f.active(15'000'000'000));
}

TEST(ScheduledFault, IntermittentFaultAlternatesOnAndOff) {
  FaultSpec spec;
  spec.onset.time = 1.0;
  spec.intermittent_on = 2.0;
  spec.intermittent_off = 3.0;
  const ScheduledFault f(spec);
  EXPECT_TRUE(f.active(2'000'000'000));   // 1 s in: on
  EXPECT_FALSE(f.active(4'000'000'000));  // 3 s in: off
  EXPECT_TRUE(f.active(6'500'000'000));   // 5.5 s in: on again
}

TEST(ScheduledFault, LapOnsetIsUnknownUntilTriggered) {
  FaultSpec spec;
  spec.onset.lap = 2;
  ScheduledFault f(spec);
  EXPECT_FALSE(f.onset_ns().has_value());
  EXPECT_FALSE(f.active(1'000'000'000'000));
  f.set_onset(42'000'000'000);
  EXPECT_TRUE(f.active(42'000'000'000));
  EXPECT_DOUBLE_EQ(f.seconds_since_onset(44'500'000'000), 2.5);
}

TEST(FaultType, NamesRoundTrip) {
  for (FaultType t : {FaultType::kLidarLoss, FaultType::kImuLoss, FaultType::kOdometryDrift,
                      FaultType::kDeflatedTyre, FaultType::kUnseenObstacle}) {
    EXPECT_EQ(parse_fault_type(fault_type_name(t)), t);
  }
  EXPECT_FALSE(parse_fault_type("flat_tire").has_value());
}

}  // namespace faultbench::sim
