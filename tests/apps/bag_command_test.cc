// Every command that reads a log reads a ROS bag too (chosen by content), with the topics
// selectable on the command line.
#include <gtest/gtest.h>

#include "laserslam/io/metrics.h"
#include "support/bag_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::BagWriter;
using testing::run_cli;
using testing::TemporaryDirectory;

// Two laser topics of 20 scans each (a wall 3 m ahead of a robot driving along x), odometry.
void write_bag(const std::filesystem::path& path, bool with_scans = true) {
  BagWriter bag(path, "lz4");
  const auto front = bag.add_connection("/front/scan", "sensor_msgs/LaserScan");
  const auto rear = bag.add_connection("/rear/scan", "sensor_msgs/LaserScan");
  const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
  for (int i = 0; i < 20; ++i) {
    const double t = 100.0 + 0.1 * i;
    RosOdometry o;
    o.header = {0, t, "odom"};
    o.child_frame_id = "base_link";
    o.position = {0.05 * i, 0.0, 0.0};
    bag.write(odom, t, testing::encode_odometry(o));
    if (!with_scans) continue;
    RosLaserScan s;
    s.header = {0, t, "base_link"};
    s.angle_min = -0.5f;
    s.angle_max = 0.5f;
    s.angle_increment = 0.01f;
    s.range_max = 20.0f;
    for (int b = 0; b <= 100; ++b) {
      const double angle = -0.5 + 0.01 * b;
      s.ranges.push_back(static_cast<float>((3.0 - 0.05 * i) / std::cos(angle)));
    }
    bag.write(front, t, testing::encode_laser_scan(s));
    bag.write(rear, t + 0.05, testing::encode_laser_scan(s));
  }
}

TEST(BagCommands, InfoListsTopicsTypesAndCounts) {
  TemporaryDirectory dir;
  write_bag(dir / "a.bag");
  const auto result =
      run_cli({"info", "--log", (dir / "a.bag").string(), "--scan-topic", "/rear/scan"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("/front/scan              sensor_msgs/LaserScan              20 "
                               "messages\n"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("/rear/scan               sensor_msgs/LaserScan              20 "
                               "messages  (read as scan)"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("/odom                    nav_msgs/Odometry                  20 "
                               "messages  (read as odometry)"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("scans /rear/scan: 20, 101 beams"), std::string::npos)
      << result.output;
}

TEST(BagCommands, MapReadsTheChosenScanTopic) {
  TemporaryDirectory dir;
  write_bag(dir / "a.bag");
  const auto result = run_cli({"map", "--log", (dir / "a.bag").string(), "--out",
                               (dir / "out").string(), "--scan-topic", "/front/scan", "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_EQ(metrics.number("scans"), 20.0);
  EXPECT_NEAR(metrics.number("trajectory_length_m"), 0.95, 1e-9);  // 19 steps of 5 cm
  EXPECT_GT(metrics.number("occupied_cells"), 10.0);
}

TEST(BagCommands, BadBagsGiveOneClearLine) {
  TemporaryDirectory dir;
  write_bag(dir / "a.bag");
  write_bag(dir / "odom-only.bag", false);
  struct Case {
    std::vector<std::string> arguments;
    int exit_code;
    std::string message;
  };
  const std::string a = (dir / "a.bag").string();
  const std::vector<Case> cases = {
      {{"map", "--log", a, "--out", (dir / "out").string()},
       3,
       a + ": scan_topic: the bag has 2 sensor_msgs/LaserScan topics (/front/scan, /rear/scan); "
           "choose one with --scan-topic"},
      {{"map", "--log", a, "--out", (dir / "out").string(), "--scan-topic", "/side/scan"},
       3,
       a + ": scan_topic: no topic /side/scan in the bag (sensor_msgs/LaserScan topics: "
           "/front/scan, /rear/scan)"},
      {{"map", "--log", (dir / "odom-only.bag").string(), "--out", (dir / "out").string()},
       3,
       (dir / "odom-only.bag").string() + ": log holds no laser scans"},
  };
  for (const auto& c : cases) {
    const auto result = run_cli(c.arguments);
    EXPECT_EQ(result.exit_code, c.exit_code) << result.error;
    EXPECT_EQ(result.error, "laserslam: error: " + c.message + "\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json"));
  }
}

}  // namespace
}  // namespace laserslam
