// A short simulated run recorded to CSV and to its bag and read back: every message equals, field
// by field, the one the observer saw live, and the bag's replay is the CSVs'.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "robots/telemetry_bag.h"
#include "robots/telemetry_csv_reader.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "tests/robots/message_flatten.h"
#include "tests/scratch.h"

namespace faultbench::robots {

TEST(TelemetryRoundTrip, ARecordedRunReadsBackAsTheLiveMessages) {
  namespace fs = std::filesystem;
  const std::string dir = test_scratch::scratch_path("telemetry_roundtrip");
  fs::remove_all(dir);
  scenarios::ScenarioSpec spec = scenarios::load_scenario(std::string(FAULTBENCH_SOURCE_DIR) +
                                                          "/scenarios/flatyre_jackal.yaml");
  spec.mission.duration = 6.0;
  std::map<std::string, std::vector<TopicMessage>> live;
  scenarios::RunOptions options;
  options.output_dir = dir;
  options.observer = [&](const TopicMessage& m) { live[m.topic].push_back(m); };
  scenarios::run_scenario(spec, options);

  TelemetryCsvReader reader(dir);
  EXPECT_TRUE(reader.notes().empty());
  std::map<std::string, std::vector<TopicMessage>> read;
  std::int64_t last = std::numeric_limits<std::int64_t>::min();
  std::size_t total = 0;
  while (auto m = reader.next()) {
    EXPECT_GE(m->time_ns, last) << "the merged stream goes back in time";
    last = m->time_ns;
    read[m->topic].push_back(std::move(*m));
    ++total;
  }
  ASSERT_GE(live.size(), 12u);
  ASSERT_EQ(read.size(), live.size());
  std::size_t live_total = 0;
  for (const auto& [topic, messages] : live) {
    live_total += messages.size();
    const auto& back = read[topic];
    ASSERT_EQ(back.size(), messages.size()) << topic;
    for (std::size_t i = 0; i < messages.size(); ++i) {
      ASSERT_EQ(back[i].time_ns, messages[i].time_ns) << topic << " #" << i;
      ASSERT_EQ(back[i].message.index(), messages[i].message.index()) << topic;
      ASSERT_EQ(flatten(back[i].message), flatten(messages[i].message)) << topic << " #" << i;
    }
  }
  EXPECT_EQ(total, live_total);

  // The bag gives the same stream in the same order, but for ROS's time 0 at 1 ns.
  TelemetryCsvReader csv(dir);
  TelemetryBagReader bag(dir + "/run.bag");
  std::size_t compared = 0;
  while (auto from_csv = csv.next()) {
    const auto from_bag = bag.next();
    ASSERT_TRUE(from_bag) << "the bag ends after " << compared << " messages";
    ASSERT_EQ(from_bag->topic, from_csv->topic) << "#" << compared;
    ASSERT_EQ(from_bag->time_ns, std::max<std::int64_t>(from_csv->time_ns, 1)) << "#" << compared;
    ASSERT_EQ(flatten(from_bag->message), flatten(from_csv->message)) << from_csv->topic;
    ++compared;
  }
  EXPECT_FALSE(bag.next());
  EXPECT_EQ(compared, live_total);
}

}  // namespace faultbench::robots
