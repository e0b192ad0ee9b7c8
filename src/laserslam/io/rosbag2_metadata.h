#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// metadata.yaml of a rosbag2 bag folder (rosbag2_storage's rosbag2_bagfile_information, versions
// 1-9): what ros2 bag record wrote about the files it split the bag into.
struct Rosbag2Metadata {
  struct Topic {
    std::string name;
    std::string type;
    std::string serialization_format;
    std::uint64_t message_count = 0;
  };
  int version = 0;
  std::string storage_identifier;  // "mcap" or "sqlite3"
  std::uint64_t starting_time_ns = 0;
  std::uint64_t duration_ns = 0;
  std::uint64_t message_count = 0;
  std::vector<Topic> topics;
  std::vector<std::string> relative_file_paths;
  std::string compression_format;  // "" when the files are not compressed
  std::string compression_mode;    // "", "FILE" or "MESSAGE"
};

// Parses the text of a metadata.yaml. Throws InputError naming `name` and the field.
Rosbag2Metadata parse_rosbag2_metadata(const std::string& name, std::string_view text);

}  // namespace laserslam
