// The ROS 1 types and the wire format of robots/ros1_types.h and robots/internal/ros1_wire.h:
// the MD5 sums and definitions ROS tools check, and bytes that read back as they were written.

#include "robots/ros1_types.h"

#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "robots/internal/debian_ros1_definitions.h"
#include "robots/internal/ros1_wire.h"
#include "tests/robots/message_flatten.h"

namespace faultbench::robots {

using internal::ros1_deserialize;
using internal::ros1_serialize;

// A full definition with each dependency's text cut at its last field: Debian's headers carry
// some texts (geometry_msgs/Vector3's) with and without a final newline, by the package that
// was generated against them.
std::string without_final_newlines(const std::string& definition) {
  const std::string separator = "\n" + std::string(80, '=') + "\n";
  std::string out = definition;
  for (auto at = out.find("\n" + separator); at != std::string::npos;
       at = out.find("\n" + separator, at))
    out.erase(at, 1);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// genmsg's computation, run on the own texts cut out of Debian's definitions, gives back each
// Debian type's MD5 sum and full definition: the same computation then makes jackal_msgs' and
// move_base_msgs' below.
TEST(Ros1Types, TheGenmsgComputationGivesEveryDebianTypeItsOwnSumAndDefinition) {
  const auto debian = internal::debian_ros1_definitions();
  ASSERT_GE(debian.size(), 15u);
  for (const internal::DebianRos1Definition& d : debian) {
    EXPECT_EQ(genmsg_md5sum(d.datatype), d.md5sum) << d.datatype;
    EXPECT_EQ(without_final_newlines(genmsg_full_definition(d.datatype)),
              without_final_newlines(d.definition))
        << d.datatype;
  }
}

// The sums that jackal_msgs 0.8 and move_base_msgs publish in their generated code.
TEST(Ros1Types, JackalAndMoveBaseTypesHaveTheirPublishedSums) {
  EXPECT_EQ(ros1_type<Drive>().md5sum, "601cf097cd47c174590c366c6ddd5fb3");
  EXPECT_EQ(genmsg_md5sum("jackal_msgs/DriveFeedback"), "8dd0b7a3cfa20cfc5c054ddd9763609b");
  EXPECT_EQ(ros1_type<Feedback>().md5sum, "3bdabb0ef46338ee5672d1b82220ab49");
  EXPECT_EQ(ros1_type<Status>().md5sum, "c851ebcf9a6e20b196bc7894e285b4f6");
  EXPECT_EQ(ros1_type<MoveBaseActionFeedback>().md5sum, "7d1870ff6e0decea702b943b5af0b42e");
  EXPECT_EQ(ros1_type<MoveBaseActionResult>().md5sum, "1eb06eeff08fa7ea874431638cb52332");
  EXPECT_EQ(ros1_type<Imu>().datatype, "sensor_msgs/Imu");
  EXPECT_EQ(ros1_type<Imu>().md5sum, "6a62c6daae103f4ff57a132d6f95cec2");
}

// A full definition names each dependency once, after the type's own text, as rosbag expects.
TEST(Ros1Types, AFullDefinitionListsEachDependencyOnce) {
  const std::string& def = ros1_type<Feedback>().definition;
  EXPECT_EQ(def.rfind("# The MCU's feedback", 0), 0u);
  const std::string header = "\nMSG: std_msgs/Header\n";
  ASSERT_NE(def.find(header), std::string::npos);
  EXPECT_EQ(def.find(header, def.find(header) + 1), std::string::npos);
  EXPECT_NE(def.find("\nMSG: jackal_msgs/DriveFeedback\n"), std::string::npos);
  EXPECT_THROW(genmsg_md5sum("jackal_msgs/Lights"), base::InputError);
}

TEST(Ros1Wire, AHeaderIsItsSeqStampAndFrameAsRoscppLaysThemOut) {
  Header h;
  h.seq = 1;
  h.stamp_ns = 1'500'000'002;
  h.frame_id = "ab";
  const std::string bytes = ros1_serialize(h);
  const std::string expected(
      "\x01\x00\x00\x00"  // seq
      "\x01\x00\x00\x00"  // stamp.sec
      "\x02\x65\xcd\x1d"  // stamp.nsec 500000002
      "\x02\x00\x00\x00"  // frame_id's length
      "ab",
      18);
  EXPECT_EQ(bytes, expected);
}

TEST(Ros1Wire, ANegativeDurationIsANegativeSecondAndAPositiveNanosecond) {
  Status s;
  s.mcu_uptime_ns = -500'000'000;
  const std::string bytes = ros1_serialize(s);
  // header (4 + 8 + 4) and hardware_id (4), then mcu_uptime.
  std::int32_t sec = 0, nsec = 0;
  std::memcpy(&sec, bytes.data() + 20, 4);
  std::memcpy(&nsec, bytes.data() + 24, 4);
  EXPECT_EQ(sec, -1);
  EXPECT_EQ(nsec, 500'000'000);
  EXPECT_EQ(ros1_deserialize<Status>(bytes, "t").mcu_uptime_ns, -500'000'000);
}

// Variable arrays carry their count, fixed ones do not: Feedback's two drivers add no count,
// a DiagnosticArray's statuses do.
TEST(Ros1Wire, MessagesReadBackFieldForField) {
  Feedback f;
  f.header = {7, 40'000'000, "base_link"};
  f.drivers[1].measured_travel = 3.25f;
  f.drivers[0].driver_fault = true;
  f.actual_mode = Drive::kModePwm;
  const std::string fb = ros1_serialize(f);
  EXPECT_EQ(fb.size(), 16u + 9u + 2u * (6u * 4u + 1u) + 4u + 4u + 1u + 1u);
  EXPECT_EQ(flatten(ros1_deserialize<Feedback>(fb, "t")), flatten(f));

  DiagnosticArray d;
  d.header.stamp_ns = 3;
  d.status.push_back({DiagnosticStatus::kWarn, "faultbench/j48", "AbNormalFlatyre", "", {}});
  d.status.back().values.push_back({"component", "FrontRightWheel"});
  d.status.push_back({});
  const DiagnosticArray back = ros1_deserialize<DiagnosticArray>(ros1_serialize(d), "t");
  ASSERT_EQ(back.status.size(), 2u);
  EXPECT_EQ(flatten(back), flatten(d));

  LaserScan scan;
  scan.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::nanf("")};
  EXPECT_EQ(flatten(ros1_deserialize<LaserScan>(ros1_serialize(scan), "t")), flatten(scan));
}

TEST(Ros1Wire, ShortOrLongBytesAreRefusedNamingTheField) {
  Imu imu;
  imu.header.frame_id = "imu_link";
  std::string bytes = ros1_serialize(imu);
  try {
    ros1_deserialize<Imu>(std::string_view(bytes).substr(0, 30), "x.bag: /imu/data at 5 ns");
    FAIL() << "a cut message was read";
  } catch (const base::InputError& e) {
    EXPECT_STREQ(e.what(), "x.bag: /imu/data at 5 ns: the message ends inside field x");
  }
  bytes += "zz";
  EXPECT_THROW(ros1_deserialize<Imu>(bytes, "t"), base::InputError);
  // A count that more elements than bytes could hold is refused before anything is allocated.
  const std::string huge("\xff\xff\xff\x7f", 4);
  EXPECT_THROW(ros1_deserialize<TFMessage>(huge, "t"), base::InputError);
  Header late;
  late.stamp_ns = -1;
  EXPECT_THROW(ros1_serialize(late), base::InputError);
}

}  // namespace faultbench::robots
