#include "robots/config_node.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/error.h"

namespace faultbench::robots {

using ::testing::HasSubstr;

// The message of the InputError that f throws.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigNode, ReadsTypedValuesAndKeepsDefaultsForAbsentKeys) {
  const auto root = ConfigNode::load_string("rate: 50\nname: imu\nflags: [1.5, 2]\n", "t.yaml");
  double rate = 0.0, absent = 7.0;
  std::string name;
  std::vector<double> flags;
  root.read("rate", rate);
  root.read("absent", absent);
  root.read("name", name);
  root.read("flags", flags);
  root.finish();
  EXPECT_EQ(rate, 50.0);
  EXPECT_EQ(absent, 7.0);
  EXPECT_EQ(name, "imu");
  EXPECT_EQ(flags, (std::vector<double>{1.5, 2.0}));
}

TEST(ConfigNode, UnknownKeyNamesFileLineColumnAndPath) {
  const auto root = ConfigNode::load_string("imu:\n  rate: 50\n  rat: 40\n", "robot.yaml");
  const auto imu = root.child("imu");
  double rate = 0.0;
  imu.read("rate", rate);
  EXPECT_EQ(error_of([&] { imu.finish(); }), "robot.yaml:3:3: imu.rat: unknown key 'rat'");
}

TEST(ConfigNode, WrongTypeAndOutOfRangeNameTheKey) {
  const auto root = ConfigNode::load_string("a: fast\nb: -3\n", "s.yaml");
  double a = 0.0, b = 0.0;
  EXPECT_THAT(error_of([&] { root.read("a", a); }), HasSubstr("s.yaml:1:4: a: expected a number"));
  EXPECT_THAT(error_of([&] { root.read("b", b, 0.0, 10.0); }),
              HasSubstr("s.yaml:2:4: b: value -3 is out of range [0, 10]"));
}

TEST(ConfigNode, MissingRequiredKeyIsAnError) {
  const auto root = ConfigNode::load_string("x: 1\n", "s.yaml");
  std::string name;
  EXPECT_THAT(error_of([&] { root.require("name", name); }),
              HasSubstr("missing required key 'name'"));
}

TEST(ConfigNode, ListItemsCarryTheirIndexInThePath) {
  const auto root = ConfigNode::load_string("faults:\n  - {type: x, bad: 1}\n", "s.yaml");
  const auto items = root.child("faults").items();
  std::string type;
  items[0].read("type", type);
  EXPECT_THAT(error_of([&] { items[0].finish(); }), HasSubstr("faults[0].bad: unknown key"));
}

TEST(ConfigNode, SyntaxErrorNamesTheLine) {
  EXPECT_THAT(error_of([] { ConfigNode::load_string("a: [1, 2\nb: 3\n", "broken.yaml"); }),
              HasSubstr("broken.yaml:"));
  EXPECT_THAT(error_of([] { ConfigNode::load_string("a: [1, 2\nb: 3\n", "broken.yaml"); }),
              HasSubstr("YAML syntax error"));
}

TEST(ConfigNode, AKeyGivenTwiceIsRefusedAtItsSecondPlace) {
  // yaml-cpp would keep the first value: `seed: 1` ... `seed: 99` ran seed 1.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("seed: 1\nname: x\nseed: 99\n", "s.yaml"); }),
            "s.yaml:3:1: seed: duplicate key 'seed' (first at line 1)");
  EXPECT_EQ(error_of([] {
              ConfigNode::load_string(
                  "mission:\n  duration: 300\n  laps: 2\n  duration: 7\n"
                  "faults:\n  - {type: imu_loss, type: lidar_loss}\n",
                  "s.yaml");
            }),
            "s.yaml:4:3: mission.duration: duplicate key 'duration' (first at line 2)");
  EXPECT_EQ(error_of([] {
              ConfigNode::load_string("faults:\n  - {type: imu_loss, type: lidar_loss}\n",
                                      "s.yaml");
            }),
            "s.yaml:2:22: faults[0].type: duplicate key 'type' (first at line 2)");
}

TEST(ConfigNode, AValueWhereASectionBelongsIsRefused) {
  // `mission: 42` read as an empty section, every field at its default.
  const auto root = ConfigNode::load_string("mission: 42\nphysics: fast\n", "s.yaml");
  EXPECT_EQ(error_of([&] { root.child("mission"); }),
            "s.yaml:1:10: mission: expected a mapping of keys or a list, got '42'");
  EXPECT_EQ(error_of([&] { root.optional_child("physics"); }),
            "s.yaml:2:10: physics: expected a mapping of keys or a list, got 'fast'");
}

TEST(ConfigNode, AListWhereANumberBelongsIsQuotedOnOneLine) {
  const auto root = ConfigNode::load_string("rate:\n  - 50\n  - {hz: 2}\n", "s.yaml");
  double rate = 0.0;
  EXPECT_EQ(error_of([&] { root.read("rate", rate); }),
            "s.yaml:2:3: rate: expected a number, got '[50, {hz: 2}]'");
}

TEST(ConfigNode, MissingFileIsAnError) {
  EXPECT_THAT(error_of([] { ConfigNode::load_file("/nonexistent/robot.yaml"); }),
              HasSubstr("/nonexistent/robot.yaml: cannot open YAML file"));
}

}  // namespace faultbench::robots
