#include "laserslam/io/rosbag2_folder.h"

#include <algorithm>

#include "laserslam/common/error.h"
#include "laserslam/io/mapped_file.h"

namespace laserslam {

Rosbag2Folder::Rosbag2Folder(const std::filesystem::path& folder) : path_(folder.string()) {
  const std::filesystem::path yaml = folder / "metadata.yaml";
  const MappedFile yaml_file(yaml.string());
  metadata_ = parse_rosbag2_metadata(yaml.string(), yaml_file.bytes());
  if (!metadata_.compression_mode.empty() && metadata_.compression_mode != "NONE") {
    throw InputError(yaml.string(), 0, "compression_mode",
                     metadata_.compression_mode + " (" + metadata_.compression_format +
                         ") compressed bags are not supported: decompress it with ros2 bag "
                         "convert first");
  }
  for (const auto& relative : metadata_.relative_file_paths) {
    // Bags written before Foxy name their files with the folder in front.
    std::filesystem::path file = folder / relative;
    if (!std::filesystem::exists(file)) file = folder / std::filesystem::path(relative).filename();
    if (!std::filesystem::is_regular_file(file)) {
      throw InputError(yaml.string(), 0, "relative_file_paths",
                       "names " + relative + ", which is not in " + path_);
    }
    files_.push_back(file);
  }
  for (const auto& topic : metadata_.topics) {
    Ros2Topic t;
    t.name = topic.name;
    t.type = topic.type;
    t.serialization = topic.serialization_format;
    t.messages = topic.message_count;
    topics_.push_back(std::move(t));
  }
  open_file(0);
}

Rosbag2Folder::~Rosbag2Folder() = default;

std::size_t Rosbag2Folder::topic_index(const Ros2Topic& topic) {
  const auto same = std::find_if(topics_.begin(), topics_.end(),
                                 [&](const Ros2Topic& t) { return t.name == topic.name; });
  if (same == topics_.end()) {
    topics_.push_back(topic);
    return topics_.size() - 1;
  }
  // The files carry the definitions that metadata.yaml leaves out.
  if (same->schema.empty()) {
    same->schema = topic.schema;
    same->schema_encoding = topic.schema_encoding;
  }
  if (same->type.empty()) same->type = topic.type;
  return static_cast<std::size_t>(same - topics_.begin());
}

void Rosbag2Folder::open_file(std::size_t index) {
  if (storage_) {
    for (auto& warning : storage_->warnings()) warnings_.push_back(std::move(warning));
  }
  current_ = index;
  storage_ = open_ros2_storage(files_[index]);
  topic_map_.clear();
  for (const auto& topic : storage_->topics()) topic_map_.push_back(topic_index(topic));
}

std::optional<Ros2Message> Rosbag2Folder::next() {
  while (true) {
    auto message = storage_->next();
    if (message) {
      // A cut-off MCAP file may meet topics only while it is read.
      while (topic_map_.size() < storage_->topics().size())
        topic_map_.push_back(topic_index(storage_->topics()[topic_map_.size()]));
      message->topic = topic_map_[message->topic];
      return message;
    }
    if (current_ + 1 >= files_.size()) return std::nullopt;
    open_file(current_ + 1);
  }
}

double Rosbag2Folder::fraction_consumed() const {
  return (static_cast<double>(current_) + storage_->fraction_consumed()) /
         static_cast<double>(files_.size());
}

std::optional<std::pair<std::uint64_t, std::uint64_t>> Rosbag2Folder::time_range_ns() const {
  if (metadata_.message_count == 0) return std::nullopt;
  return std::make_pair(metadata_.starting_time_ns,
                        metadata_.starting_time_ns + metadata_.duration_ns);
}

std::vector<std::string> Rosbag2Folder::warnings() const {
  std::vector<std::string> all = warnings_;
  for (auto& warning : storage_->warnings()) all.push_back(std::move(warning));
  return all;
}

}  // namespace laserslam
