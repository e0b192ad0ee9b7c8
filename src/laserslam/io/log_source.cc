#include "laserslam/io/log_source.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/ros2_bag_reader.h"

namespace laserslam {
namespace {

// Text logs hold printable characters and whitespace; a binary file that is not one of the
// formats read (an image, an archive, an executable) holds NUL and control bytes early on.
bool looks_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1F &&
      static_cast<unsigned char>(head[1]) == 0x8B) {
    return false;  // gzip: a compressed CARMEN log
  }
  return std::any_of(head.begin(), head.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte == 0 || (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t');
  });
}

}  // namespace

void LogSourceOptions::validate() const {
  validate_nested(carmen, "carmen");
  validate_nested(bag, "bag");
}

std::unique_ptr<MeasurementSource> open_log(const std::string& path,
                                            const LogSourceOptions& options) {
  options.validate();
  const BagTopics topics{options.scan_topic, options.odom_topic, options.imu_topic,
                         options.gps_topic};
  const BagRangeOverride ranges{options.carmen.range_max_override_m, options.carmen.range_min_m};
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path, 0, "", "no such file");
  if (is_ros_bag(path)) return std::make_unique<BagReader>(path, options.bag, topics, ranges);
  if (is_ros2_bag(path)) return std::make_unique<Ros2BagReader>(path, options.bag, topics, ranges);
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path, 0, "", "a folder without metadata.yaml: not a rosbag2 bag");
  }
  if (looks_binary(path)) {
    throw InputError(path, 0, "",
                     std::string("not a laser log (binary, and not any of: ") + kLogFormats + ")");
  }
  return std::make_unique<CarmenReader>(path, options.carmen);
}

}  // namespace laserslam
