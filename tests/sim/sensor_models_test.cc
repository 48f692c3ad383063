#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "sim/drive_model.h"
#include "sim/internal/encoder_model.h"
#include "sim/internal/imu_model.h"
#include "sim/internal/lidar_model.h"

namespace faultbench::sim {

using internal::EncoderModel;
using internal::ImuModel;
using internal::ImuTruth;
using internal::LidarModel;
using internal::RayCaster;

TEST(EncoderModel, QuantisesTravelToTicks) {
  robots::EncoderParams p;
  p.ticks_per_revolution = 4;
  EncoderModel enc(p, base::Rng(1));
  enc.integrate({1.0, 2.0}, 0.01, {0, 0}, {0, 0});
  const double tick = std::numbers::pi / 2;
  EXPECT_DOUBLE_EQ(enc.travel()[0], 0.0);  // 1 rad < one tick
  EXPECT_DOUBLE_EQ(enc.travel()[1], tick);
}

TEST(EncoderModel, ScaleErrorAccumulatesInTheReportedTravel) {
  robots::EncoderParams p;
  p.ticks_per_revolution = 1 << 20;
  EncoderModel enc(p, base::Rng(1));
  for (int i = 0; i < 100; ++i) enc.integrate({0.1, 0.1}, 0.01, {0.05, 0.0}, {0.0, 0.0});
  EXPECT_NEAR(enc.travel()[0], 10.5, 1e-4);
  EXPECT_NEAR(enc.travel()[1], 10.0, 1e-4);
}

TEST(DriveModel, CurrentFollowsTorqueAndHeatsTheWinding) {
  robots::DriveParams p;
  DriveModel drive(p);
  const double torque = 2.0;  // N m at the wheel
  const DriveElectrics& e = drive.update(torque, 0.0, 28.0, 1.0);
  EXPECT_NEAR(e.current, torque / (p.gear_ratio * p.gearbox_efficiency * p.torque_constant), 1e-9);
  EXPECT_GT(e.motor_temperature, p.ambient_temperature);
}

TEST(DriveModel, HeldAtTheCurrentLimitItRaisesTheDriverFault) {
  robots::DriveParams p;
  DriveModel drive(p);
  for (int i = 0; i < 300; ++i) drive.update(100.0, 0.0, 28.0, 0.01);
  EXPECT_DOUBLE_EQ(drive.state().current, p.max_current);
  EXPECT_TRUE(drive.state().driver_fault);
}

namespace {
// A world of one wall: the plane x = 2.
class WallAtX2 : public RayCaster {
 public:
  double cast(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const override {
    const Eigen::Vector3d d = to - from;
    if (d.x() <= 0) return std::numeric_limits<double>::infinity();
    const double s = (2.0 - from.x()) / d.x();
    return s <= 1.0 ? s * d.norm() : std::numeric_limits<double>::infinity();
  }
};
}  // namespace

TEST(LidarModel, RangesFollowTheGeometryAndReportNoReturnAsInfinity) {
  robots::LidarParams p;
  p.range_noise = 0.0;
  LidarModel lidar(p, base::Rng(1));
  const robots::LaserScan scan = lidar.scan(Eigen::Isometry3d::Identity(), WallAtX2());
  const double el = lidar.ring_elevation(p.scan_ring);
  EXPECT_NEAR(scan.ranges[256], 2.0 / std::cos(el), 1e-5);        // straight ahead
  EXPECT_TRUE(std::isinf(scan.ranges[0]) && scan.ranges[0] > 0);  // looking backwards
  EXPECT_FLOAT_EQ(scan.angle_min, static_cast<float>(-std::numbers::pi));
}

TEST(LidarModel, ReturnsNearerThanRangeMinAreMinusInfinity) {
  robots::LidarParams p;
  p.range_noise = 0.0;
  p.range_min = 2.5;
  LidarModel lidar(p, base::Rng(1));
  const robots::LaserScan scan = lidar.scan(Eigen::Isometry3d::Identity(), WallAtX2());
  EXPECT_TRUE(std::isinf(scan.ranges[256]) && scan.ranges[256] < 0);
}

}  // namespace faultbench::sim

namespace faultbench::sim {

TEST(LidarModel, CloudRingsGiveAnOrganisedCloudOfLittleEndianPoints) {
  robots::LidarParams p;
  p.range_noise = 0.0;
  p.columns = 8;
  p.cloud_rings = {0, 7, 15};
  LidarModel lidar(p, base::Rng(1));
  const robots::PointCloud2 cloud = lidar.cloud(Eigen::Isometry3d::Identity(), WallAtX2());
  EXPECT_EQ(cloud.height, 3u);
  EXPECT_EQ(cloud.width, 8u);
  ASSERT_EQ(cloud.data.size(), 3u * 8u * cloud.point_step);
  // Column 4 looks along +x: every ring's point lies on the wall x = 2 at its own elevation.
  for (std::uint32_t r = 0; r < cloud.height; ++r) {
    float xyz_range[4];
    std::uint16_t ring;
    const std::size_t at = r * cloud.row_step + 4 * cloud.point_step;
    std::memcpy(xyz_range, cloud.data.data() + at, sizeof xyz_range);
    std::memcpy(&ring, cloud.data.data() + at + 16, sizeof ring);
    EXPECT_EQ(ring, p.cloud_rings[r]);
    EXPECT_NEAR(xyz_range[0], 2.0, 1e-5);
    EXPECT_NEAR(xyz_range[2], 2.0 * std::tan(lidar.ring_elevation(ring)), 1e-5);
  }
  // Column 0 looks backwards at nothing: no return is NaN.
  float x;
  std::memcpy(&x, cloud.data.data(), sizeof x);
  EXPECT_TRUE(std::isnan(x));
}

}  // namespace faultbench::sim

namespace faultbench::sim {

TEST(ImuModel, AtRestReadsGravityOffsetByAConstantBias) {
  robots::ImuParams p;
  p.accel_noise = 0.03;
  p.accel_bias = 0.05;
  ImuModel imu(p, base::Rng(3));
  ImuTruth truth;
  truth.f_I = Eigen::Vector3d(0, 0, 9.81);
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
  const int n = 2000;
  for (int i = 0; i < 2 * n; ++i) {
    const robots::Imu m = imu.sample(truth, 0.02);
    const Eigen::Vector3d a(m.linear_acceleration.x, m.linear_acceleration.y,
                            m.linear_acceleration.z);
    (i < n ? first : second) += (a - truth.f_I) / n;
  }
  // The offset is the same in both halves (a constant bias, not noise: the noise of a mean of
  // 2000 samples is 0.03 / sqrt(2000) = 0.0007), and it is not zero.
  EXPECT_LT((first - second).cwiseAbs().maxCoeff(), 0.004);
  EXPECT_GT(first.norm(), 0.004);
  EXPECT_LT(first.norm(), 5 * 0.05);
}

}  // namespace faultbench::sim
