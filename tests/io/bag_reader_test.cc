// ROS 1 bags (format 2.0) as a measurement source: written here by the tests' own bag writer
// (uncompressed, bz2 and lz4 chunks) and read back message by message; the real MIT CSAIL bag
// against the CARMEN log it was made from; and bad bags.
#include "laserslam/io/bag_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "laserslam/common/error.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/log_source.h"
#include "support/bag_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::BagWriter;
using testing::TemporaryDirectory;

constexpr double kT0 = 1500000000.0;

RosHeader header(double t, const std::string& frame) { return {0, t, frame}; }

Eigen::Quaterniond yaw_quaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

RosLaserScan scan_message(double t, int i) {
  RosLaserScan m;
  m.header = header(t, "laser");
  m.angle_min = -1.5f;
  m.angle_max = 1.5f;
  m.angle_increment = 0.5f;
  m.range_min = 0.1f;
  m.range_max = 30.0f;
  for (int b = 0; b < 7; ++b) m.ranges.push_back(1.0f + 0.25f * static_cast<float>(b + i));
  m.intensities = {100.0f, 200.0f};
  return m;
}

// The robot drives along x at 1 m/s turning at 0.1 rad/s: poses are linear in time, so an
// interpolated odometry pose is exact.
Pose2 truth_at(double t) { return {t - kT0, 0.5, 0.1 * (t - kT0)}; }

RosOdometry odometry_message(double t) {
  RosOdometry m;
  m.header = header(t, "odom");
  m.child_frame_id = "base_link";
  const Pose2 pose = truth_at(t);
  m.position = {pose.x(), pose.y(), 0.0};
  m.orientation = yaw_quaternion(pose.theta());
  m.linear_velocity = {1.0, 0.0, 0.0};
  m.angular_velocity = {0.0, 0.0, 0.1};
  return m;
}

RosTransform transform(double t, const std::string& parent, const std::string& child,
                       const Pose2& pose) {
  return {header(t, parent), child, {pose.x(), pose.y(), 0.3}, yaw_quaternion(pose.theta())};
}

const Pose2 kLaserOffset(0.2, 0.05, 0.1);

// 2 s of data: tf_static, odometry at 10 Hz, scans at 10 Hz halfway between odometry readings,
// IMU at 50 Hz (every other one without orientation); a chunk every `per_chunk` messages.
void write_test_bag(const std::filesystem::path& path, const std::string& compression,
                    int per_chunk, bool odometry_topic = true) {
  BagWriter bag(path, compression);
  const auto tf_static = bag.add_connection("/tf_static", "tf2_msgs/TFMessage", "", true);
  const auto tf = bag.add_connection("/tf", "tf2_msgs/TFMessage");
  const auto scan = bag.add_connection("/scan", "sensor_msgs/LaserScan");
  const auto odom = odometry_topic ? bag.add_connection("/odom", "nav_msgs/Odometry") : 0;
  const auto imu = bag.add_connection("/imu", "sensor_msgs/Imu");
  bag.write(tf_static, kT0,
            testing::encode_tf_message({transform(kT0, "base_link", "laser", kLaserOffset)}));
  int written = 0;
  auto count = [&] {
    if (++written % per_chunk == 0) bag.flush_chunk();
  };
  for (int i = 0; i < 100; ++i) {
    const double t = kT0 + 0.02 * i;
    if (i % 5 == 0) {
      if (odometry_topic) {
        bag.write(odom, t, testing::encode_odometry(odometry_message(t)));
      } else {
        bag.write(tf, t,
                  testing::encode_tf_message({transform(t, "odom", "base_link", truth_at(t))}));
      }
      count();
    }
    if (i % 5 == 2 && i < 95) {
      bag.write(scan, t + 0.01, testing::encode_laser_scan(scan_message(t + 0.01, i)));
      count();
    }
    RosImu m;
    m.header = header(t, "imu");
    m.orientation = yaw_quaternion(0.01 * i);
    m.orientation_covariance[0] = i % 2 == 0 ? 0.01 : -1.0;
    m.angular_velocity = {0.0, 0.0, 0.1};
    m.linear_acceleration = {0.0, 0.0, 9.81};
    bag.write(imu, t, testing::encode_imu(m));
    count();
  }
}

std::vector<Measurement> read_all(MeasurementSource& source) {
  std::vector<Measurement> all;
  while (auto m = source.next()) all.push_back(std::move(*m));
  return all;
}

std::string read_error(const std::filesystem::path& path, const LogSourceOptions& options = {}) {
  try {
    auto source = open_log(path.string(), options);
    read_all(*source);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

class BagRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(BagRoundTrip, ReadsBackEveryMessageInTimeOrder) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", GetParam(), 17);
  BagReader reader((dir / "a.bag").string());
  const auto all = read_all(reader);
  std::size_t scans = 0, odometry = 0, imu = 0, imu_with_orientation = 0;
  double previous = 0.0;
  for (const auto& m : all) {
    EXPECT_GE(timestamp_of(m), previous) << "time order";
    previous = timestamp_of(m);
    if (const auto* scan = std::get_if<LaserScan>(&m)) {
      const int i = static_cast<int>(std::lround((scan->timestamp_s - 0.01 - kT0) / 0.02));
      const RosLaserScan sent = scan_message(scan->timestamp_s, i);
      EXPECT_EQ(scan->sensor, "/scan");
      EXPECT_EQ(scan->ranges_m, sent.ranges);
      EXPECT_EQ(scan->intensities, sent.intensities);
      EXPECT_DOUBLE_EQ(scan->angle_min_rad, -1.5);
      EXPECT_DOUBLE_EQ(scan->angle_increment_rad, 0.5);
      EXPECT_FLOAT_EQ(static_cast<float>(scan->range_min_m), 0.1f);
      EXPECT_DOUBLE_EQ(scan->range_max_m, 30.0);
      EXPECT_TRUE(scan->laser_offset.is_approx(kLaserOffset, 1e-12)) << scan->laser_offset;
      ASSERT_TRUE(scan->odometry_pose);
      // Interpolated between the readings 0.05 s before and after.
      EXPECT_TRUE(scan->odometry_pose->is_approx(truth_at(scan->timestamp_s), 1e-9))
          << *scan->odometry_pose << " vs " << truth_at(scan->timestamp_s);
      EXPECT_TRUE(scan->laser_pose->is_approx(truth_at(scan->timestamp_s) * kLaserOffset, 1e-9));
      ++scans;
    } else if (const auto* o = std::get_if<Odometry>(&m)) {
      EXPECT_TRUE(o->pose.is_approx(truth_at(o->timestamp_s), 1e-12));
      EXPECT_DOUBLE_EQ(o->translational_velocity_mps, 1.0);
      EXPECT_DOUBLE_EQ(o->rotational_velocity_radps, 0.1);
      ++odometry;
    } else if (const auto* sample = std::get_if<ImuSample>(&m)) {
      EXPECT_DOUBLE_EQ(sample->linear_acceleration_mps2.z(), 9.81);
      EXPECT_DOUBLE_EQ(sample->angular_velocity_radps.z(), 0.1);
      imu_with_orientation += sample->orientation ? 1U : 0U;
      ++imu;
    }
  }
  EXPECT_EQ(scans, 19U);
  EXPECT_EQ(odometry, 20U);
  EXPECT_EQ(imu, 100U);
  EXPECT_EQ(imu_with_orientation, 50U);
  EXPECT_EQ(reader.statistics().scans_without_odometry, 0U);
  EXPECT_EQ(reader.statistics().odometry_source, "/odom");
  EXPECT_EQ(reader.chunks_read(), 9U);  // 140 messages in chunks of 17
}

INSTANTIATE_TEST_SUITE_P(Compression, BagRoundTrip, ::testing::Values("none", "bz2", "lz4"));

TEST(BagReader, StreamsChunkByChunk) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", "lz4", 10);
  BagReader reader((dir / "a.bag").string());
  ASSERT_TRUE(reader.next());
  EXPECT_LE(reader.chunks_read(), 2U);  // not the 14 chunks of the bag
  EXPECT_LT(reader.fraction_consumed(), 0.2);
  read_all(reader);
  EXPECT_EQ(reader.chunks_read(), 14U);
  EXPECT_DOUBLE_EQ(reader.fraction_consumed(), 1.0);
}

TEST(BagReader, MergesOverlappingChunksByTime) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "a.bag", "bz2");
    const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
    for (int parity = 0; parity < 2; ++parity) {  // odd stamps in one chunk, even in the next
      for (int i = parity; i < 20; i += 2) {
        bag.write(odom, kT0 + 0.1 * i, testing::encode_odometry(odometry_message(kT0 + 0.1 * i)));
      }
      bag.flush_chunk();
    }
  }
  BagReader reader((dir / "a.bag").string());
  const auto all = read_all(reader);
  ASSERT_EQ(all.size(), 20U);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_NEAR(timestamp_of(all[i]), kT0 + 0.1 * static_cast<double>(i), 1e-6);
  }
}

TEST(BagReader, OdometryFromTfWhenTheBagHasNoOdometryTopic) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", "none", 1000, false);
  BagReader reader((dir / "a.bag").string());
  std::size_t scans = 0;
  for (const auto& m : read_all(reader)) {
    if (const auto* scan = std::get_if<LaserScan>(&m)) {
      ASSERT_TRUE(scan->odometry_pose);
      EXPECT_TRUE(scan->odometry_pose->is_approx(truth_at(scan->timestamp_s), 1e-9));
      EXPECT_TRUE(scan->laser_offset.is_approx(kLaserOffset, 1e-12));
      ++scans;
    }
  }
  EXPECT_EQ(scans, 19U);
  EXPECT_EQ(reader.statistics().odometry_source, "tf odom -> base_link");
}

TEST(BagReader, ListsTopicsWithTypesCountsAndRoles) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", "none", 50);
  const BagReader reader((dir / "a.bag").string());
  const auto topics = reader.topics();
  ASSERT_EQ(topics.size(), 5U);
  EXPECT_EQ(topics[0].topic, "/imu");
  EXPECT_EQ(topics[0].type, "sensor_msgs/Imu");
  EXPECT_EQ(topics[0].messages, 100U);
  EXPECT_EQ(topics[0].role, "imu");
  EXPECT_EQ(topics[2].topic, "/scan");
  EXPECT_EQ(topics[2].messages, 19U);
  EXPECT_EQ(topics[2].role, "scan");
}

TEST(BagReader, TopicSelection) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "two.bag");
    const auto front = bag.add_connection("/front/scan", "sensor_msgs/LaserScan");
    const auto rear = bag.add_connection("/rear/scan", "sensor_msgs/LaserScan");
    bag.add_connection("/odom", "nav_msgs/Odometry");
    bag.write(front, kT0, testing::encode_laser_scan(scan_message(kT0, 0)));
    bag.write(rear, kT0 + 0.05, testing::encode_laser_scan(scan_message(kT0 + 0.05, 1)));
  }
  const std::string file = (dir / "two.bag").string();
  EXPECT_EQ(read_error(dir / "two.bag"),
            file +
                ": scan_topic: the bag has 2 sensor_msgs/LaserScan topics (/front/scan, "
                "/rear/scan); choose one with --scan-topic");
  LogSourceOptions options;
  options.scan_topic = "/rear/scan";
  auto source = open_log(file, options);
  const auto all = read_all(*source);
  ASSERT_EQ(all.size(), 1U);
  EXPECT_EQ(std::get<LaserScan>(all[0]).sensor, "/rear/scan");
  EXPECT_FALSE(std::get<LaserScan>(all[0]).odometry_pose);  // the /odom topic is empty
  options.scan_topic = "/scan";
  EXPECT_EQ(read_error(dir / "two.bag", options),
            file +
                ": scan_topic: no topic /scan in the bag (sensor_msgs/LaserScan topics: "
                "/front/scan, /rear/scan)");
  options.scan_topic = "/odom";
  EXPECT_EQ(read_error(dir / "two.bag", options),
            file + ": scan_topic: topic /odom is nav_msgs/Odometry, not sensor_msgs/LaserScan");
}

TEST(BagReader, OpenLogChoosesTheReaderByContent) {
  TemporaryDirectory dir;
  write_test_bag(dir / "looks-like-carmen.log", "bz2", 40);
  auto source = open_log((dir / "looks-like-carmen.log").string());
  EXPECT_NE(dynamic_cast<BagReader*>(source.get()), nullptr);
  LogSourceOptions options;
  options.carmen.range_max_override_m = 12.0;  // --range-max applies to bags too
  source = open_log((dir / "looks-like-carmen.log").string(), options);
  for (const auto& m : read_all(*source)) {
    if (const auto* scan = std::get_if<LaserScan>(&m)) {
      EXPECT_DOUBLE_EQ(scan->range_max_m, 12.0);
    }
  }
}

// --- bad bags -------------------------------------------------------------------------------

constexpr std::size_t kFirstChunk = 13 + 4104;  // after the magic line and the bag header record

std::string bytes_of(const std::filesystem::path& path) { return testing::read_text_file(path); }

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int size) {
  std::uint64_t value = 0;
  for (int i = size - 1; i >= 0; --i)
    value = (value << 8U) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST(BagReader, TruncatedBagNamesFileAndRecord) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", "bz2", 40);
  const std::string bytes = bytes_of(dir / "a.bag");
  const std::uint64_t index_position =
      little_endian(bytes, bytes.find("index_pos=") + std::string("index_pos=").size(), 8);
  // Cut inside the chunks: the index the bag header points at is gone.
  testing::write_text_file(dir / "half.bag", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(read_error(dir / "half.bag"),
            (dir / "half.bag").string() + ": bag header at byte 13: index position " +
                std::to_string(index_position) + " is outside the file (" +
                std::to_string(bytes.size() / 2) + " bytes): truncated?");
  // Cut right after the header length of the bag header record.
  testing::write_text_file(dir / "tiny.bag", bytes.substr(0, 20));
  const auto header_length = little_endian(bytes, 13, 4);
  EXPECT_EQ(read_error(dir / "tiny.bag"),
            (dir / "tiny.bag").string() +
                ": record at byte 13: truncated: its header needs bytes "
                "up to " +
                std::to_string(17 + header_length) + ", the file ends at 20");
  // Cut inside the index: its last record's data is not whole.
  testing::write_text_file(dir / "cut.bag", bytes.substr(0, bytes.size() - 4));
  const std::string cut = read_error(dir / "cut.bag");
  EXPECT_TRUE(cut.starts_with((dir / "cut.bag").string() + ": chunk info at byte ")) << cut;
  EXPECT_NE(cut.find(": truncated: its data needs bytes up to " + std::to_string(bytes.size()) +
                     ", the file ends at " + std::to_string(bytes.size() - 4)),
            std::string::npos)
      << cut;
}

TEST(BagReader, UnknownCompressionNamesTheChunk) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "a.bag", "zstd");
    const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
    bag.write(odom, kT0, testing::encode_odometry(odometry_message(kT0)));
  }
  EXPECT_EQ(read_error(dir / "a.bag"),
            (dir / "a.bag").string() + ": chunk at byte " + std::to_string(kFirstChunk) +
                ": unknown compression 'zstd' (expected none, bz2 or lz4)");
}

TEST(BagReader, CorruptCompressedDataNamesTheChunk) {
  TemporaryDirectory dir;
  write_test_bag(dir / "a.bag", "bz2", 40);
  std::string bytes = bytes_of(dir / "a.bag");
  bytes[bytes.find("BZh9")] = 'X';  // the first chunk's bz2 stream magic
  testing::write_text_file(dir / "bz2.bag", bytes);
  EXPECT_EQ(read_error(dir / "bz2.bag"), (dir / "bz2.bag").string() + ": chunk at byte " +
                                             std::to_string(kFirstChunk) +
                                             ": bz2 data corrupt (no bz2 stream magic)");
  bytes = bytes_of(dir / "a.bag");
  bytes[bytes.find("BZh9") + 200] ^= 0x55;  // inside the compressed blocks
  testing::write_text_file(dir / "bz2-body.bag", bytes);
  EXPECT_TRUE(read_error(dir / "bz2-body.bag")
                  .starts_with((dir / "bz2-body.bag").string() + ": chunk at byte " +
                               std::to_string(kFirstChunk) + ": bz2 data"));

  write_test_bag(dir / "b.bag", "lz4", 40);
  bytes = bytes_of(dir / "b.bag");
  bytes[bytes.find("\x04\x22\x4d\x18")] = 0x05;  // the first chunk's LZ4 frame magic
  testing::write_text_file(dir / "lz4.bag", bytes);
  EXPECT_TRUE(read_error(dir / "lz4.bag")
                  .starts_with((dir / "lz4.bag").string() + ": chunk at byte " +
                               std::to_string(kFirstChunk) + ": lz4 data corrupt ("))
      << read_error(dir / "lz4.bag");
}

TEST(BagReader, TruncatedMessageNamesChunkRecordAndField) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "a.bag");
    const auto scan = bag.add_connection("/scan", "sensor_msgs/LaserScan");
    std::string message = testing::encode_laser_scan(scan_message(kT0, 0));
    message.resize(message.size() - 10);  // cuts into the intensities' count
    bag.write(scan, kT0, message);
  }
  const std::string error = read_error(dir / "a.bag");
  EXPECT_TRUE(error.starts_with((dir / "a.bag").string() + ": chunk at byte " +
                                std::to_string(kFirstChunk) + ", record at offset "))
      << error;
  EXPECT_NE(error.find(" (topic /scan): sensor_msgs/LaserScan: message ends in field intensities "
                       "(needs 4 bytes at byte "),
            std::string::npos)
      << error;
}

TEST(BagReader, ForeignDefinitionsAndVersionsAreRejected) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "md5.bag");
    const auto scan =
        bag.add_connection("/scan", "sensor_msgs/LaserScan", "0123456789abcdef0123456789abcdef");
    bag.write(scan, kT0, testing::encode_laser_scan(scan_message(kT0, 0)));
  }
  EXPECT_EQ(read_error(dir / "md5.bag"),
            (dir / "md5.bag").string() +
                ": topic /scan: sensor_msgs/LaserScan with definition MD5 "
                "0123456789abcdef0123456789abcdef (expected 90c7ef2dc6895d81024acba2ac42f369): a "
                "different message layout");
  testing::write_text_file(dir / "old.bag", "#ROSBAG V1.2\nwhatever follows");
  EXPECT_EQ(read_error(dir / "old.bag"),
            (dir / "old.bag").string() + ": ROS bag version 1.2 is not supported (only 2.0)");
}

TEST(BagReader, BagWithoutLaserScansYieldsNone) {
  TemporaryDirectory dir;
  {
    BagWriter bag(dir / "a.bag", "lz4");
    const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
    bag.write(odom, kT0, testing::encode_odometry(odometry_message(kT0)));
  }
  BagReader reader((dir / "a.bag").string());
  const auto all = read_all(reader);
  ASSERT_EQ(all.size(), 1U);
  EXPECT_TRUE(std::holds_alternative<Odometry>(all[0]));
}

// --- the real MIT CSAIL bag against the CARMEN log it was made from ---------------------------

TEST(BagReader, MitCsailBagCarriesTheScansAndOdometryOfTheClf) {
  LASERSLAM_REQUIRE_DATASET(bag_path, "csail/mit-csail.clf2bag.bag");
  LASERSLAM_REQUIRE_DATASET(clf_path, "csail/mit-csail.clf.gz");
  BagReader bag(bag_path.string());
  CarmenReader clf(clf_path.string());
  std::size_t scans = 0;
  double max_range_difference_m = 0.0;
  double max_pose_difference = 0.0;
  std::optional<Measurement> b;
  while (true) {
    do {
      b = bag.next();
    } while (b && !std::holds_alternative<LaserScan>(*b));
    std::optional<Measurement> c;
    do {
      c = clf.next();
    } while (c && !std::holds_alternative<LaserScan>(*c));
    ASSERT_EQ(b.has_value(), c.has_value()) << "after " << scans << " scans";
    if (!b) break;
    const auto& from_bag = std::get<LaserScan>(*b);
    const auto& from_clf = std::get<LaserScan>(*c);
    ASSERT_EQ(from_bag.size(), from_clf.size());
    EXPECT_NEAR(from_bag.angle_min_rad, from_clf.angle_min_rad, 1e-6);
    EXPECT_NEAR(from_bag.angle_increment_rad, from_clf.angle_increment_rad, 1e-7);
    for (std::size_t i = 0; i < from_bag.size(); ++i) {
      max_range_difference_m = std::max<double>(
          max_range_difference_m, std::abs(from_bag.ranges_m[i] - from_clf.ranges_m[i]));
    }
    ASSERT_TRUE(from_bag.odometry_pose && from_clf.odometry_pose);
    const Pose2 difference = Pose2::between(*from_clf.odometry_pose, *from_bag.odometry_pose);
    max_pose_difference = std::max(
        {max_pose_difference, difference.translation().norm(), std::abs(difference.theta())});
    EXPECT_TRUE(from_bag.laser_pose->is_approx(*from_clf.laser_pose, 1e-6));
    ++scans;
  }
  EXPECT_EQ(scans, 1988U);
  EXPECT_LT(max_range_difference_m, 1e-3);  // ranges: float32 in the bag, 3 decimals in the clf
  EXPECT_LT(max_pose_difference, 1e-6);
  EXPECT_EQ(bag.statistics().scans_without_odometry, 0U);
  EXPECT_EQ(bag.statistics().scans_without_laser_offset, 0U);
  RecordProperty("max_range_difference_m", std::to_string(max_range_difference_m));
}

}  // namespace
}  // namespace laserslam
