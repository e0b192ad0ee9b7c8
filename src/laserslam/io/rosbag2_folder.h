#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "laserslam/io/ros2_storage.h"
#include "laserslam/io/rosbag2_metadata.h"

namespace laserslam {

// A rosbag2 bag folder: metadata.yaml and the files it lists (split by ros2 bag record at
// --max-bag-size/--max-bag-duration), read one after the other as one log. The folder's topics
// and figures (start, duration, counts) are the metadata's; each file is opened when the reading
// reaches it.
class Rosbag2Folder : public Ros2Storage {
 public:
  explicit Rosbag2Folder(const std::filesystem::path& folder);
  ~Rosbag2Folder() override;

  const std::string& path() const override { return path_; }
  const std::vector<Ros2Topic>& topics() const override { return topics_; }
  std::optional<Ros2Message> next() override;
  double fraction_consumed() const override;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const override;
  std::vector<std::string> warnings() const override;
  const Rosbag2Metadata& metadata() const { return metadata_; }

 private:
  void open_file(std::size_t index);
  std::size_t topic_index(const Ros2Topic& topic);

  std::string path_;
  Rosbag2Metadata metadata_;
  std::vector<std::filesystem::path> files_;
  std::size_t current_ = 0;
  std::unique_ptr<Ros2Storage> storage_;
  std::vector<std::size_t> topic_map_;  // current file's topic index → ours
  std::vector<Ros2Topic> topics_;
  std::vector<std::string> warnings_;
};

}  // namespace laserslam
