#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "laserslam/io/bag_measurements.h"
#include "laserslam/io/ros2_storage.h"
#include "laserslam/io/ros_msg_schema.h"

namespace laserslam {

// Streams a ROS 2 bag (MCAP, .db3 or a rosbag2 folder) as measurements, like BagReader does a
// ROS 1 bag: each message of a chosen topic is decoded by the definition the bag carries (the
// known ROS 2 definition when it carries none), then assembled (BagMeasurementAssembler).
// Messages of other topics are counted and skipped. Throws InputError naming the file, topic and
// field when a definition does not parse or a message does not match it.
class Ros2BagReader : public BagSource {
 public:
  explicit Ros2BagReader(const std::filesystem::path& path, BagReaderOptions options = {},
                         const BagTopics& topics = {}, BagRangeOverride ranges = {});
  // Over an opened storage (tests, fuzzing).
  Ros2BagReader(std::unique_ptr<Ros2Storage> storage, BagReaderOptions options,
                const BagTopics& topics, BagRangeOverride ranges);
  ~Ros2BagReader() override;

  std::optional<Measurement> next() override;
  double fraction_consumed() const override { return storage_->fraction_consumed(); }
  std::string name() const override { return storage_->path(); }

  std::vector<BagTopicSummary> topics() const override;
  const BagStatistics& statistics() const override;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const override {
    return storage_->time_range_ns();
  }

 private:
  struct TopicReading {
    std::string role;
    std::unique_ptr<MsgSchema> schema;  // compiled at the topic's first message
  };

  TopicReading& reading(std::size_t topic);
  void handle(const Ros2Message& message);
  void compile_schema(const Ros2Topic& topic, TopicReading& reading) const;

  std::unique_ptr<Ros2Storage> storage_;
  BagTopics wanted_;
  BagTopicChoice choice_;
  std::vector<TopicReading> readings_;  // by topic index
  std::uint64_t messages_read_ = 0;
  BagMeasurementAssembler assembler_;
  mutable BagStatistics statistics_;  // the assembler's, with the storage's warnings
};

}  // namespace laserslam
