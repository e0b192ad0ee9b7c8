#include "laserslam/io/bag_reader.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/ros_messages.h"

namespace laserslam {

struct BagReader::Pending {
  std::uint64_t time_ns = 0;
  std::size_t chunk = 0;     // load order of its chunk
  std::size_t sequence = 0;  // order within the chunk
  std::uint64_t chunk_position = 0;
  BagMessageRecord record;
  std::shared_ptr<const std::vector<char>> buffer;  // keeps record.data alive
};

bool BagReader::PendingOrder::operator()(const Pending& a, const Pending& b) const {
  // priority_queue keeps the greatest on top: "a after b" puts the earliest first.
  if (a.time_ns != b.time_ns) return a.time_ns > b.time_ns;
  if (a.chunk != b.chunk) return a.chunk > b.chunk;
  return a.sequence > b.sequence;
}

BagReader::BagReader(std::string path, BagReaderOptions options, const BagTopics& topics,
                     BagRangeOverride ranges)
    : bag_(std::move(path)), wanted_(topics), assembler_(std::move(options), ranges) {
  select_topics(topics);
  connections_seen_ = bag_.connections().size();
  chunk_order_.resize(bag_.chunks().size());
  for (std::size_t i = 0; i < chunk_order_.size(); ++i) chunk_order_[i] = i;
  std::stable_sort(chunk_order_.begin(), chunk_order_.end(), [&](std::size_t a, std::size_t b) {
    return bag_.chunks()[a].start_time_ns < bag_.chunks()[b].start_time_ns;
  });
  const bool has_tf = std::any_of(roles_.begin(), roles_.end(),
                                  [](const auto& role) { return role.second == "tf"; });
  assembler_.set_odometry_source(choice_.odom_topic, has_tf);
}

BagReader::~BagReader() = default;

void BagReader::select_topics(const BagTopics& topics) {
  choice_ = choose_bag_topics(bag_.path(), this->topics(), topics);
  roles_.clear();
  for (const auto& connection : bag_.connections()) {
    const std::string role = choice_.role(connection.topic, connection.type);
    if (role.empty()) continue;
    const RosMessageKind kind = ros_message_kind(connection.type);
    if (!connection.md5sum.empty() && connection.md5sum != "*" &&
        connection.md5sum != ros_message_md5(kind)) {
      throw InputError(bag_.path(), 0, "topic " + connection.topic,
                       connection.type + " with definition MD5 " + connection.md5sum +
                           " (expected " + std::string(ros_message_md5(kind)) +
                           "): a different message layout");
    }
    roles_[connection.id] = role;
  }
}

std::vector<BagTopicSummary> BagReader::topics() const {
  std::map<std::string, BagTopicSummary> by_topic;
  for (const auto& connection : bag_.connections()) {
    auto& summary = by_topic[connection.topic];
    summary.topic = connection.topic;
    summary.type = connection.type;
    summary.role = choice_.role(connection.topic, connection.type);
    for (const auto& chunk : bag_.chunks()) {
      const auto count = chunk.message_counts.find(connection.id);
      if (count != chunk.message_counts.end()) summary.messages += count->second;
    }
  }
  std::vector<BagTopicSummary> summaries;
  summaries.reserve(by_topic.size());
  for (auto& [topic, summary] : by_topic) summaries.push_back(std::move(summary));
  return summaries;
}

double BagReader::fraction_consumed() const {
  if (chunk_order_.empty()) return 1.0;
  return static_cast<double>(chunks_loaded_) / static_cast<double>(chunk_order_.size());
}

void BagReader::load_chunk() {
  const BagChunkInfo& info = bag_.chunks()[chunk_order_[chunks_loaded_]];
  auto buffer = std::make_shared<std::vector<char>>();
  const auto records = bag_.read_chunk(info, *buffer);
  // read_chunk may have met connections that only the chunk lists: give them their roles.
  if (bag_.connections().size() != connections_seen_) {
    select_topics(wanted_);
  }
  std::size_t sequence = 0;
  for (const auto& record : records) {
    if (roles_.count(record.connection) == 0) continue;
    pending_.push({record.time_ns, chunks_loaded_, sequence++, info.position, record, buffer});
  }
  connections_seen_ = bag_.connections().size();
  ++chunks_loaded_;
}

std::optional<BagReader::Pending> BagReader::next_record() {
  // Chunks may overlap in time: before handing out the earliest pending message, load every
  // chunk that starts no later than it.
  while (chunks_loaded_ < chunk_order_.size() &&
         (pending_.empty() ||
          bag_.chunks()[chunk_order_[chunks_loaded_]].start_time_ns <= pending_.top().time_ns)) {
    load_chunk();
  }
  if (pending_.empty()) return std::nullopt;
  Pending top = pending_.top();
  pending_.pop();
  return top;
}

void BagReader::decode_failed(const Pending& record, const std::string& message) const {
  const BagConnection* connection = bag_.connection(record.record.connection);
  throw InputError(bag_.path(), 0,
                   "chunk at byte " + std::to_string(record.chunk_position) +
                       ", record at offset " + std::to_string(record.record.offset) + " (topic " +
                       (connection != nullptr ? connection->topic : "?") + ")",
                   message);
}

std::optional<std::pair<std::uint64_t, std::uint64_t>> BagReader::time_range_ns() const {
  if (bag_.chunks().empty()) return std::nullopt;
  std::uint64_t first = UINT64_MAX;
  std::uint64_t last = 0;
  for (const auto& chunk : bag_.chunks()) {
    first = std::min(first, chunk.start_time_ns);
    last = std::max(last, chunk.end_time_ns);
  }
  return std::make_pair(first, last);
}

std::optional<Measurement> BagReader::next() {
  while (true) {
    if (auto measurement = assembler_.pop()) return measurement;
    const auto record = next_record();
    if (!record) {
      if (assembler_.empty()) return std::nullopt;
      assembler_.finish();
      continue;
    }
    try {
      handle(*record);
    } catch (const RosDecodeError& error) {
      decode_failed(*record, error.what());
    }
  }
}

void BagReader::handle(const Pending& record) {
  const std::string& role = roles_.at(record.record.connection);
  const double record_s = 1e-9 * static_cast<double>(record.time_ns);
  const BagConnection* connection = bag_.connection(record.record.connection);
  ++assembler_.statistics().decoded[connection->topic];
  const std::string_view data = record.record.data;
  if (role == "scan") {
    assembler_.add_scan(decode_laser_scan(data), connection->topic, record_s);
  } else if (role == "odometry") {
    assembler_.add_odometry(decode_odometry(data), record_s);
  } else if (role == "tf") {
    assembler_.add_transforms(decode_tf_message(data), record_s);
  } else if (role == "imu") {
    assembler_.add_imu(decode_imu(data), record_s);
  } else if (role == "gps") {
    assembler_.add_gps(decode_nav_sat_fix(data), record_s);
  }
}

}  // namespace laserslam
