#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "laserslam/io/bag_file.h"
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
// nav_msgs/Odometry, sensor_msgs/Imu); with several, an error lists them.
struct BagTopics {
  std::string scan_topic;
  std::string odom_topic;
  std::string imu_topic;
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
  std::string role;          // "scan", "odometry", "imu", "tf" or "" (not read)
};

struct BagStatistics {
  std::map<std::string, std::size_t> decoded;  // messages decoded, by topic
  std::string odometry_source;                 // "/odom", "tf odom -> base_link" or "none"
  std::size_t scans_without_odometry = 0;
  std::size_t scans_without_laser_offset = 0;  // laser frame not connected to the base in tf
};

// Streams a ROS 1 bag (format 2.0) as measurements: sensor_msgs/LaserScan → LaserScan (sensor =
// topic; odometry_pose interpolated from the odometry at its stamp; laser_pose = odometry_pose ⊕
// laser_offset, as a raw CARMEN log's FLASER pose), nav_msgs/Odometry (or tf odom → base) →
// Odometry, sensor_msgs/Imu → ImuSample. Stamps are the messages' header stamps (the record time
// when a stamp is 0). Chunks are read one at a time in time order, their messages merged by
// record time, so a bag is never loaded whole. Throws InputError naming the file and record.
class BagReader : public MeasurementSource {
 public:
  explicit BagReader(std::string path, BagReaderOptions options = {}, const BagTopics& topics = {},
                     BagRangeOverride ranges = {});
  ~BagReader() override;

  std::optional<Measurement> next() override;
  double fraction_consumed() const override;
  std::string name() const override { return bag_.path(); }

  std::vector<BagTopicSummary> topics() const;
  const BagStatistics& statistics() const { return statistics_; }
  std::uint64_t chunks_read() const { return chunks_loaded_; }

 private:
  struct Pending;
  struct PendingOrder {
    bool operator()(const Pending& a, const Pending& b) const;
  };
  struct Item {
    Measurement measurement;
    bool waiting = false;  // a scan waiting for the odometry after its stamp
  };

  void select_topics(const BagTopics& topics);
  std::optional<Pending> next_record();
  void load_chunk();
  void handle(const Pending& record);
  void add_odometry(const Odometry& odometry);
  void resolve_scans(double up_to_s, bool final);
  void complete_scan(LaserScan& scan, const std::string& frame);
  [[noreturn]] void decode_failed(const Pending& record, const std::string& message) const;

  BagFile bag_;
  BagReaderOptions options_;
  BagRangeOverride ranges_;
  std::map<std::uint32_t, std::string> roles_;  // connection id → role
  std::string scan_topic_, odom_topic_, imu_topic_;
  std::vector<std::size_t> chunk_order_;  // chunk indices by start time
  std::size_t chunks_loaded_ = 0;
  std::size_t connections_seen_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, PendingOrder> pending_;
  std::deque<Item> out_;
  std::deque<std::string> laser_frames_;  // frame_id of each waiting scan, in order
  std::deque<Odometry> odometry_;         // recent odometry, for scans' odometry poses
  TransformBuffer transforms_;
  std::string base_frame_;
  double latest_stamp_s_ = 0.0;
  BagStatistics statistics_;
};

}  // namespace laserslam
