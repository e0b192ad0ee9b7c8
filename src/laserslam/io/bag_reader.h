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
#include "laserslam/io/bag_measurements.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Streams a ROS 1 bag (format 2.0) as measurements (BagMeasurementAssembler):
// sensor_msgs/LaserScan → LaserScan (sensor = topic), nav_msgs/Odometry (or tf odom → base) →
// Odometry, sensor_msgs/Imu → ImuSample, sensor_msgs/NavSatFix → GpsFix. Chunks are read one at a
// time in time order, their messages merged by record time, so a bag is never loaded whole.
// Throws InputError naming the file and record.
class BagReader : public BagSource {
 public:
  explicit BagReader(std::string path, BagReaderOptions options = {}, const BagTopics& topics = {},
                     BagRangeOverride ranges = {});
  ~BagReader() override;

  std::optional<Measurement> next() override;
  double fraction_consumed() const override;
  std::string name() const override { return bag_.path(); }

  std::vector<BagTopicSummary> topics() const override;
  const BagStatistics& statistics() const override { return assembler_.statistics(); }
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const override;
  std::uint64_t chunks_read() const { return chunks_loaded_; }

 private:
  struct Pending;
  struct PendingOrder {
    bool operator()(const Pending& a, const Pending& b) const;
  };
  void select_topics(const BagTopics& topics);
  std::optional<Pending> next_record();
  void load_chunk();
  void handle(const Pending& record);
  [[noreturn]] void decode_failed(const Pending& record, const std::string& message) const;

  BagFile bag_;
  std::map<std::uint32_t, std::string> roles_;  // connection id → role
  BagTopics wanted_;
  BagTopicChoice choice_;
  std::vector<std::size_t> chunk_order_;  // chunk indices by start time
  std::size_t chunks_loaded_ = 0;
  std::size_t connections_seen_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, PendingOrder> pending_;
  BagMeasurementAssembler assembler_;
};

}  // namespace laserslam
