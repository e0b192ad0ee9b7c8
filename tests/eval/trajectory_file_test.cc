// Trajectories to evaluate: TUM files or laser logs (one pose per scan), chosen by content.
#include "laserslam/eval/trajectory_file.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "support/bag_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;
using testing::write_text_file;

std::string flaser(double t, const std::string& pose, const std::string& odometry) {
  std::string line = "FLASER 3 1.0 1.5 2.0 " + pose + " " + odometry + " ";
  return line + std::to_string(t) + " host " + std::to_string(t) + "\n";
}

std::string read_error(const std::filesystem::path& path,
                       const TrajectoryFileOptions& options = {}) {
  try {
    read_trajectory_file(path, options);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

TEST(TrajectoryFile, ReadsTumFiles) {
  TemporaryDirectory dir;
  write_text_file(dir / "a.tum",
                  "# timestamp x y z qx qy qz qw\n"
                  "1.5 1 2 0 0 0 0.247403959 0.968912422\n"
                  "2.5 3 4 0 0 0 0 1\n");
  const TrajectoryFile file = read_trajectory_file(dir / "a.tum");
  EXPECT_EQ(file.format, "tum");
  ASSERT_EQ(file.poses.size(), 2U);
  EXPECT_DOUBLE_EQ(file.poses[0].timestamp_s, 1.5);
  EXPECT_TRUE(file.poses[0].pose.is_approx(Pose2(1, 2, 0.5), 1e-8)) << file.poses[0].pose;
}

TEST(TrajectoryFile, ReadsTheLoggedOrOdometryPosesOfALogsScans) {
  TemporaryDirectory dir;
  write_text_file(dir / "a.log", "ODOM 0 0 0 0 0 0 0.5 h 0.5\n" +
                                     flaser(1.0, "1 2 0.5", "7 8 0.1") +
                                     flaser(2.0, "3 4 0.6", "9 10 0.2"));
  const TrajectoryFile logged = read_trajectory_file(dir / "a.log");
  EXPECT_EQ(logged.format, "log");
  ASSERT_EQ(logged.poses.size(), 2U);
  EXPECT_TRUE(logged.poses[1].pose.is_approx(Pose2(3, 4, 0.6)));
  EXPECT_DOUBLE_EQ(logged.poses[1].timestamp_s, 2.0);
  TrajectoryFileOptions options;
  options.log_pose = LogPose::kOdometry;
  const TrajectoryFile odometry = read_trajectory_file(dir / "a.log", options);
  EXPECT_TRUE(odometry.poses[0].pose.is_approx(Pose2(7, 8, 0.1)));
}

TEST(TrajectoryFile, TakesTheScansOfOneSensor) {
  TemporaryDirectory dir;
  std::string rear = flaser(1.5, "5 5 0", "5 5 0");
  rear.replace(0, 6, "RLASER");
  write_text_file(dir / "a.log",
                  flaser(1.0, "1 2 0.5", "0 0 0") + rear + flaser(2.0, "3 4 0.6", "0 0 0"));
  EXPECT_EQ(read_trajectory_file(dir / "a.log").poses.size(), 2U);
  TrajectoryFileOptions options;
  options.scan_sensor = "RLASER";
  EXPECT_EQ(read_trajectory_file(dir / "a.log", options).poses.size(), 1U);
  options.scan_sensor = "ROBOTLASER1";
  EXPECT_EQ(read_error(dir / "a.log", options),
            (dir / "a.log").string() +
                ": log holds no scans of sensor ROBOTLASER1 to take poses "
                "from");
}

TEST(TrajectoryFile, ReadsTheScanPosesOfABag) {
  TemporaryDirectory dir;
  {
    testing::BagWriter bag(dir / "a.bag", "lz4");
    const auto scan = bag.add_connection("/scan", "sensor_msgs/LaserScan");
    const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
    for (int i = 0; i < 5; ++i) {
      const double t = 10.0 + i;
      RosOdometry o;
      o.header = {0, t, "odom"};
      o.position = {1.0 * i, 2.0, 0.0};
      bag.write(odom, t, testing::encode_odometry(o));
      RosLaserScan s;
      s.header = {0, t, ""};
      s.ranges = {1.0f, 2.0f};
      bag.write(scan, t, testing::encode_laser_scan(s));
    }
  }
  const TrajectoryFile file = read_trajectory_file(dir / "a.bag");
  EXPECT_EQ(file.format, "log");
  ASSERT_EQ(file.poses.size(), 5U);
  EXPECT_DOUBLE_EQ(file.poses[3].timestamp_s, 13.0);
  EXPECT_TRUE(file.poses[3].pose.is_approx(Pose2(3, 2, 0)));
}

TEST(TrajectoryFile, EmptyOrBadInputNamesTheFile) {
  TemporaryDirectory dir;
  write_text_file(dir / "empty.tum", "# nothing\n");
  EXPECT_EQ(read_error(dir / "empty.tum"),
            (dir / "empty.tum").string() + ": trajectory holds no poses");
  write_text_file(dir / "odom.log", "ODOM 0 0 0 0 0 0 0.5 h 0.5\n");
  EXPECT_EQ(read_error(dir / "odom.log"),
            (dir / "odom.log").string() + ": log holds no scans to take poses from");
  write_text_file(dir / "bad.tum", "1.5 1 2 0 0 0 0 1\n2.5 3 abc 0 0 0 0 1\n");
  EXPECT_EQ(read_error(dir / "bad.tum"),
            (dir / "bad.tum").string() + ":2: TUM: y: 'abc' is not a number");
  write_text_file(dir / "short.tum", "1.5 1 2 0 0 0 1\n");
  EXPECT_EQ(
      read_error(dir / "short.tum"),
      (dir / "short.tum").string() + ":1: TUM: expected 8 fields (t x y z qx qy qz qw), got 7");
  EXPECT_EQ(read_error(dir / "none.tum"), (dir / "none.tum").string() + ": no such file");
}

}  // namespace
}  // namespace laserslam
