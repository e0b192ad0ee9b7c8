#include "laserslam/pipelines/logs/log_summary.h"

#include <gtest/gtest.h>

#include "laserslam/io/carmen_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

TEST(LogSummary, CountsDurationGeometryAndPathLength) {
  testing::TemporaryDirectory dir;
  std::string text = "PARAM robot_front_laser_max 50 nohost 0\n";
  for (int i = 0; i < 5; ++i) {
    text += "ODOM " + std::to_string(i) + " 0 0 0 0 0 " + std::to_string(10 + i) + " h 0\n";
    text += "FLASER 3 1 2 60 " + std::to_string(2 * i) + " 0 0 " + std::to_string(i) + " 0 0 " +
            std::to_string(10.5 + i) + " h 0\n";
  }
  testing::write_text_file(dir / "a.log", text);
  CarmenReader reader((dir / "a.log").string());
  const LogSummary summary = summarize_log(reader);
  EXPECT_EQ(summary.messages.at("laser"), 5U);
  EXPECT_EQ(summary.messages.at("odometry"), 5U);
  EXPECT_DOUBLE_EQ(summary.duration_s(), 14.5 - 10.0);
  EXPECT_DOUBLE_EQ(summary.odometry_path_length_m, 4.0);
  EXPECT_DOUBLE_EQ(summary.laser_path_length_m, 8.0);
  const auto& scans = summary.scans_by_sensor.at("FLASER");
  EXPECT_EQ(scans.beams_max, 3U);
  EXPECT_DOUBLE_EQ(scans.range_max_m, 50.0);
  EXPECT_EQ(scans.no_return_beams, 5U) << "the 60 m readings are beyond the 50 m maximum";
  EXPECT_EQ(summary.time_steps_backwards, 0U);
  EXPECT_DOUBLE_EQ(summary.metrics().number("laser_messages"), 5.0);
}

}  // namespace
}  // namespace laserslam
