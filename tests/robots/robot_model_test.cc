#include "robots/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/error.h"

namespace faultbench::robots {

using ::testing::HasSubstr;

namespace {

constexpr const char* kTwoLinkUrdf = R"(<?xml version="1.0"?>
<robot name="cart">
  <link name="base">
    <inertial><origin xyz="0.1 0 0"/><mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.25"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.3 0.1"/></geometry></collision>
  </link>
  <link name="wheel">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
    <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.04"/></geometry></collision>
  </link>
  <joint name="axle" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <origin xyz="0.2 0.15 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="sensor"/>
  <joint name="mount" type="fixed"><parent link="base"/><child link="sensor"/><origin xyz="0 0 0.3"/></joint>
</robot>)";

std::string urdf_error(const std::string& xml) {
  try {
    RobotModel::from_urdf_string(xml, "bad.urdf");
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(RobotModel, ReadsLinksJointsInertiaAndShapes) {
  const RobotModel m = RobotModel::from_urdf_string(kTwoLinkUrdf, "cart.urdf");
  EXPECT_EQ(m.name(), "cart");
  EXPECT_EQ(m.root_link(), "base");
  EXPECT_DOUBLE_EQ(m.total_mass(), 2.5);
  const Link& base = m.link("base");
  ASSERT_TRUE(base.inertial);
  EXPECT_DOUBLE_EQ(base.inertial->X_LI.translation().x(), 0.1);
  EXPECT_DOUBLE_EQ(base.inertial->inertia(2, 2), 0.25);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].geometry.kind, Geometry::Kind::kBox);
  EXPECT_DOUBLE_EQ(base.collisions[0].geometry.box_size.y(), 0.3);
  const Joint& axle = m.joint("axle");
  EXPECT_EQ(axle.type, Joint::Type::kContinuous);
  EXPECT_EQ(axle.child_link, "wheel");
  EXPECT_TRUE(axle.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(m.link("wheel").collisions[0].geometry.kind, Geometry::Kind::kCylinder);
}

TEST(RobotModel, FixedFramesComposeThroughTheTree) {
  const RobotModel m = RobotModel::from_urdf_string(kTwoLinkUrdf, "cart.urdf");
  EXPECT_TRUE(m.X_RootL("sensor").translation().isApprox(Eigen::Vector3d(0, 0, 0.3)));
  EXPECT_TRUE(m.X_RootL("wheel").translation().isApprox(Eigen::Vector3d(0.2, 0.15, 0)));
}

TEST(RobotModel, MalformedXmlIsAnErrorNamingTheFile) {
  EXPECT_THAT(urdf_error("<robot name='x'><link name='a'>"), HasSubstr("bad.urdf: invalid URDF"));
}

TEST(RobotModel, TextCutInsideAUtf8CharacterIsRefusedBeforeTheXmlParserReadsPastItsEnd) {
  // Found by tests/fuzz/urdf_fuzz: TinyXML skipped the 4 bytes a 0xf0 lead byte announces,
  // past the end of the buffer (a heap overflow under ASan).
  EXPECT_EQ(urdf_error("<robot name=\"r\">\n  <link name=\"a\">\n    <inein xyz=\"0.t\xf0"),
            "bad.urdf:3:20: invalid URDF: not UTF-8 text (byte 0xf0)");
  EXPECT_THAT(urdf_error(std::string("<robot name=\"r\">") + '\0' + "</robot>"),
              HasSubstr("bad.urdf:1:17: invalid URDF: not UTF-8 text (byte 0x00)"));
}

TEST(RobotModel, AJointWhoseChildIsItsParentIsRefused) {
  // Found by tests/fuzz/urdf_fuzz: a loop urdfdom refuses (and leaks, tests/sanitizer/lsan.supp).
  EXPECT_THAT(urdf_error(R"(<robot name="x"><link name="a"/>
    <joint name="j" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)"),
              HasSubstr("bad.urdf: invalid URDF"));
}

TEST(RobotModel, JointToUnknownLinkIsAnError) {
  const std::string xml = R"(<robot name="x"><link name="a"/>
    <joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint></robot>)";
  EXPECT_THAT(urdf_error(xml), HasSubstr("bad.urdf: invalid URDF"));
  EXPECT_THAT(urdf_error(xml), HasSubstr("ghost"));
}

TEST(RobotModel, NonPhysicalInertiaNamesTheLink) {
  const std::string xml = R"(<robot name="x"><link name="a"><inertial><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/></inertial></link></robot>)";
  EXPECT_THAT(urdf_error(xml), HasSubstr("bad.urdf: link 'a': inertia is not physically valid"));
}

TEST(RobotModel, NonPositiveMassNamesTheLink) {
  const std::string xml = R"(<robot name="x"><link name="a"><inertial><mass value="0"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>)";
  EXPECT_THAT(urdf_error(xml), HasSubstr("bad.urdf: link 'a': mass must be > 0"));
}

TEST(RobotModel, AMassNoMobileRobotsLinkHasNamesTheLink) {
  // 1e30 kg ran, and the robot fell through the floor.
  const std::string xml = R"(<robot name="x"><link name="a"><inertial><mass value="1e30"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>)";
  EXPECT_THAT(urdf_error(xml),
              HasSubstr("bad.urdf: link 'a': mass must be > 0 and at most 10000 kg"));
}

TEST(RobotModel, TheJackalUrdfHasItsPublishedFacts) {
  const RobotModel m =
      RobotModel::from_urdf_file(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.urdf");
  EXPECT_NEAR(m.total_mass(), 16.523 + 4 * 0.477, 1e-9);
  const Eigen::Vector3d fl = m.X_RootL("front_left_wheel_link").translation();
  const Eigen::Vector3d rr = m.X_RootL("rear_right_wheel_link").translation();
  EXPECT_NEAR(fl.x() - rr.x(), 0.262, 1e-9);    // wheelbase
  EXPECT_NEAR(fl.y() - rr.y(), 0.37559, 1e-9);  // track
  const Geometry& tyre = m.link("front_left_wheel_link").collisions[0].geometry;
  EXPECT_DOUBLE_EQ(tyre.radius, 0.098);
  EXPECT_DOUBLE_EQ(tyre.length, 0.040);
  // base_link 0.0635 m above the ground: wheel centre height minus radius is the ground.
  EXPECT_NEAR(0.0635 + fl.z() - tyre.radius, 0.0, 1e-9);
}

}  // namespace faultbench::robots
