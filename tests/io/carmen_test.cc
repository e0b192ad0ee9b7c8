#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/number_format.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;
using testing::write_text_file;

std::vector<Measurement> read_all(const std::filesystem::path& path,
                                  CarmenReaderOptions options = {}) {
  CarmenReader reader(path.string(), options);
  std::vector<Measurement> all;
  while (auto m = reader.next()) all.push_back(std::move(*m));
  return all;
}

std::string expect_input_error(const std::filesystem::path& path,
                               CarmenReaderOptions options = {}) {
  try {
    read_all(path, options);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

std::string flaser_line(int beams, double range = 1.5) {
  std::string line = "FLASER " + std::to_string(beams);
  for (int i = 0; i < beams; ++i) line += " " + format_number(range + 0.01 * i);
  return line + " 1 2 0.5 1.1 2.1 0.6 100.25 host 100.26\n";
}

TEST(CarmenReader, ParsesFlaserWithGmappingGeometry) {
  TemporaryDirectory dir;
  write_text_file(dir / "a.log", "# comment\n" + flaser_line(180));
  const auto all = read_all(dir / "a.log");
  ASSERT_EQ(all.size(), 1U);
  const auto& scan = std::get<LaserScan>(all[0]);
  EXPECT_EQ(scan.size(), 180U);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 40.0);
  EXPECT_DOUBLE_EQ(scan.timestamp_s, 100.25);
  EXPECT_FLOAT_EQ(scan.ranges_m[3], 1.53F);
  EXPECT_TRUE(scan.laser_pose->is_approx(Pose2(1, 2, 0.5)));
  EXPECT_TRUE(scan.odometry_pose->is_approx(Pose2(1.1, 2.1, 0.6)));
}

TEST(CarmenReader, ParamSetsMaximumRangeAndLaserOffset) {
  TemporaryDirectory dir;
  write_text_file(dir / "a.log",
                  "PARAM robot_front_laser_max 50 nohost 0\n"
                  "PARAM robot_frontlaser_offset 0.25 nohost 0\n" +
                      flaser_line(181));
  CarmenReader reader((dir / "a.log").string());
  const auto scan = std::get<LaserScan>(*reader.next());
  EXPECT_DOUBLE_EQ(scan.range_max_m, 50.0);
  EXPECT_TRUE(scan.laser_offset.is_approx(Pose2(0.25, 0, 0)));
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, std::numbers::pi / 180);
  EXPECT_EQ(reader.parameters().at("robot_front_laser_max"), "50");
  EXPECT_EQ(reader.statistics().messages.at("PARAM"), 2U);
}

TEST(CarmenReader, CountsAndSkipsUnknownTypes) {
  TemporaryDirectory dir;
  write_text_file(dir / "a.log", "NEFF 12.5\nSONAR 1 2 3\n" + flaser_line(4) + "NEFF 3\n");
  CarmenReader reader((dir / "a.log").string());
  int count = 0;
  while (reader.next()) ++count;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(reader.statistics().unknown.at("NEFF"), 2U);
  EXPECT_EQ(reader.statistics().unknown.at("SONAR"), 1U);
  EXPECT_EQ(reader.statistics().unknown_lines(), 3U);
}

// Text that is no CARMEN log is refused after kCarmenRecognitionLines lines without a known type
// (not read to its end), or at the end of a shorter file; comments do not count.
TEST(CarmenReader, RefusesTextWithoutACarmenMessage) {
  TemporaryDirectory dir;
  std::string long_text = "# a comment\n";
  for (std::size_t i = 0; i < kCarmenRecognitionLines + 50; ++i) long_text += "word 1 2\n";
  write_text_file(dir / "long.txt", long_text);
  CarmenReader reader((dir / "long.txt").string());
  try {
    reader.next();
    FAIL() << "read text as a CARMEN log";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), kCarmenRecognitionLines + 1);
    EXPECT_NE(std::string(error.what()).find("not a laser log: none of the first 100 lines"),
              std::string::npos)
        << error.what();
  }
  write_text_file(dir / "short.txt", "word 1 2\n");
  CarmenReader short_reader((dir / "short.txt").string());
  EXPECT_THROW(short_reader.next(), InputError);
  // A known line after that many unknown ones comes too late; before them it makes a log.
  write_text_file(dir / "log.txt", long_text + flaser_line(4));
  CarmenReader log_reader((dir / "log.txt").string());
  EXPECT_THROW(log_reader.next(), InputError);
  write_text_file(dir / "ok.txt", flaser_line(4) + long_text);
  CarmenReader ok_reader((dir / "ok.txt").string());
  EXPECT_TRUE(ok_reader.next().has_value());
  EXPECT_FALSE(ok_reader.next().has_value());
  EXPECT_EQ(ok_reader.statistics().unknown_lines(), kCarmenRecognitionLines + 50);
}

TEST(CarmenReader, ParsesRobotlaserOdomTrueposImuAndGps) {
  TemporaryDirectory dir;
  write_text_file(
      dir / "a.log",
      "ROBOTLASER1 0 -2.0943951 4.1887902 0.5 4.0 0.01 0 3 1 2 3 0 1 2 0.1 0.9 1.9 0.1 0 0 0 0 "
      "0 5.5 h 5.5\n"
      "ODOM 1 2 3 0.5 0.1 0 6.5 h 6.5\n"
      "TRUEPOS 1 2 0.3 4 5 0.6 7.5 h 7.5\n"
      "IMU 0.1 0.2 9.8 1 0 0 0 0 0 0 0.01 0.02 0.03 8.5 h 8.5\n"
      "NMEAGGA 0 8.5 48.1 N 11.5 W 4 9 0.8 0 520.5 0 0 0 9.5 h 9.5\n");
  const auto all = read_all(dir / "a.log");
  ASSERT_EQ(all.size(), 5U);
  const auto& scan = std::get<LaserScan>(all[0]);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -2.0943951);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, 0.5);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 4.0);
  EXPECT_EQ(scan.size(), 3U);
  EXPECT_TRUE(scan.laser_offset.is_approx(Pose2::between(Pose2(0.9, 1.9, 0.1), Pose2(1, 2, 0.1))));
  const auto& odom = std::get<Odometry>(all[1]);
  EXPECT_DOUBLE_EQ(odom.timestamp_s, 6.5);
  EXPECT_DOUBLE_EQ(odom.translational_velocity_mps, 0.5);
  EXPECT_DOUBLE_EQ(std::get<TruePose>(all[2]).pose.x(), 1.0);
  const auto& imu = std::get<ImuSample>(all[3]);
  EXPECT_DOUBLE_EQ(imu.linear_acceleration_mps2.z(), 9.8);
  ASSERT_TRUE(imu.orientation.has_value());
  EXPECT_DOUBLE_EQ(imu.angular_velocity_radps.z(), 0.03);
  const auto& fix = std::get<GpsFix>(all[4]);
  EXPECT_DOUBLE_EQ(fix.latitude_deg, 48.1);
  EXPECT_DOUBLE_EQ(fix.longitude_deg, -11.5);
  EXPECT_EQ(fix.fix_quality, 4);
  EXPECT_DOUBLE_EQ(fix.altitude_m, 520.5);
}

TEST(CarmenReader, MalformedLinesNameFileLineAndField) {
  TemporaryDirectory dir;
  const auto path = dir / "bad.log";
  write_text_file(path, flaser_line(3) + "FLASER 180 1 2 3 0 0 0 0 0 0 1 h 1\n");
  EXPECT_EQ(expect_input_error(path), path.string() + ":2: FLASER: expected 180 ranges, got 3");
  write_text_file(path, "ODOM 1 2 x 0 0 0 1 h 1\n");
  EXPECT_EQ(expect_input_error(path), path.string() + ":1: ODOM: theta: 'x' is not a number");
  write_text_file(path, "FLASER 2 1.0 nan 0 0 0 0 0 0 1 h 1\n");
  EXPECT_EQ(expect_input_error(path), path.string() + ":1: FLASER: range 1: 'nan' is not finite");
  write_text_file(path, "FLASER 2 1.0 -2 0 0 0 0 0 0 1 h 1\n");
  EXPECT_EQ(expect_input_error(path), path.string() + ":1: FLASER: range 1: negative range -2");
}

TEST(CarmenReader, SkipBadLinesCountsAndContinues) {
  TemporaryDirectory dir;
  const auto path = dir / "bad.log";
  write_text_file(path, flaser_line(3) + "FLASER 3 1 2\nODOM 1 2\n" + flaser_line(3));
  CarmenReaderOptions options;
  options.skip_bad_lines = true;
  CarmenReader reader(path.string(), options);
  int scans = 0;
  while (reader.next()) ++scans;
  EXPECT_EQ(scans, 2);
  EXPECT_EQ(reader.statistics().bad_lines, 2U);
  ASSERT_EQ(reader.statistics().first_bad_line_errors.size(), 2U);
  EXPECT_EQ(reader.statistics().first_bad_line_errors[0],
            path.string() + ":2: FLASER: truncated line: expected 14 fields, got 4");
}

TEST(CarmenReader, ReadsGzipTransparentlyAndRejectsTruncatedGzip) {
  TemporaryDirectory dir;
  std::string text;
  for (int i = 0; i < 200; ++i) text += flaser_line(180, 1.0 + i * 0.001);
  const auto gz_path = dir / "a.log.gz";
  gzFile out = gzopen(gz_path.c_str(), "wb");
  gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
  gzclose(out);
  EXPECT_EQ(read_all(gz_path).size(), 200U);

  const std::string compressed = testing::read_text_file(gz_path);
  const auto cut_path = dir / "cut.log.gz";
  write_text_file(cut_path, compressed.substr(0, compressed.size() / 2));
  const std::string message = expect_input_error(cut_path);
  EXPECT_NE(message.find(cut_path.string() + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("gzip: compressed data truncated or corrupt"), std::string::npos)
      << message;
}

TEST(CarmenReader, MissingFile) {
  EXPECT_EQ(expect_input_error("/nonexistent/x.log"), "/nonexistent/x.log: no such file");
}

TEST(CarmenWriter, RoundTripReadsBackIdentically) {
  TemporaryDirectory dir;
  std::vector<Measurement> written;
  LaserScan flaser;
  flaser.timestamp_s = 976052905.167303;
  const FlaserGeometry geometry = flaser_geometry(180);
  flaser.angle_min_rad = geometry.angle_min_rad;
  flaser.angle_increment_rad = geometry.angle_increment_rad;
  flaser.range_max_m = 40.0;
  for (int i = 0; i < 180; ++i) flaser.ranges_m.push_back(0.123F * static_cast<float>(i) + 0.01F);
  flaser.ranges_m[5] = 81.91F;
  flaser.laser_pose = Pose2(1.0 / 3.0, -2.5, 3.0);
  flaser.odometry_pose = Pose2(10.1, 20.2, -1.0);
  written.emplace_back(flaser);
  LaserScan urg;
  urg.sensor = "ROBOTLASER1";
  urg.timestamp_s = 12.345678901;
  urg.angle_min_rad = -2.0943951023931953;
  urg.angle_increment_rad = 0.006135923151542565;
  urg.range_max_m = 4.0;
  urg.ranges_m = {0.5F, 4.0F, 1.75F, 0.0F};
  urg.intensities = {1.0F, 2.0F, 3.0F, 4.0F};
  urg.laser_pose = Pose2(0.5, 0.25, 0.1);
  urg.odometry_pose = Pose2(0.4, 0.25, 0.1);
  urg.laser_offset = Pose2::between(*urg.odometry_pose, *urg.laser_pose);
  written.emplace_back(urg);
  written.emplace_back(Odometry{1.5, Pose2(1, 2, 0.3), 0.4, -0.1});
  written.emplace_back(TruePose{1.6, Pose2(1, 2, 0.3), Pose2(1.1, 2.1, 0.31)});
  ImuSample imu;
  imu.timestamp_s = 1.7;
  imu.linear_acceleration_mps2 = {0.1, -0.2, 9.81};
  imu.angular_velocity_radps = {0.01, 0.02, -0.03};
  imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  written.emplace_back(imu);
  written.emplace_back(GpsFix{1.8, 47.123456789, -8.5, 400.25, 4, 12, 0.7});
  written.emplace_back(GimbalState{1.9, 0.17453292519943295});

  const auto path = dir / "round.log";
  CarmenWriter writer(path);
  for (const auto& m : written) writer.write(m);
  writer.commit();
  const auto read = read_all(path);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& a = std::get<LaserScan>(written[k]);
    const auto& b = std::get<LaserScan>(read[k]);
    EXPECT_EQ(a.sensor, b.sensor);
    EXPECT_EQ(a.timestamp_s, b.timestamp_s);
    EXPECT_EQ(a.angle_min_rad, b.angle_min_rad);
    EXPECT_EQ(a.angle_increment_rad, b.angle_increment_rad);
    EXPECT_EQ(a.range_max_m, b.range_max_m);
    EXPECT_EQ(a.ranges_m, b.ranges_m);
    EXPECT_EQ(a.intensities, b.intensities);
    EXPECT_EQ(a.laser_pose->x(), b.laser_pose->x());
    EXPECT_EQ(a.laser_pose->theta(), b.laser_pose->theta());
    EXPECT_EQ(a.odometry_pose->y(), b.odometry_pose->y());
    EXPECT_TRUE(a.laser_offset.is_approx(b.laser_offset, 1e-12));
  }
  const auto& odom = std::get<Odometry>(read[2]);
  EXPECT_EQ(odom.timestamp_s, 1.5);
  EXPECT_EQ(odom.pose.theta(), Pose2(1, 2, 0.3).theta());
  EXPECT_EQ(odom.rotational_velocity_radps, -0.1);
  EXPECT_EQ(std::get<TruePose>(read[3]).odometry_pose.theta(), Pose2(0, 0, 0.31).theta());
  const auto& imu_read = std::get<ImuSample>(read[4]);
  EXPECT_EQ(imu_read.linear_acceleration_mps2, imu.linear_acceleration_mps2);
  EXPECT_EQ(imu_read.angular_velocity_radps, imu.angular_velocity_radps);
  EXPECT_EQ(imu_read.orientation->coeffs(), imu.orientation->coeffs());
  const auto& fix = std::get<GpsFix>(read[5]);
  EXPECT_EQ(fix.latitude_deg, 47.123456789);
  EXPECT_EQ(fix.longitude_deg, -8.5);
  EXPECT_EQ(fix.altitude_m, 400.25);
  EXPECT_EQ(fix.fix_quality, 4);
  EXPECT_EQ(fix.satellites, 12);
  EXPECT_EQ(fix.hdop, 0.7);
  const auto& gimbal = std::get<GimbalState>(read[6]);
  EXPECT_EQ(gimbal.timestamp_s, 1.9);
  EXPECT_EQ(gimbal.tilt_rad, 0.17453292519943295);
}

TEST(CarmenWriter, UncommittedWriterLeavesNoFile) {
  TemporaryDirectory dir;
  {
    CarmenWriter writer(dir / "never.log");
    writer.write(Odometry{});
  }
  EXPECT_TRUE(testing::list_files(dir.path()).empty());
}

}  // namespace
}  // namespace laserslam
