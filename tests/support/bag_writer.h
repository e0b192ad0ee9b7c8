#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/io/ros_messages.h"

namespace laserslam::testing {

// A small ROS 1 bag writer (format 2.0) for tests: chunks with "none", "bz2" or "lz4"
// compression, index records after each chunk, connection and chunk info records at the end and
// the bag header record padded to 4096 bytes, as rosbag writes them. Messages go into the open
// chunk; flush_chunk() closes it (so tests control the chunking, e.g. overlapping chunks).
class BagWriter {
 public:
  explicit BagWriter(std::filesystem::path path, std::string compression = "none");
  ~BagWriter();

  // md5sum empty: the one laserslam expects for `type`.
  std::uint32_t add_connection(const std::string& topic, const std::string& type,
                               std::string md5sum = "", bool latching = false);
  void write(std::uint32_t connection, double time_s, std::string_view message);
  void flush_chunk();
  // Writes the index and the final bag header. Called by the destructor if not called before.
  void close();
  // Compression written into the next chunks' headers (lets tests write an unknown one).
  void set_compression(std::string compression) { compression_ = std::move(compression); }

 private:
  struct Connection {
    std::string topic;
    std::string type;
    std::string md5sum;
    bool latching;
  };
  struct ChunkInfo {
    std::uint64_t position;
    std::uint64_t start_ns;
    std::uint64_t end_ns;
    std::map<std::uint32_t, std::uint32_t> counts;
  };
  std::string connection_record(std::uint32_t id) const;

  std::filesystem::path path_;
  std::string compression_;
  std::ofstream out_;
  std::vector<Connection> connections_;
  std::vector<ChunkInfo> chunks_;
  std::string chunk_;  // uncompressed records of the open chunk
  ChunkInfo open_{};
  std::map<std::uint32_t, std::vector<std::pair<std::uint64_t, std::uint32_t>>> chunk_index_;
  std::vector<bool> connection_written_;
  bool closed_ = false;
};

// Serialises ROS messages exactly as roscpp does (the inverse of io/ros_messages.h's decoders).
std::string encode_laser_scan(const RosLaserScan& message);
std::string encode_odometry(const RosOdometry& message);
std::string encode_tf_message(const std::vector<RosTransform>& transforms);
std::string encode_imu(const RosImu& message);

// Compresses chunk data as rosbag does ("none", "bz2", "lz4" frame format).
std::string compress_chunk(std::string_view compression, std::string_view data);

}  // namespace laserslam::testing
