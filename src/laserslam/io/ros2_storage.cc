#include "laserslam/io/ros2_storage.h"

#include <fstream>

#include "laserslam/common/error.h"
#include "laserslam/io/mcap_records.h"
#include "laserslam/io/mcap_storage.h"
#include "laserslam/io/rosbag2_folder.h"
#include "laserslam/io/sqlite_storage.h"

namespace laserslam {
namespace {

std::string head_of(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

}  // namespace

bool is_ros2_bag(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    return std::filesystem::is_regular_file(path / "metadata.yaml", error);
  if (path.filename() == "metadata.yaml") return true;
  const std::string head = head_of(path, 16);
  return head.substr(0, mcap::kMagic.size()) == mcap::kMagic ||
         head == std::string_view("SQLite format 3\0", 16) || path.extension() == ".db3" ||
         path.extension() == ".mcap";
}

std::unique_ptr<Ros2Storage> open_ros2_storage(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return std::make_unique<Rosbag2Folder>(path);
  if (path.filename() == "metadata.yaml")
    return std::make_unique<Rosbag2Folder>(path.parent_path());
  const std::string head = head_of(path, mcap::kMagic.size());
  if (head == mcap::kMagic || path.extension() == ".mcap")
    return std::make_unique<McapStorage>(path.string());
  return std::make_unique<SqliteStorage>(path.string());
}

}  // namespace laserslam
