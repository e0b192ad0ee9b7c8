#pragma once

#include <map>
#include <memory>
#include <string>

#include "laserslam/io/ros2_storage.h"

struct sqlite3;
struct sqlite3_stmt;

namespace laserslam {

// A ROS 2 bag in rosbag2's sqlite3 storage (.db3, the default before Iron): the tables topics
// (id, name, type, serialization_format, ...), messages (topic_id, timestamp, data) and, since
// Iron, message_definitions (topic_type, encoding, encoded_message_definition). Read-only; the
// messages in timestamp order.
class SqliteStorage : public Ros2Storage {
 public:
  explicit SqliteStorage(std::string path);
  ~SqliteStorage() override;
  SqliteStorage(const SqliteStorage&) = delete;
  SqliteStorage& operator=(const SqliteStorage&) = delete;

  const std::string& path() const override { return path_; }
  const std::vector<Ros2Topic>& topics() const override { return topics_; }
  std::optional<Ros2Message> next() override;
  double fraction_consumed() const override;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_ns() const override {
    return time_range_;
  }
  std::vector<std::string> warnings() const override { return {}; }

 private:
  void read_topics();
  void read_definitions();
  void read_counts();
  sqlite3_stmt* prepare(const char* sql) const;
  bool has_table(const char* name) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* messages_ = nullptr;
  std::vector<Ros2Topic> topics_;
  std::map<std::int64_t, std::size_t> topic_of_id_;
  std::uint64_t total_messages_ = 0;
  std::uint64_t read_ = 0;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> time_range_;
};

}  // namespace laserslam
