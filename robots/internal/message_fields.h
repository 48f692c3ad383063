#pragma once
// One description of every message's fields, in ROS order and with ROS names, shared by the
// CSV writer (header row and values) and any reader. A visitor V provides:
//   v(name, value)          a scalar, std::array or std::vector of scalars
//   v.enter(name)           descend into a nested message ("pose")
//   v.enter(name, index)    descend into element index of a message array ("drivers", 0)
//   v.leave()               return to the parent
// rostopic echo -p names the resulting columns field.pose.pose.position.x, field.drivers0.current.

#include <concepts>
#include <type_traits>

#include "robots/messages.h"

namespace faultbench::robots::internal {

template <class T, class U>
concept MessageOf = std::same_as<std::remove_const_t<T>, U>;

template <class V, MessageOf<Header> M>
void visit_fields(V& v, M& m) {
  v("seq", m.seq);
  v("stamp", m.stamp_ns);
  v("frame_id", m.frame_id);
}

template <class V, MessageOf<Vector3> M>
void visit_fields(V& v, M& m) {
  v("x", m.x);
  v("y", m.y);
  v("z", m.z);
}

template <class V, MessageOf<Quaternion> M>
void visit_fields(V& v, M& m) {
  v("x", m.x);
  v("y", m.y);
  v("z", m.z);
  v("w", m.w);
}

// Visits a nested message under a name.
template <class V, class M>
void visit_nested(V& v, const char* name, M& m) {
  v.enter(name);
  visit_fields(v, m);
  v.leave();
}

template <class V, MessageOf<Pose> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "position", m.position);
  visit_nested(v, "orientation", m.orientation);
}

template <class V, MessageOf<Twist> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "linear", m.linear);
  visit_nested(v, "angular", m.angular);
}

template <class V, MessageOf<PoseWithCovariance> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "pose", m.pose);
  v("covariance", m.covariance);
}

template <class V, MessageOf<TwistWithCovariance> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "twist", m.twist);
  v("covariance", m.covariance);
}

template <class V, MessageOf<Odometry> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("child_frame_id", m.child_frame_id);
  visit_nested(v, "pose", m.pose);
  visit_nested(v, "twist", m.twist);
}

template <class V, MessageOf<PoseStamped> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_nested(v, "pose", m.pose);
}

template <class V, MessageOf<PoseWithCovarianceStamped> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_nested(v, "pose", m.pose);
}

template <class V, MessageOf<Imu> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_nested(v, "orientation", m.orientation);
  v("orientation_covariance", m.orientation_covariance);
  visit_nested(v, "angular_velocity", m.angular_velocity);
  v("angular_velocity_covariance", m.angular_velocity_covariance);
  visit_nested(v, "linear_acceleration", m.linear_acceleration);
  v("linear_acceleration_covariance", m.linear_acceleration_covariance);
}

template <class V, MessageOf<LaserScan> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("angle_min", m.angle_min);
  v("angle_max", m.angle_max);
  v("angle_increment", m.angle_increment);
  v("time_increment", m.time_increment);
  v("scan_time", m.scan_time);
  v("range_min", m.range_min);
  v("range_max", m.range_max);
  v("ranges", m.ranges);
  v("intensities", m.intensities);
}

template <class V, MessageOf<PointField> M>
void visit_fields(V& v, M& m) {
  v("name", m.name);
  v("offset", m.offset);
  v("datatype", m.datatype);
  v("count", m.count);
}

template <class V, class Container>
void visit_message_array(V& v, const char* name, Container& elements);

template <class V, MessageOf<PointCloud2> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("height", m.height);
  v("width", m.width);
  visit_message_array(v, "fields", m.fields);
  v("is_bigendian", m.is_bigendian);
  v("point_step", m.point_step);
  v("row_step", m.row_step);
  v("data", m.data);
  v("is_dense", m.is_dense);
}

template <class V, MessageOf<Drive> M>
void visit_fields(V& v, M& m) {
  v("mode", m.mode);
  v("drivers", m.drivers);
}

template <class V, MessageOf<DriveFeedback> M>
void visit_fields(V& v, M& m) {
  v("current", m.current);
  v("duty_cycle", m.duty_cycle);
  v("bridge_temperature", m.bridge_temperature);
  v("motor_temperature", m.motor_temperature);
  v("measured_velocity", m.measured_velocity);
  v("measured_travel", m.measured_travel);
  v("driver_fault", m.driver_fault);
}

// Visits each element of an array of messages as name0, name1, ... A visitor that needs the array
// itself first (a wire format writes a variable array's length, its reader sizes the array) gets
// it through v.message_array(name, elements).
template <class V, class Container>
void visit_message_array(V& v, const char* name, Container& elements) {
  if constexpr (requires { v.message_array(name, elements); }) v.message_array(name, elements);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    v.enter(name, i);
    visit_fields(v, elements[i]);
    v.leave();
  }
}

template <class V, MessageOf<Feedback> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_message_array(v, "drivers", m.drivers);
  v("pcb_temperature", m.pcb_temperature);
  v("mcu_temperature", m.mcu_temperature);
  v("commanded_mode", m.commanded_mode);
  v("actual_mode", m.actual_mode);
}

template <class V, MessageOf<Status> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("hardware_id", m.hardware_id);
  v("mcu_uptime", m.mcu_uptime_ns);
  v("connection_uptime", m.connection_uptime_ns);
  v("drivers_active", m.drivers_active);
  v("driver_external_stop_present", m.driver_external_stop_present);
  v("driver_external_stop_stopped", m.driver_external_stop_stopped);
  v("measured_battery", m.measured_battery);
  v("measured_12v", m.measured_12v);
  v("measured_5v", m.measured_5v);
  v("drive_current", m.drive_current);
  v("user_current", m.user_current);
  v("computer_current", m.computer_current);
  v("total_current", m.total_current);
  v("total_current_peak", m.total_current_peak);
  v("total_power_consumed", m.total_power_consumed);
}

template <class V, MessageOf<GoalId> M>
void visit_fields(V& v, M& m) {
  v("stamp", m.stamp_ns);
  v("id", m.id);
}

template <class V, MessageOf<GoalStatus> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "goal_id", m.goal_id);
  v("status", m.status);
  v("text", m.text);
}

template <class V, MessageOf<GoalStatusArray> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_message_array(v, "status_list", m.status_list);
}

template <class V, MessageOf<MoveBaseActionFeedback> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_nested(v, "status", m.status);
  v.enter("feedback");
  visit_nested(v, "base_position", m.base_position);
  v.leave();
}

template <class V, MessageOf<MoveBaseActionResult> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_nested(v, "status", m.status);
}

template <class V, MessageOf<KeyValue> M>
void visit_fields(V& v, M& m) {
  v("key", m.key);
  v("value", m.value);
}

template <class V, MessageOf<DiagnosticStatus> M>
void visit_fields(V& v, M& m) {
  v("level", m.level);
  v("name", m.name);
  v("message", m.message);
  v("hardware_id", m.hardware_id);
  visit_message_array(v, "values", m.values);
}

template <class V, MessageOf<DiagnosticArray> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  visit_message_array(v, "status", m.status);
}

template <class V, MessageOf<Transform> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "translation", m.translation);
  visit_nested(v, "rotation", m.rotation);
}

template <class V, MessageOf<TransformStamped> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("child_frame_id", m.child_frame_id);
  visit_nested(v, "transform", m.transform);
}

template <class V, MessageOf<TFMessage> M>
void visit_fields(V& v, M& m) {
  visit_message_array(v, "transforms", m.transforms);
}

template <class V, MessageOf<JointState> M>
void visit_fields(V& v, M& m) {
  visit_nested(v, "header", m.header);
  v("name", m.name);
  v("position", m.position);
  v("velocity", m.velocity);
  v("effort", m.effort);
}

template <class V, MessageOf<Clock> M>
void visit_fields(V& v, M& m) {
  v("clock", m.clock_ns);
}

}  // namespace faultbench::robots::internal
