#include "laserslam/io/bag_measurements.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

Pose2 planar(const Eigen::Isometry3d& transform) {
  const Eigen::Matrix3d& r = transform.linear();
  return {transform.translation().x(), transform.translation().y(), std::atan2(r(1, 0), r(0, 0))};
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// sensor_msgs/NavSatStatus → NMEA GGA fix quality (GpsFix).
int fix_quality_of(int status) {
  switch (status) {
    case 0:
      return 1;  // STATUS_FIX: unaugmented
    case 1:
    case 2:
      return 2;  // STATUS_SBAS_FIX, STATUS_GBAS_FIX: differential
    default:
      return 0;  // STATUS_NO_FIX
  }
}

}  // namespace

void BagReaderOptions::validate() const {
  require(!odom_frame.empty(), "odom_frame", "must not be empty");
  require(!base_frame.empty(), "base_frame", "must not be empty");
  require_positive(max_odometry_gap_s, "max_odometry_gap_s");
}

std::string BagTopicChoice::role(const std::string& topic, const std::string& type) const {
  const RosMessageKind kind = ros_message_kind(type);
  if (kind == RosMessageKind::kTf) return "tf";
  if (topic == scan_topic && kind == RosMessageKind::kLaserScan) return "scan";
  if (topic == odom_topic && kind == RosMessageKind::kOdometry) return "odometry";
  if (topic == imu_topic && kind == RosMessageKind::kImu) return "imu";
  if (topic == gps_topic && kind == RosMessageKind::kNavSatFix) return "gps";
  return "";
}

BagTopicChoice choose_bag_topics(const std::string& path,
                                 const std::vector<BagTopicSummary>& topics,
                                 const BagTopics& wanted) {
  auto choose = [&](const std::string& topic_wanted, RosMessageKind kind, const char* type,
                    const char* option) {
    std::vector<std::string> candidates;  // topics of the type that hold messages
    const BagTopicSummary* named = nullptr;
    for (const auto& topic : topics) {
      if (ros_message_kind(topic.type) == kind && topic.messages > 0)
        candidates.push_back(topic.topic);
      if (topic.topic == topic_wanted) named = &topic;
    }
    if (!topic_wanted.empty()) {
      if (named == nullptr) {
        throw InputError(path, 0, option,
                         "no topic " + topic_wanted + " in the bag (" + type +
                             " topics: " + (candidates.empty() ? "none" : join(candidates)) + ")");
      }
      if (ros_message_kind(named->type) != kind) {
        throw InputError(path, 0, option,
                         "topic " + topic_wanted + " is " + named->type + ", not " + type);
      }
      return topic_wanted;
    }
    if (candidates.size() > 1) {
      throw InputError(path, 0, option,
                       "the bag has " + std::to_string(candidates.size()) + " " + type +
                           " topics (" + join(candidates) + "); choose one with --" +
                           std::string(option).replace(std::string(option).find('_'), 1, "-"));
    }
    return candidates.empty() ? std::string() : candidates.front();
  };
  BagTopicChoice choice;
  choice.scan_topic =
      choose(wanted.scan_topic, RosMessageKind::kLaserScan, "sensor_msgs/LaserScan", "scan_topic");
  choice.odom_topic =
      choose(wanted.odom_topic, RosMessageKind::kOdometry, "nav_msgs/Odometry", "odom_topic");
  choice.imu_topic = choose(wanted.imu_topic, RosMessageKind::kImu, "sensor_msgs/Imu", "imu_topic");
  choice.gps_topic =
      choose(wanted.gps_topic, RosMessageKind::kNavSatFix, "sensor_msgs/NavSatFix", "gps_topic");
  return choice;
}

BagMeasurementAssembler::BagMeasurementAssembler(BagReaderOptions options, BagRangeOverride ranges)
    : options_(std::move(options)), ranges_(ranges) {
  options_.validate();
  base_frame_ = options_.base_frame;
}

void BagMeasurementAssembler::set_odometry_source(const std::string& odom_topic, bool has_tf) {
  odometry_from_tf_ = odom_topic.empty() && has_tf;
  statistics_.odometry_source = !odom_topic.empty() ? odom_topic
                                : has_tf ? "tf " + options_.odom_frame + " -> " + base_frame_
                                         : "none";
}

std::optional<Measurement> BagMeasurementAssembler::pop() {
  // Scans whose stamp the stream has passed by more than the gap get what odometry there is.
  resolve_scans(latest_stamp_s_ - options_.max_odometry_gap_s, false);
  if (out_.empty() || out_.front().waiting) return std::nullopt;
  Measurement measurement = std::move(out_.front().measurement);
  out_.pop_front();
  return measurement;
}

void BagMeasurementAssembler::finish() { resolve_scans(latest_stamp_s_, true); }

void BagMeasurementAssembler::add_scan(RosLaserScan message, const std::string& topic,
                                       double record_s) {
  LaserScan scan;
  scan.timestamp_s = message.header.stamp_s > 0.0 ? message.header.stamp_s : record_s;
  scan.sensor = topic;
  scan.angle_min_rad = message.angle_min;
  scan.angle_increment_rad = message.angle_increment;
  scan.range_min_m = std::max<double>(message.range_min, ranges_.range_min_m);
  scan.range_max_m = ranges_.range_max_m > 0.0 ? ranges_.range_max_m : message.range_max;
  scan.ranges_m = std::move(message.ranges);
  scan.intensities = std::move(message.intensities);
  // Its frame waits beside it (laser_frames_) until complete_scan looks the mounting up.
  laser_frames_.push_back(message.header.frame_id);
  latest_stamp_s_ = std::max(latest_stamp_s_, scan.timestamp_s);
  out_.push_back({std::move(scan), true});
}

void BagMeasurementAssembler::add_odometry(const RosOdometry& message, double record_s) {
  if (!message.child_frame_id.empty()) base_frame_ = message.child_frame_id;
  Odometry odometry;
  odometry.timestamp_s = message.header.stamp_s > 0.0 ? message.header.stamp_s : record_s;
  odometry.pose = Pose2(message.position.x(), message.position.y(), yaw_of(message.orientation));
  odometry.translational_velocity_mps = message.linear_velocity.x();
  odometry.rotational_velocity_radps = message.angular_velocity.z();
  add_odometry_reading(odometry);
}

void BagMeasurementAssembler::add_transforms(const std::vector<RosTransform>& transforms,
                                             double record_s) {
  for (const RosTransform& t : transforms) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.translate(t.translation);
    transform.rotate(t.rotation.normalized());
    if (odometry_from_tf_ && t.header.frame_id == options_.odom_frame &&
        t.child_frame_id == base_frame_) {
      Odometry odometry;
      odometry.timestamp_s = t.header.stamp_s > 0.0 ? t.header.stamp_s : record_s;
      odometry.pose = planar(transform);
      add_odometry_reading(odometry);
    } else {
      transforms_.set(t.header.frame_id, t.child_frame_id, transform);
    }
  }
}

void BagMeasurementAssembler::add_imu(const RosImu& message, double record_s) {
  ImuSample imu;
  imu.timestamp_s = message.header.stamp_s > 0.0 ? message.header.stamp_s : record_s;
  imu.angular_velocity_radps = message.angular_velocity;
  imu.linear_acceleration_mps2 = message.linear_acceleration;
  // REP 145: orientation_covariance[0] = -1 marks an IMU that gives no orientation.
  if (message.orientation_covariance[0] != -1.0 && message.orientation.norm() > 1e-9) {
    imu.orientation = message.orientation.normalized();
  }
  latest_stamp_s_ = std::max(latest_stamp_s_, imu.timestamp_s);
  out_.push_back({imu, false});
}

void BagMeasurementAssembler::add_gps(const RosNavSatFix& message, double record_s) {
  GpsFix fix;
  fix.timestamp_s = message.header.stamp_s > 0.0 ? message.header.stamp_s : record_s;
  fix.latitude_deg = message.latitude_deg;
  fix.longitude_deg = message.longitude_deg;
  fix.altitude_m = message.altitude_m;
  fix.fix_quality = fix_quality_of(message.status);
  latest_stamp_s_ = std::max(latest_stamp_s_, fix.timestamp_s);
  out_.push_back({fix, false});
}

void BagMeasurementAssembler::add_odometry_reading(const Odometry& odometry) {
  odometry_.push_back(odometry);
  latest_stamp_s_ = std::max(latest_stamp_s_, odometry.timestamp_s);
  out_.push_back({odometry, false});
  resolve_scans(odometry.timestamp_s, false);
  // Keep what a waiting scan (or the next one) may still need.
  double keep_from = latest_stamp_s_ - 2.0 * options_.max_odometry_gap_s;
  for (const Item& item : out_) {
    if (item.waiting)
      keep_from = std::min(keep_from, timestamp_of(item.measurement) - options_.max_odometry_gap_s);
  }
  while (odometry_.size() > 2 && odometry_[1].timestamp_s < keep_from) odometry_.pop_front();
}

void BagMeasurementAssembler::resolve_scans(double up_to_s, bool final) {
  std::size_t frame = 0;
  for (Item& item : out_) {
    if (!item.waiting) continue;
    auto& scan = std::get<LaserScan>(item.measurement);
    if (final || scan.timestamp_s <= up_to_s) {
      complete_scan(scan, laser_frames_[frame]);
      item.waiting = false;
      laser_frames_.erase(laser_frames_.begin() + static_cast<std::ptrdiff_t>(frame));
      continue;
    }
    ++frame;
  }
}

void BagMeasurementAssembler::complete_scan(LaserScan& scan, const std::string& frame) {
  if (frame.empty()) {
    scan.laser_offset = Pose2();
  } else if (const auto base_from_laser = transforms_.lookup(base_frame_, frame)) {
    scan.laser_offset = planar(*base_from_laser);
  } else {
    ++statistics_.scans_without_laser_offset;
  }
  // The odometry readings around the stamp: interpolate, else the nearest within the gap.
  const double t = scan.timestamp_s;
  const auto after =
      std::lower_bound(odometry_.begin(), odometry_.end(), t,
                       [](const Odometry& o, double stamp) { return o.timestamp_s < stamp; });
  std::optional<Pose2> pose;
  const double gap = options_.max_odometry_gap_s;
  const bool exact = after != odometry_.end() && after->timestamp_s == t;
  if (!exact && after != odometry_.end() && after != odometry_.begin() &&
      after->timestamp_s - (after - 1)->timestamp_s <= 2.0 * gap &&
      t - (after - 1)->timestamp_s <= gap && after->timestamp_s - t <= gap) {
    const auto before = after - 1;
    pose = interpolate(before->pose, after->pose,
                       (t - before->timestamp_s) / (after->timestamp_s - before->timestamp_s));
  } else if (!exact && after != odometry_.begin() && t - (after - 1)->timestamp_s <= gap) {
    pose = (after - 1)->pose;
  } else if (after != odometry_.end() && after->timestamp_s - t <= gap) {
    pose = after->pose;  // the exact reading, or the nearest one after the scan
  }
  if (!pose) {
    ++statistics_.scans_without_odometry;
    return;
  }
  scan.odometry_pose = *pose;
  scan.laser_pose = *pose * scan.laser_offset;
}

}  // namespace laserslam
