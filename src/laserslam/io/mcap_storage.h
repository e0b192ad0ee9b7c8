#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "laserslam/io/mapped_file.h"
#include "laserslam/io/mcap_file.h"
#include "laserslam/io/ros2_storage.h"

namespace laserslam {

// A ROS 2 bag in MCAP storage (rosbag2's default since Iron): channels are topics (several
// channels of one topic are one topic), ros2msg schemas their definitions. A file with a summary
// gives its topics and counts up front; one without (cut off while recording) is scanned once
// for them before the reading.
class McapStorage : public Ros2Storage {
 public:
  explicit McapStorage(std::string path);
  // The same from bytes in memory (tests, fuzzing): `bytes` must outlive the storage.
  McapStorage(std::string name, std::string_view bytes);
  ~McapStorage() override;

  const std::string& path() const override { return name_; }
  const std::vector<Ros2Topic>& topics() const override { return topics_; }
  std::optional<Ros2Message> next() override;
  double fraction_consumed() const override { return reader_->fraction_consumed(); }
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const override {
    return time_range_;
  }
  std::vector<std::string> warnings() const override { return reader_->warnings(); }

 private:
  void open();
  void add_channel(const mcap::Channel& channel, const mcap::Schema* schema);
  void scan_for_topics();

  std::string name_;
  std::unique_ptr<MappedFile> mapped_;
  std::string_view bytes_;
  std::unique_ptr<mcap::McapFile> file_;
  std::unique_ptr<mcap::MessageReader> reader_;
  std::vector<Ros2Topic> topics_;
  std::map<std::uint16_t, std::size_t> topic_of_channel_;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_;
};

}  // namespace laserslam
