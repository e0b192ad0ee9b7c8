// The IMU beside a live scanner, merged into a recording in time order: before a scan at t, the
// samples stamped up to t; the rest waits for a later scan or for the end.
#include "laserslam/io/imu_log_follower.h"

#include <gtest/gtest.h>

#include <fstream>

#include "laserslam/io/carmen_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

ImuSample imu_at(double t) {
  ImuSample sample;
  sample.timestamp_s = t;
  sample.orientation = Eigen::Quaterniond(1.0, 0.0, 0.0, 0.0);
  return sample;
}

// Appends lines and flushes them, as the IMU logger beside the scanner does.
void append(const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::app);
  file << text;
}

std::vector<double> stamps(const std::vector<ImuSample>& samples) {
  std::vector<double> t;
  t.reserve(samples.size());
  for (const auto& sample : samples) t.push_back(sample.timestamp_s);
  return t;
}

TEST(ImuLogFollower, GivesTheSamplesUpToEachScanAndKeepsTheNewerOnesForLater) {
  testing::TemporaryDirectory dir;
  const auto path = dir / "imu.log";
  GrowingLog log(path.string());
  ImuLogFollower follower(log);
  EXPECT_TRUE(follower.take_until(1.0).empty());  // the logger has not started: no wait, none
  append(path, "# logger header\n" + carmen_line(imu_at(0.99)) + carmen_line(imu_at(1.0)) +
                   "ODOM 0 0 0 0 0 0 1.005 h 1.005\n" + carmen_line(imu_at(1.01)) +
                   carmen_line(imu_at(1.02)));
  EXPECT_EQ(stamps(follower.take_until(1.0)), (std::vector<double>{0.99, 1.0}));
  EXPECT_TRUE(follower.take_until(1.005).empty());  // 1.01 is read, but it is after this scan
  EXPECT_EQ(stamps(follower.take_until(1.015)), (std::vector<double>{1.01}));
  append(path, carmen_line(imu_at(1.03)) + carmen_line(imu_at(1.04)).substr(0, 10));
  EXPECT_EQ(stamps(follower.take_until(1.05)), (std::vector<double>{1.02, 1.03}));  // whole lines
  EXPECT_EQ(follower.samples_read(), 5u);  // the ODOM line is not an IMU sample
  EXPECT_DOUBLE_EQ(follower.end_s(), 1.03);
}

TEST(ImuLogFollower, AtTheEndReadsOnUntilTheLastScanIsCoveredAndLeavesNothingBehind) {
  testing::TemporaryDirectory dir;
  const auto path = dir / "imu.log";
  append(path, carmen_line(imu_at(2.0)) + carmen_line(imu_at(2.01)) + carmen_line(imu_at(2.02)));
  GrowingLog log(path.string());
  ImuLogFollower follower(log);
  EXPECT_EQ(stamps(follower.take_until(2.0)), (std::vector<double>{2.0}));
  // The last scan at 2.015: covered by what is written; everything read goes out.
  ImuLogFollower::Rest rest = follower.take_rest(2.015, 1.0);
  EXPECT_TRUE(rest.covered);
  EXPECT_EQ(stamps(rest.samples), (std::vector<double>{2.01, 2.02}));
  // A logger that stopped before the last scan: waited for, said so.
  rest = follower.take_rest(3.0, 0.05);
  EXPECT_FALSE(rest.covered);
  EXPECT_TRUE(rest.samples.empty());
}

}  // namespace
}  // namespace laserslam
