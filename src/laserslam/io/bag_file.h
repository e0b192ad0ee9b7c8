#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// A topic of a ROS 1 bag: one connection record (ROS bag format 2.0, op 0x07).
struct BagConnection {
  std::uint32_t id = 0;
  std::string topic;
  std::string type;    // e.g. sensor_msgs/LaserScan
  std::string md5sum;  // of the message definition
  std::string callerid;
  bool latching = false;
};

// Where a chunk is and what it holds, from the bag's index (chunk info record, op 0x06).
struct BagChunkInfo {
  std::uint64_t position = 0;  // byte offset of the chunk record in the file
  std::uint64_t start_time_ns = 0;
  std::uint64_t end_time_ns = 0;
  std::map<std::uint32_t, std::uint32_t> message_counts;  // by connection id
};

// One message data record (op 0x02) of a decompressed chunk. `data` points into the chunk
// buffer given to BagFile::read_chunk.
struct BagMessageRecord {
  std::uint32_t connection = 0;
  std::uint64_t time_ns = 0;  // the record's (receive) time
  std::size_t offset = 0;     // of the record in the decompressed chunk, for error messages
  std::string_view data;      // the serialised message
};

// True when the file starts like a ROS bag ("#ROSBAG V"), whatever its version.
bool is_ros_bag(const std::filesystem::path& path);

// Random access to a ROS 1 bag file, format 2.0 (http://wiki.ros.org/Bags/Format/2.0): reads the
// bag header record and the index at its end (connections and chunk infos) on construction; then
// chunks one at a time on demand, decompressing "none", "bz2" and "lz4" (LZ4 frame format, as
// roslz4 writes it) chunks. The file is never loaded whole. Every problem throws InputError
// naming the file and the record's byte offset ("bag.bag: chunk at byte 4117: ...").
class BagFile {
 public:
  explicit BagFile(std::string path);

  const std::string& path() const { return path_; }
  std::uint64_t size_bytes() const { return size_bytes_; }
  const std::vector<BagConnection>& connections() const { return connections_; }
  // In file order.
  const std::vector<BagChunkInfo>& chunks() const { return chunks_; }
  const BagConnection* connection(std::uint32_t id) const;

  // Decompresses chunk `info` into `buffer` and returns its message records in stored order.
  std::vector<BagMessageRecord> read_chunk(const BagChunkInfo& info, std::vector<char>& buffer);

 private:
  struct Record;
  Record read_record(std::uint64_t position, bool with_data);
  // The chunk record at info.position, checked and decompressed into `buffer`.
  void decompress_chunk_into(const BagChunkInfo& info, std::vector<char>& buffer);
  void read_index(std::uint64_t index_position);
  [[noreturn]] void fail(std::uint64_t position, const std::string& what,
                         const std::string& message) const;

  std::string path_;
  std::ifstream file_;
  std::uint64_t size_bytes_ = 0;
  std::vector<BagConnection> connections_;
  std::vector<BagChunkInfo> chunks_;
};

}  // namespace laserslam
