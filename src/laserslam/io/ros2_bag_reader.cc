#include "laserslam/io/ros2_bag_reader.h"

#include <algorithm>

#include "laserslam/common/error.h"
#include "laserslam/io/cdr_message.h"
#include "laserslam/io/ros2_definitions.h"
#include "laserslam/io/ros2_messages.h"

namespace laserslam {

Ros2BagReader::Ros2BagReader(const std::filesystem::path& path, BagReaderOptions options,
                             const BagTopics& topics, BagRangeOverride ranges)
    : Ros2BagReader(open_ros2_storage(path), std::move(options), topics, ranges) {}

Ros2BagReader::Ros2BagReader(std::unique_ptr<Ros2Storage> storage, BagReaderOptions options,
                             const BagTopics& topics, BagRangeOverride ranges)
    : storage_(std::move(storage)), wanted_(topics), assembler_(std::move(options), ranges) {
  choice_ = choose_bag_topics(storage_->path(), this->topics(), wanted_);
  bool has_tf = false;
  for (const auto& topic : storage_->topics())
    has_tf = has_tf || choice_.role(topic.name, topic.type) == "tf";
  assembler_.set_odometry_source(choice_.odom_topic, has_tf);
}

Ros2BagReader::~Ros2BagReader() = default;

std::vector<BagTopicSummary> Ros2BagReader::topics() const {
  std::vector<BagTopicSummary> summaries;
  for (const auto& topic : storage_->topics()) {
    BagTopicSummary summary;
    summary.topic = topic.name;
    summary.type = topic.type;
    summary.messages = topic.messages.value_or(0);
    summary.role = choice_.role(topic.name, topic.type);
    summaries.push_back(std::move(summary));
  }
  std::sort(summaries.begin(), summaries.end(),
            [](const auto& a, const auto& b) { return a.topic < b.topic; });
  return summaries;
}

const BagStatistics& Ros2BagReader::statistics() const {
  statistics_ = assembler_.statistics();
  statistics_.warnings = storage_->warnings();
  return statistics_;
}

Ros2BagReader::TopicReading& Ros2BagReader::reading(std::size_t topic) {
  while (readings_.size() <= topic) {
    const Ros2Topic& t = storage_->topics()[readings_.size()];
    readings_.push_back({choice_.role(t.name, t.type), nullptr});
  }
  return readings_[topic];
}

void Ros2BagReader::compile_schema(const Ros2Topic& topic, TopicReading& reading) const {
  if (topic.serialization != "cdr") {
    throw InputError(storage_->path(), 0, "topic " + topic.name,
                     "messages are " + topic.serialization + ", not CDR");
  }
  std::string text = topic.schema_encoding == "ros2msg" ? topic.schema : std::string();
  if (text.empty()) text = ros2_definition(topic.type);
  if (text.empty()) {
    throw InputError(storage_->path(), 0, "topic " + topic.name,
                     "the bag carries no definition of " + topic.type);
  }
  try {
    reading.schema = std::make_unique<MsgSchema>(topic.type, text);
  } catch (const SchemaError& error) {
    throw InputError(storage_->path(), 0, "topic " + topic.name,
                     std::string("its schema does not parse: ") + error.what());
  }
}

void Ros2BagReader::handle(const Ros2Message& message) {
  TopicReading& topic_reading = reading(message.topic);
  if (topic_reading.role.empty()) {
    ++assembler_.statistics().skipped_messages;
    return;
  }
  const Ros2Topic& topic = storage_->topics()[message.topic];
  if (!topic_reading.schema) compile_schema(topic, topic_reading);
  ++assembler_.statistics().decoded[topic.name];
  const double record_s = 1e-9 * static_cast<double>(message.log_time_ns);
  try {
    const MsgValue value = decode_cdr(*topic_reading.schema, message.data);
    const std::string& role = topic_reading.role;
    if (role == "scan") {
      assembler_.add_scan(laser_scan_from(value), topic.name, record_s);
    } else if (role == "odometry") {
      assembler_.add_odometry(odometry_from(value), record_s);
    } else if (role == "tf") {
      assembler_.add_transforms(tf_message_from(value), record_s);
    } else if (role == "imu") {
      assembler_.add_imu(imu_from(value), record_s);
    } else if (role == "gps") {
      assembler_.add_gps(nav_sat_fix_from(value), record_s);
    }
  } catch (const CdrError& error) {
    throw InputError(storage_->path(), 0,
                     "topic " + topic.name + " message " + std::to_string(messages_read_) +
                         " (log time " + std::to_string(message.log_time_ns) + " ns)",
                     error.what());
  }
}

std::optional<Measurement> Ros2BagReader::next() {
  while (true) {
    if (auto measurement = assembler_.pop()) return measurement;
    const auto message = storage_->next();
    if (!message) {
      if (assembler_.empty()) return std::nullopt;
      assembler_.finish();
      continue;
    }
    ++messages_read_;
    handle(*message);
  }
}

}  // namespace laserslam
