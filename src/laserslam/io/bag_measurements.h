#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/io/ros_messages.h"
#include "laserslam/io/transform_buffer.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct BagReaderOptions {
  // Frames of the odometry transform in tf, used when the bag has no nav_msgs/Odometry topic.
  std::string odom_frame = "odom";
  // The robot base: the laser's mounting (LaserScan::laser_offset) is base -> the scan's
  // frame_id, looked up in tf/tf_static. Odometry messages' child_frame_id takes precedence.
  std::string base_frame = "base_link";
  // A scan takes the odometry pose interpolated at its stamp between the readings around it;
  // with no reading within this many seconds, it carries no odometry pose.
  double max_odometry_gap_s = 0.5;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("odom_frame", odom_frame);
    v("base_frame", base_frame);
    v("max_odometry_gap_s", max_odometry_gap_s);
  }
  void validate() const;
};

// Which topics to read. Empty: the one topic of the type (sensor_msgs/LaserScan,
// nav_msgs/Odometry, sensor_msgs/Imu, sensor_msgs/NavSatFix); with several, an error lists them.
struct BagTopics {
  std::string scan_topic;
  std::string odom_topic;
  std::string imu_topic;
  std::string gps_topic;
};

// Scan range limits that replace the messages' own (LogSourceOptions::carmen's, shared).
struct BagRangeOverride {
  double range_max_m = 0.0;  // > 0: replaces range_max
  double range_min_m = 0.0;  // > message's range_min: replaces it
};

struct BagTopicSummary {
  std::string topic;
  std::string type;
  std::size_t messages = 0;  // from the index
  std::string role;          // "scan", "odometry", "imu", "gps", "tf" or "" (not read)
};

struct BagStatistics {
  std::map<std::string, std::size_t> decoded;  // messages decoded, by topic
  std::string odometry_source;                 // "/odom", "tf odom -> base_link" or "none"
  std::size_t scans_without_odometry = 0;
  std::size_t scans_without_laser_offset = 0;  // laser frame not connected to the base in tf
  std::size_t skipped_messages = 0;            // of topics not read (other types, not chosen)
  std::vector<std::string> warnings;           // e.g. a bag cut off while recording
};

// What a bag reader (ROS 1 or ROS 2) tells `info` besides the measurements.
class BagSource : public MeasurementSource {
 public:
  virtual std::vector<BagTopicSummary> topics() const = 0;
  virtual const BagStatistics& statistics() const = 0;
  // First and last record time in ns, when the bag's index says.
  virtual std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const = 0;
};

// The roles of a bag's topics: for each kind the chosen topic (the one given, else the only topic
// of that type holding messages). Throws InputError naming `path` and listing the candidates when
// the given topic is missing or of another type, or when several fit and none was given.
struct BagTopicChoice {
  std::string scan_topic, odom_topic, imu_topic, gps_topic;
  // The role of a topic of `type` ("scan", ..., "tf", or "" when it is not read).
  std::string role(const std::string& topic, const std::string& type) const;
};
BagTopicChoice choose_bag_topics(const std::string& path,
                                 const std::vector<BagTopicSummary>& topics,
                                 const BagTopics& wanted);

// Turns a bag's decoded messages into measurements, whatever the bag's format: scans wait for the
// odometry after their stamp (odometry_pose interpolated; laser_pose = odometry_pose ⊕
// laser_offset, as a raw CARMEN log's FLASER pose), the laser's mounting comes from tf/tf_static
// (TransformBuffer), odometry from nav_msgs/Odometry or else tf odom -> base. Stamps are the
// headers' (`record_s`, the bag's record time, when a stamp is 0).
class BagMeasurementAssembler {
 public:
  BagMeasurementAssembler(BagReaderOptions options, BagRangeOverride ranges);
  // Odometry from tf odom -> base (when the bag has no odometry topic), and where it comes from
  // (BagStatistics::odometry_source).
  void set_odometry_source(const std::string& odom_topic, bool has_tf);

  void add_scan(RosLaserScan message, const std::string& topic, double record_s);
  void add_odometry(const RosOdometry& message, double record_s);
  void add_transforms(const std::vector<RosTransform>& transforms, double record_s);
  void add_imu(const RosImu& message, double record_s);
  void add_gps(const RosNavSatFix& message, double record_s);

  // The next measurement that is complete, in the order the messages came.
  std::optional<Measurement> pop();
  // At the end of the bag: scans still waiting take what odometry there is.
  void finish();
  bool empty() const { return out_.empty(); }
  BagStatistics& statistics() { return statistics_; }
  const BagStatistics& statistics() const { return statistics_; }

 private:
  struct Item {
    Measurement measurement;
    bool waiting = false;  // a scan waiting for the odometry after its stamp
  };

  void add_odometry_reading(const Odometry& odometry);
  void resolve_scans(double up_to_s, bool final);
  void complete_scan(LaserScan& scan, const std::string& frame);

  BagReaderOptions options_;
  BagRangeOverride ranges_;
  bool odometry_from_tf_ = false;
  std::deque<Item> out_;
  std::deque<std::string> laser_frames_;  // frame_id of each waiting scan, in order
  std::deque<Odometry> odometry_;         // recent odometry, for scans' odometry poses
  TransformBuffer transforms_;
  std::string base_frame_;
  double latest_stamp_s_ = 0.0;
  BagStatistics statistics_;
};

}  // namespace laserslam
