#include "support/bag_writer.h"

#include <bzlib.h>
#include <lz4frame.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace laserslam::testing {
namespace {

// Writes a ROS message front to back.
class MessageWriter {
 public:
  template <typename T>
  void scalar(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void string(const std::string& value) {
    scalar(static_cast<std::uint32_t>(value.size()));
    out_ += value;
  }
  void floats(const std::vector<float>& values) {
    scalar(static_cast<std::uint32_t>(values.size()));
    for (const float value : values) scalar(value);
  }
  void vector3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) scalar(v[i]);
  }
  void quaternion(const Eigen::Quaterniond& q) {
    scalar(q.x());
    scalar(q.y());
    scalar(q.z());
    scalar(q.w());
  }
  void zeros(std::size_t doubles) {
    for (std::size_t i = 0; i < doubles; ++i) scalar(0.0);
  }
  void header(const RosHeader& header) {
    scalar(header.seq);
    const double whole = std::floor(header.stamp_s);
    auto nsec = static_cast<std::uint32_t>(std::llround((header.stamp_s - whole) * 1e9));
    auto sec = static_cast<std::uint32_t>(whole);
    if (nsec >= 1000000000U) {
      nsec -= 1000000000U;
      ++sec;
    }
    scalar(sec);
    scalar(nsec);
    string(header.frame_id);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

void put_u32(std::string& out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFFU));
}

void put_u64(std::string& out, std::uint64_t value) {
  put_u32(out, static_cast<std::uint32_t>(value & 0xFFFFFFFFU));
  put_u32(out, static_cast<std::uint32_t>(value >> 32U));
}

std::string u32_bytes(std::uint32_t value) {
  std::string out;
  put_u32(out, value);
  return out;
}

std::string u64_bytes(std::uint64_t value) {
  std::string out;
  put_u64(out, value);
  return out;
}

std::string time_bytes(std::uint64_t ns) {
  std::string out;
  put_u32(out, static_cast<std::uint32_t>(ns / 1000000000ULL));
  put_u32(out, static_cast<std::uint32_t>(ns % 1000000000ULL));
  return out;
}

std::string fields(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out;
  for (const auto& [name, value] : entries) {
    put_u32(out, static_cast<std::uint32_t>(name.size() + 1 + value.size()));
    out += name + "=" + value;
  }
  return out;
}

std::string record(const std::vector<std::pair<std::string, std::string>>& header,
                   std::string_view data) {
  const std::string head = fields(header);
  std::string out;
  put_u32(out, static_cast<std::uint32_t>(head.size()));
  out += head;
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  out += data;
  return out;
}

std::string op(std::uint8_t value) { return std::string(1, static_cast<char>(value)); }

std::uint64_t to_ns(double time_s) {
  return static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

}  // namespace

BagWriter::BagWriter(std::filesystem::path path, std::string compression)
    : path_(std::move(path)), compression_(std::move(compression)), out_(path_, std::ios::binary) {
  out_ << "#ROSBAG V2.0\n";
  out_ << std::string(4096 + 8, ' ');  // the bag header record, rewritten by close()
}

BagWriter::~BagWriter() {
  if (!closed_) close();
}

std::uint32_t BagWriter::add_connection(const std::string& topic, const std::string& type,
                                        std::string md5sum, bool latching) {
  if (md5sum.empty()) md5sum = std::string(ros_message_md5(ros_message_kind(type)));
  connections_.push_back({topic, type, md5sum, latching});
  connection_written_.push_back(false);
  return static_cast<std::uint32_t>(connections_.size() - 1);
}

std::string BagWriter::connection_record(std::uint32_t id) const {
  const Connection& c = connections_[id];
  std::vector<std::pair<std::string, std::string>> details = {
      {"topic", c.topic},
      {"type", c.type},
      {"md5sum", c.md5sum},
      {"message_definition", "# (definition omitted by the test writer)"},
      {"callerid", "/test"}};
  if (c.latching) details.emplace_back("latching", "1");
  return record({{"op", op(0x07)}, {"conn", u32_bytes(id)}, {"topic", c.topic}}, fields(details));
}

void BagWriter::write(std::uint32_t connection, double time_s, std::string_view message) {
  const std::uint64_t ns = to_ns(time_s);
  if (chunk_.empty()) open_ = {0, ns, ns, {}};
  if (!connection_written_[connection]) {
    chunk_ += connection_record(connection);
    connection_written_[connection] = true;
  }
  chunk_index_[connection].emplace_back(ns, static_cast<std::uint32_t>(chunk_.size()));
  chunk_ += record({{"op", op(0x02)}, {"conn", u32_bytes(connection)}, {"time", time_bytes(ns)}},
                   message);
  open_.start_ns = std::min(open_.start_ns, ns);
  open_.end_ns = std::max(open_.end_ns, ns);
  ++open_.counts[connection];
}

void BagWriter::flush_chunk() {
  if (chunk_.empty()) return;
  open_.position = static_cast<std::uint64_t>(out_.tellp());
  out_ << record({{"op", op(0x05)},
                  {"compression", compression_},
                  {"size", u32_bytes(static_cast<std::uint32_t>(chunk_.size()))}},
                 compress_chunk(compression_, chunk_));
  for (const auto& [connection, entries] : chunk_index_) {
    std::string data;
    for (const auto& [ns, offset] : entries) {
      data += time_bytes(ns);
      put_u32(data, offset);
    }
    out_ << record({{"op", op(0x04)},
                    {"ver", u32_bytes(1)},
                    {"conn", u32_bytes(connection)},
                    {"count", u32_bytes(static_cast<std::uint32_t>(entries.size()))}},
                   data);
  }
  chunks_.push_back(open_);
  chunk_.clear();
  chunk_index_.clear();
}

void BagWriter::close() {
  flush_chunk();
  const auto index_position = static_cast<std::uint64_t>(out_.tellp());
  for (std::uint32_t id = 0; id < connections_.size(); ++id) out_ << connection_record(id);
  for (const ChunkInfo& chunk : chunks_) {
    std::string data;
    for (const auto& [connection, count] : chunk.counts) {
      put_u32(data, connection);
      put_u32(data, count);
    }
    out_ << record({{"op", op(0x06)},
                    {"ver", u32_bytes(1)},
                    {"chunk_pos", u64_bytes(chunk.position)},
                    {"start_time", time_bytes(chunk.start_ns)},
                    {"end_time", time_bytes(chunk.end_ns)},
                    {"count", u32_bytes(static_cast<std::uint32_t>(chunk.counts.size()))}},
                   data);
  }
  // The bag header record fills 4096 bytes (header + data), padded with spaces like rosbag's.
  const std::vector<std::pair<std::string, std::string>> entries = {
      {"op", op(0x03)},
      {"index_pos", u64_bytes(index_position)},
      {"conn_count", u32_bytes(static_cast<std::uint32_t>(connections_.size()))},
      {"chunk_count", u32_bytes(static_cast<std::uint32_t>(chunks_.size()))}};
  const std::string header = record(entries, std::string(4096 - fields(entries).size(), ' '));
  out_.seekp(13);
  out_ << header;
  out_.close();
  closed_ = true;
}

std::string encode_laser_scan(const RosLaserScan& m) {
  MessageWriter out;
  out.header(m.header);
  for (const float value : {m.angle_min, m.angle_max, m.angle_increment, m.time_increment,
                            m.scan_time, m.range_min, m.range_max}) {
    out.scalar(value);
  }
  out.floats(m.ranges);
  out.floats(m.intensities);
  return out.take();
}

std::string encode_odometry(const RosOdometry& m) {
  MessageWriter out;
  out.header(m.header);
  out.string(m.child_frame_id);
  out.vector3(m.position);
  out.quaternion(m.orientation);
  out.zeros(36);
  out.vector3(m.linear_velocity);
  out.vector3(m.angular_velocity);
  out.zeros(36);
  return out.take();
}

std::string encode_tf_message(const std::vector<RosTransform>& transforms) {
  MessageWriter out;
  out.scalar(static_cast<std::uint32_t>(transforms.size()));
  for (const auto& t : transforms) {
    out.header(t.header);
    out.string(t.child_frame_id);
    out.vector3(t.translation);
    out.quaternion(t.rotation);
  }
  return out.take();
}

std::string encode_imu(const RosImu& m) {
  MessageWriter out;
  out.header(m.header);
  out.quaternion(m.orientation);
  for (const double value : m.orientation_covariance) out.scalar(value);
  out.vector3(m.angular_velocity);
  out.zeros(9);
  out.vector3(m.linear_acceleration);
  out.zeros(9);
  return out.take();
}

std::string compress_chunk(std::string_view compression, std::string_view data) {
  std::string out;
  if (compression == "bz2") {
    auto out_size = static_cast<unsigned>(data.size() + data.size() / 100 + 600);
    out.resize(out_size);
    if (BZ2_bzBuffToBuffCompress(out.data(), &out_size, const_cast<char*>(data.data()),
                                 static_cast<unsigned>(data.size()), 9, 0, 0) != BZ_OK) {
      throw std::runtime_error("bz2 compression failed");
    }
    out.resize(out_size);
  } else if (compression == "lz4") {
    out.resize(LZ4F_compressFrameBound(data.size(), nullptr));
    const std::size_t size =
        LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), nullptr);
    if (LZ4F_isError(size)) throw std::runtime_error("lz4 compression failed");
    out.resize(size);
  } else {
    out.assign(data);  // "none", and unknown names (for tests of the reader's error)
  }
  return out;
}

}  // namespace laserslam::testing
