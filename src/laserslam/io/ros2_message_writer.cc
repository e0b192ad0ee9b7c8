#include "laserslam/io/ros2_message_writer.h"

#include <cmath>

#include "laserslam/io/cdr_writer.h"

namespace laserslam {
namespace {

void put_time(CdrWriter& w, double stamp_s) {
  const std::uint64_t ns = stamp_ns(stamp_s);
  w.put(static_cast<std::int32_t>(ns / 1000000000ULL));
  w.put(static_cast<std::uint32_t>(ns % 1000000000ULL));
}

void put_header(CdrWriter& w, double stamp_s, const std::string& frame_id) {
  put_time(w, stamp_s);
  w.string(frame_id);
}

void put_vector3(CdrWriter& w, const Eigen::Vector3d& v) {
  w.put(v.x());
  w.put(v.y());
  w.put(v.z());
}

void put_quaternion(CdrWriter& w, const Eigen::Quaterniond& q) {
  w.put(q.x());
  w.put(q.y());
  w.put(q.z());
  w.put(q.w());
}

void put_pose(CdrWriter& w, const Pose2& pose) {
  put_vector3(w, {pose.x(), pose.y(), 0.0});
  put_quaternion(w, Eigen::Quaterniond(Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ())));
}

void put_zeros(CdrWriter& w, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) w.put(0.0);
}

}  // namespace

Eigen::Isometry3d isometry_of(const Pose2& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translate(Eigen::Vector3d(pose.x(), pose.y(), 0.0));
  transform.rotate(Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ()));
  return transform;
}

std::uint64_t stamp_ns(double stamp_s) {
  return stamp_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(stamp_s * 1e9));
}

std::string encode_laser_scan(const LaserScan& scan, const std::string& frame_id) {
  CdrWriter w;
  put_header(w, scan.timestamp_s, frame_id);
  const double count = static_cast<double>(scan.size());
  w.put(static_cast<float>(scan.angle_min_rad));
  w.put(static_cast<float>(scan.angle_min_rad + (count - 1.0) * scan.angle_increment_rad));
  w.put(static_cast<float>(scan.angle_increment_rad));
  w.put(0.0F);  // time_increment: unknown
  w.put(0.0F);  // scan_time: unknown
  w.put(static_cast<float>(scan.range_min_m));
  w.put(static_cast<float>(scan.range_max_m));
  w.count(scan.ranges_m.size());
  for (const float range : scan.ranges_m) w.put(range);
  w.count(scan.intensities.size());
  for (const float intensity : scan.intensities) w.put(intensity);
  return w.take();
}

std::string encode_odometry(const Odometry& odometry, const std::string& frame_id,
                            const std::string& child_frame_id) {
  CdrWriter w;
  put_header(w, odometry.timestamp_s, frame_id);
  w.string(child_frame_id);
  put_pose(w, odometry.pose);
  put_zeros(w, 36);  // pose covariance: unknown
  put_vector3(w, {odometry.translational_velocity_mps, 0.0, 0.0});
  put_vector3(w, {0.0, 0.0, odometry.rotational_velocity_radps});
  put_zeros(w, 36);
  return w.take();
}

std::string encode_tf_message(const std::vector<FrameTransform>& transforms) {
  CdrWriter w;
  w.count(transforms.size());
  for (const FrameTransform& t : transforms) {
    put_header(w, t.stamp_s, t.parent);
    w.string(t.child);
    put_vector3(w, t.parent_from_child.translation());
    put_quaternion(w, Eigen::Quaterniond(t.parent_from_child.linear()));
  }
  return w.take();
}

std::string encode_imu(const ImuSample& imu, const std::string& frame_id) {
  CdrWriter w;
  put_header(w, imu.timestamp_s, frame_id);
  put_quaternion(w, imu.orientation.value_or(Eigen::Quaterniond::Identity()));
  // REP 145: orientation_covariance[0] = -1 when the IMU gives no orientation.
  w.put(imu.orientation ? 0.0 : -1.0);
  put_zeros(w, 8);
  put_vector3(w, imu.angular_velocity_radps);
  put_zeros(w, 9);
  put_vector3(w, imu.linear_acceleration_mps2);
  put_zeros(w, 9);
  return w.take();
}

std::string encode_nav_sat_fix(const GpsFix& fix, const std::string& frame_id) {
  CdrWriter w;
  put_header(w, fix.timestamp_s, frame_id);
  // NavSatStatus from the NMEA fix quality: 0 no fix, 2 DGPS → SBAS, 4/5 RTK → GBAS.
  const std::int8_t status = fix.fix_quality == 0   ? -1
                             : fix.fix_quality == 2 ? 1
                             : fix.fix_quality >= 4 ? 2
                                                    : 0;
  w.put(status);
  w.put(static_cast<std::uint16_t>(1));  // SERVICE_GPS
  w.put(fix.latitude_deg);
  w.put(fix.longitude_deg);
  w.put(fix.altitude_m);
  put_zeros(w, 9);
  w.put(static_cast<std::uint8_t>(0));  // COVARIANCE_TYPE_UNKNOWN
  return w.take();
}

std::string encode_occupancy_grid(const OccupancyGridMessage& grid) {
  CdrWriter w;
  put_header(w, grid.stamp_s, grid.frame_id);
  put_time(w, grid.stamp_s);  // info.map_load_time
  w.put(grid.resolution_m);
  w.put(grid.width);
  w.put(grid.height);
  put_pose(w, grid.origin);
  w.count(grid.data.size());
  w.raw(std::string_view(reinterpret_cast<const char*>(grid.data.data()), grid.data.size()));
  return w.take();
}

std::string encode_path(double stamp_s, const std::string& frame_id, const Trajectory& poses) {
  CdrWriter w;
  put_header(w, stamp_s, frame_id);
  w.count(poses.size());
  for (const StampedPose2& pose : poses) {
    put_header(w, pose.timestamp_s, frame_id);
    put_pose(w, pose.pose);
  }
  return w.take();
}

}  // namespace laserslam
