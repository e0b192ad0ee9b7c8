// ROS 1 bags (io/bag_reader, io/bag_file, io/bag_compression, io/ros_messages,
// io/transform_buffer): the header, index, connection, chunk info and chunk records, every
// compression, and the messages of the topics it reads.
#include <cmath>

#include "fuzz/support/fuzz_support.h"
#include "laserslam/io/bag_reader.h"
#include "laserslam/io/carmen_reader.h"
#include "support/bag_writer.h"

namespace laserslam::fuzz {
namespace {

RosLaserScan ros_scan(const LaserScan& scan, double t) {
  RosLaserScan message;
  message.header.stamp_s = t;
  message.header.frame_id = "laser";
  message.angle_min = static_cast<float>(scan.angle_min_rad);
  message.angle_increment = static_cast<float>(scan.angle_increment_rad);
  message.angle_max =
      static_cast<float>(scan.angle_min_rad + scan.angle_increment_rad * (scan.size() - 1.0));
  message.range_max = static_cast<float>(scan.range_max_m);
  message.ranges = scan.ranges_m;
  message.intensities = scan.intensities;
  return message;
}

RosOdometry ros_odometry(const Pose2& pose, double t) {
  RosOdometry message;
  message.header.stamp_s = t;
  message.header.frame_id = "odom";
  message.child_frame_id = "base_link";
  message.position = {pose.x(), pose.y(), 0.0};
  message.orientation = Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ());
  return message;
}

// A bag as rosbag records one: static tf, odometry and IMU beside the scans, two chunks.
void write_bag(const std::filesystem::path& path, const std::string& compression,
               const std::vector<LaserScan>& scans) {
  testing::BagWriter bag(path, compression);
  const auto tf_static = bag.add_connection("/tf_static", "tf2_msgs/TFMessage", "", true);
  const auto tf = bag.add_connection("/tf", "tf2_msgs/TFMessage");
  const auto scan_topic = bag.add_connection("/scan", "sensor_msgs/LaserScan");
  const auto odom = bag.add_connection("/odom", "nav_msgs/Odometry");
  const auto imu = bag.add_connection("/imu", "sensor_msgs/Imu");
  RosTransform mount;
  mount.header.frame_id = "base_link";
  mount.child_frame_id = "laser";
  mount.translation = {0.1, 0.0, 0.2};
  const double t0 = scans.empty() ? 1.0 : scans.front().timestamp_s;
  bag.write(tf_static, t0, testing::encode_tf_message({mount}));
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const double t = scans[i].timestamp_s;
    const Pose2 pose = scans[i].odometry_pose.value_or(Pose2());
    bag.write(odom, t - 0.005, testing::encode_odometry(ros_odometry(pose, t - 0.005)));
    RosTransform odom_tf;
    odom_tf.header.stamp_s = t;
    odom_tf.header.frame_id = "odom";
    odom_tf.child_frame_id = "base_link";
    bag.write(tf, t, testing::encode_tf_message({odom_tf}));
    bag.write(scan_topic, t, testing::encode_laser_scan(ros_scan(scans[i], t)));
    RosImu imu_message;
    imu_message.header.stamp_s = t;
    imu_message.linear_acceleration = {0.0, 0.0, 9.81};
    bag.write(imu, t, testing::encode_imu(imu_message));
    if (i + 1 == scans.size() / 2) bag.flush_chunk();
  }
  bag.close();
}

std::vector<LaserScan> first_scans(const std::filesystem::path& log, std::size_t count) {
  std::vector<LaserScan> scans;
  CarmenReader reader(log.string());
  while (scans.size() < count) {
    const auto measurement = reader.next();
    if (!measurement) break;
    if (const auto* scan = std::get_if<LaserScan>(&*measurement)) scans.push_back(*scan);
  }
  return scans;
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  LaserScan scan;
  scan.timestamp_s = 100.0;
  scan.angle_min_rad = -1.5;
  scan.angle_increment_rad = 0.5;
  scan.range_max_m = 30.0;
  scan.ranges_m = {1.0F, 2.0F, 0.0F, 3.0F, 4.0F, 5.0F, 6.0F};
  scan.odometry_pose = Pose2(1.0, 2.0, 0.3);
  std::vector<LaserScan> synthetic = {scan, scan, scan};
  synthetic[1].timestamp_s = 100.1;
  synthetic[2].timestamp_s = 100.2;
  for (const char* compression : {"none", "bz2", "lz4"}) {
    write_bag(seeds.path(std::string("synthetic_") + compression + ".bag"), compression, synthetic);
  }
  // A few scans of real logs (the datasets' own bags are megabytes: too long to mutate well).
  for (const char* log : {"intel/intel.raw.clf.gz", "csail/mit-csail.clf.gz"}) {
    const auto path = seeds.dataset(log);
    if (!path) continue;
    const std::string name = path->filename().string();
    write_bag(seeds.path(name.substr(0, name.find('.')) + "_lz4.bag"), "lz4",
              first_scans(*path, 4));
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto path =
      fuzz::write_input("input.bag", {reinterpret_cast<const char*>(data), size}).string();
  fuzz::parse_or_reject([&] {
    BagReader reader(path);
    (void)reader.topics();
    while (reader.next()) {
    }
  });
  return 0;
}
