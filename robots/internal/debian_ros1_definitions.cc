// Built as C++17 (robots/CMakeLists.txt): ROS 1's generated message headers do not compile as
// C++20.
#include "robots/internal/debian_ros1_definitions.h"

#include <actionlib_msgs/GoalStatus.h>
#include <actionlib_msgs/GoalStatusArray.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <tf2_msgs/TFMessage.h>

namespace faultbench::robots::internal {

namespace {

template <class M>
DebianRos1Definition of() {
  namespace traits = ros::message_traits;
  return {traits::DataType<M>::value(), traits::MD5Sum<M>::value(), traits::Definition<M>::value()};
}

}  // namespace

std::vector<DebianRos1Definition> debian_ros1_definitions() {
  return {of<std_msgs::Header>(),
          of<geometry_msgs::Twist>(),
          of<geometry_msgs::PoseStamped>(),
          of<geometry_msgs::PoseWithCovarianceStamped>(),
          of<geometry_msgs::TransformStamped>(),
          of<nav_msgs::Odometry>(),
          of<sensor_msgs::Imu>(),
          of<sensor_msgs::LaserScan>(),
          of<sensor_msgs::PointCloud2>(),
          of<sensor_msgs::JointState>(),
          of<actionlib_msgs::GoalStatus>(),
          of<actionlib_msgs::GoalStatusArray>(),
          of<diagnostic_msgs::DiagnosticArray>(),
          of<tf2_msgs::TFMessage>(),
          of<rosgraph_msgs::Clock>()};
}

}  // namespace faultbench::robots::internal
