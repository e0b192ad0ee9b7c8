#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// A topic of a ROS 2 bag, whatever its storage.
struct Ros2Topic {
  std::string name;
  std::string type;                       // e.g. sensor_msgs/msg/LaserScan
  std::string serialization = "cdr";      // message encoding
  std::string schema_encoding;            // "ros2msg", or "" when the bag carries no definition
  std::string schema;                     // the definition text
  std::optional<std::uint64_t> messages;  // when the bag's index says
};

struct Ros2Message {
  std::size_t topic = 0;          // index into topics()
  std::uint64_t log_time_ns = 0;  // the recorder's receive time
  std::string_view data;          // valid until the next call to next()
};

// The messages of a ROS 2 bag in log-time order, from one of rosbag2's storages: MCAP, sqlite3
// (.db3), or a bag folder (metadata.yaml and its files, read in order as one log).
class Ros2Storage {
 public:
  virtual ~Ros2Storage() = default;
  virtual const std::string& path() const = 0;
  // Every topic the bag declares (a storage read from start to end may add topics it meets).
  virtual const std::vector<Ros2Topic>& topics() const = 0;
  virtual std::optional<Ros2Message> next() = 0;
  virtual double fraction_consumed() const = 0;
  // The first and last log time, when the bag's index says (nullopt: unknown until read).
  virtual std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const = 0;
  // Problems that did not stop the reading (a file cut off while recording).
  virtual std::vector<std::string> warnings() const = 0;
};

// Whether `path` is a ROS 2 bag: an MCAP file, an SQLite file (.db3), or a folder holding a
// metadata.yaml.
bool is_ros2_bag(const std::filesystem::path& path);

// Opens a ROS 2 bag by its content. Throws InputError naming the file and what is wrong.
std::unique_ptr<Ros2Storage> open_ros2_storage(const std::filesystem::path& path);

}  // namespace laserslam
