#include "laserslam/io/bag_reader.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/ros_messages.h"

namespace laserslam {
namespace {

constexpr const char* kRoleScan = "scan";
constexpr const char* kRoleOdometry = "odometry";
constexpr const char* kRoleImu = "imu";
constexpr const char* kRoleTf = "tf";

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

}  // namespace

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

void BagReaderOptions::validate() const {
  require(!odom_frame.empty(), "odom_frame", "must not be empty");
  require(!base_frame.empty(), "base_frame", "must not be empty");
  require_positive(max_odometry_gap_s, "max_odometry_gap_s");
}

BagReader::BagReader(std::string path, BagReaderOptions options, const BagTopics& topics,
                     BagRangeOverride ranges)
    : bag_(std::move(path)), options_(std::move(options)), ranges_(ranges) {
  options_.validate();
  base_frame_ = options_.base_frame;
  select_topics(topics);
  connections_seen_ = bag_.connections().size();
  chunk_order_.resize(bag_.chunks().size());
  for (std::size_t i = 0; i < chunk_order_.size(); ++i) chunk_order_[i] = i;
  std::stable_sort(chunk_order_.begin(), chunk_order_.end(), [&](std::size_t a, std::size_t b) {
    return bag_.chunks()[a].start_time_ns < bag_.chunks()[b].start_time_ns;
  });
  const bool has_tf = std::any_of(roles_.begin(), roles_.end(),
                                  [](const auto& role) { return role.second == kRoleTf; });
  statistics_.odometry_source = !odom_topic_.empty() ? odom_topic_
                                : has_tf ? "tf " + options_.odom_frame + " -> " + base_frame_
                                         : "none";
}

BagReader::~BagReader() = default;

void BagReader::select_topics(const BagTopics& topics) {
  std::map<std::string, std::string> type_of;  // topic → type
  std::map<std::string, std::size_t> count_of;
  for (const auto& connection : bag_.connections()) {
    type_of[connection.topic] = connection.type;
    for (const auto& chunk : bag_.chunks()) {
      const auto count = chunk.message_counts.find(connection.id);
      if (count != chunk.message_counts.end()) count_of[connection.topic] += count->second;
    }
  }
  auto choose = [&](const std::string& wanted, const char* type, const char* option) {
    std::vector<std::string> candidates;  // topics of the type that hold messages
    for (const auto& [topic, topic_type] : type_of) {
      if (topic_type == type && count_of[topic] > 0) candidates.push_back(topic);
    }
    if (!wanted.empty()) {
      const auto it = type_of.find(wanted);
      if (it == type_of.end()) {
        throw InputError(bag_.path(), 0, option,
                         "no topic " + wanted + " in the bag (" + type +
                             " topics: " + (candidates.empty() ? "none" : join(candidates)) + ")");
      }
      if (it->second != type) {
        throw InputError(bag_.path(), 0, option,
                         "topic " + wanted + " is " + it->second + ", not " + type);
      }
      return wanted;
    }
    if (candidates.size() > 1) {
      throw InputError(bag_.path(), 0, option,
                       "the bag has " + std::to_string(candidates.size()) + " " + type +
                           " topics (" + join(candidates) + "); choose one");
    }
    return candidates.empty() ? std::string() : candidates.front();
  };
  scan_topic_ = choose(topics.scan_topic, "sensor_msgs/LaserScan", "scan_topic");
  odom_topic_ = choose(topics.odom_topic, "nav_msgs/Odometry", "odom_topic");
  imu_topic_ = choose(topics.imu_topic, "sensor_msgs/Imu", "imu_topic");
  for (const auto& connection : bag_.connections()) {
    const RosMessageKind kind = ros_message_kind(connection.type);
    const char* role = nullptr;
    if (connection.topic == scan_topic_ && kind == RosMessageKind::kLaserScan) role = kRoleScan;
    if (connection.topic == odom_topic_ && kind == RosMessageKind::kOdometry) role = kRoleOdometry;
    if (connection.topic == imu_topic_ && kind == RosMessageKind::kImu) role = kRoleImu;
    if (kind == RosMessageKind::kTf) role = kRoleTf;
    if (role == nullptr) continue;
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
    const auto role = roles_.find(connection.id);
    if (role != roles_.end()) summary.role = role->second;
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
    select_topics({scan_topic_, odom_topic_, imu_topic_});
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

std::optional<Measurement> BagReader::next() {
  while (true) {
    if (!out_.empty() && !out_.front().waiting) {
      Measurement measurement = std::move(out_.front().measurement);
      out_.pop_front();
      return measurement;
    }
    const auto record = next_record();
    if (!record) {
      if (out_.empty()) return std::nullopt;
      resolve_scans(latest_stamp_s_, true);
      continue;
    }
    try {
      handle(*record);
    } catch (const RosDecodeError& error) {
      decode_failed(*record, error.what());
    }
    // Scans whose stamp the stream has passed by more than the gap get what odometry there is.
    resolve_scans(latest_stamp_s_ - options_.max_odometry_gap_s, false);
  }
}

void BagReader::handle(const Pending& record) {
  const std::string& role = roles_.at(record.record.connection);
  const double record_s = 1e-9 * static_cast<double>(record.time_ns);
  auto stamp_of = [&](const RosHeader& header) {
    return header.stamp_s > 0.0 ? header.stamp_s : record_s;
  };
  const BagConnection* connection = bag_.connection(record.record.connection);
  ++statistics_.decoded[connection->topic];
  if (role == kRoleScan) {
    RosLaserScan message = decode_laser_scan(record.record.data);
    LaserScan scan;
    scan.timestamp_s = stamp_of(message.header);
    scan.sensor = connection->topic;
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
  } else if (role == kRoleOdometry) {
    const RosOdometry message = decode_odometry(record.record.data);
    if (!message.child_frame_id.empty()) base_frame_ = message.child_frame_id;
    Odometry odometry;
    odometry.timestamp_s = stamp_of(message.header);
    odometry.pose = Pose2(message.position.x(), message.position.y(), yaw_of(message.orientation));
    odometry.translational_velocity_mps = message.linear_velocity.x();
    odometry.rotational_velocity_radps = message.angular_velocity.z();
    add_odometry(odometry);
  } else if (role == kRoleTf) {
    for (const RosTransform& t : decode_tf_message(record.record.data)) {
      Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
      transform.translate(t.translation);
      transform.rotate(t.rotation.normalized());
      if (odom_topic_.empty() && t.header.frame_id == options_.odom_frame &&
          t.child_frame_id == base_frame_) {
        Odometry odometry;
        odometry.timestamp_s = stamp_of(t.header);
        odometry.pose = planar(transform);
        add_odometry(odometry);
      } else {
        transforms_.set(t.header.frame_id, t.child_frame_id, transform);
      }
    }
  } else if (role == kRoleImu) {
    const RosImu message = decode_imu(record.record.data);
    ImuSample imu;
    imu.timestamp_s = stamp_of(message.header);
    imu.angular_velocity_radps = message.angular_velocity;
    imu.linear_acceleration_mps2 = message.linear_acceleration;
    // REP 145: orientation_covariance[0] = -1 marks an IMU that gives no orientation.
    if (message.orientation_covariance[0] != -1.0 && message.orientation.norm() > 1e-9) {
      imu.orientation = message.orientation.normalized();
    }
    latest_stamp_s_ = std::max(latest_stamp_s_, imu.timestamp_s);
    out_.push_back({imu, false});
  }
}

void BagReader::add_odometry(const Odometry& odometry) {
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

void BagReader::resolve_scans(double up_to_s, bool final) {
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

void BagReader::complete_scan(LaserScan& scan, const std::string& frame) {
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
