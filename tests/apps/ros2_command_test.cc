// Laser data through ROS 2: a segment of the real MIT CSAIL log converted to MCAP (and to a
// rosbag2 folder) with `laserslam convert` gives `slam` the same scans, odometry and mounting,
// so the same trajectory as the CARMEN original; `info` reads the converted bag's figures.
#include <gtest/gtest.h>

#include <sstream>

#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/log_source.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;

void write_segment(const std::filesystem::path& log, std::size_t scans_wanted,
                   const std::filesystem::path& out) {
  const auto source = open_log(log.string());
  CarmenWriter writer(out);
  std::size_t scans = 0;
  while (auto measurement = source->next()) {
    writer.write(*measurement);
    if (std::holds_alternative<LaserScan>(*measurement) && ++scans >= scans_wanted) break;
  }
  writer.commit();
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::istringstream in(testing::read_text_file(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

constexpr std::size_t kScans = 120;

TEST(Ros2Command, ConvertedLogGivesSlamTheSameTrajectory) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  TemporaryDirectory dir;
  write_segment(log, kScans, dir / "segment.log");
  const auto convert = run_cli({"convert", "--log", (dir / "segment.log").string(), "--out",
                                (dir / "segment.mcap").string(), "--quiet"});
  ASSERT_EQ(convert.exit_code, 0) << convert.error;
  const auto folder = run_cli({"convert", "--log", (dir / "segment.log").string(), "--out",
                               (dir / "bag").string(), "--quiet"});
  ASSERT_EQ(folder.exit_code, 0) << folder.error;
  ASSERT_TRUE(std::filesystem::exists(dir / "bag" / "metadata.yaml"));

  const std::string config = (testing::source_dir() / "configs" / "slam.yaml").string();
  std::vector<std::vector<std::string>> trajectories;
  for (const char* input : {"segment.log", "segment.mcap", "bag"}) {
    const std::string out = (dir / (std::string("out-") + input)).string();
    const auto slam = run_cli({"slam", "--log", (dir / input).string(), "--config", config, "--out",
                               out, "--particles", "4", "--quiet"});
    ASSERT_EQ(slam.exit_code, 0) << input << ": " << slam.error;
    trajectories.push_back(lines_of(std::filesystem::path(out) / "trajectory.tum"));
  }
  ASSERT_EQ(trajectories[0].size(), kScans + 1);  // and the header line
  // The same poses, scan by scan. sensor_msgs/LaserScan holds its angles as float32, so the
  // beams turn by up to 4e-8 rad (CSAIL's -pi/2 start angle): headings may differ in the 8th
  // digit, positions in the 6th decimal (µm), time stamps by the ns rounding.
  for (std::size_t copy = 1; copy < trajectories.size(); ++copy) {
    ASSERT_EQ(trajectories[copy].size(), trajectories[0].size());
    for (std::size_t i = 1; i < trajectories[0].size(); ++i) {
      std::istringstream a(trajectories[0][i]);
      std::istringstream b(trajectories[copy][i]);
      for (int field = 0; field < 8; ++field) {
        double x = 0.0;
        double y = 0.0;
        a >> x;
        b >> y;
        EXPECT_NEAR(x, y, field == 0 ? 2e-6 : 1e-5) << "scan " << i << " field " << field;
      }
    }
  }
}

TEST(Ros2Command, InfoOnAConvertedBag) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  TemporaryDirectory dir;
  write_segment(log, 50, dir / "segment.log");
  ASSERT_EQ(run_cli({"convert", "--log", (dir / "segment.log").string(), "--out",
                     (dir / "bag").string(), "--quiet"})
                .exit_code,
            0);
  const auto info = run_cli({"info", "--log", (dir / "bag").string()});
  ASSERT_EQ(info.exit_code, 0) << info.error;
  EXPECT_NE(info.output.find("/scan                    sensor_msgs/msg/LaserScan"),
            std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("      50 messages  (read as scan)"), std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("odometry from: /odom"), std::string::npos) << info.output;
}

}  // namespace
}  // namespace laserslam
