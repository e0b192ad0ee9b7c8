#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam::testing {

// ../shared/datasets (or $LASERSLAM_DATASETS), or nullopt when absent.
std::optional<std::filesystem::path> datasets_dir();
// The path of a dataset file; the calling test is skipped (GTEST_SKIP in the caller via the
// macro below) when the datasets folder or the file is absent.
std::optional<std::filesystem::path> dataset_file(const std::string& relative_path);

// The same for a folder of the datasets (a rosbag2 bag, a test suite).
std::optional<std::filesystem::path> dataset_directory(const std::string& relative_path);

#define LASERSLAM_REQUIRE_DATASET_DIRECTORY(variable, relative_path)                       \
  const auto variable##_optional = ::laserslam::testing::dataset_directory(relative_path); \
  if (!variable##_optional) {                                                              \
    GTEST_SKIP() << "dataset folder " << (relative_path)                                   \
                 << " not found (../shared/datasets absent); skipping real-data test";     \
  }                                                                                        \
  const std::filesystem::path variable = *variable##_optional

#define LASERSLAM_REQUIRE_DATASET(variable, relative_path)                             \
  const auto variable##_optional = ::laserslam::testing::dataset_file(relative_path);  \
  if (!variable##_optional) {                                                          \
    GTEST_SKIP() << "dataset " << (relative_path)                                      \
                 << " not found (../shared/datasets absent); skipping real-data test"; \
  }                                                                                    \
  const std::filesystem::path variable = *variable##_optional

// A fresh empty folder under the system temp dir, removed when the object dies.
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout
  std::string error;   // stderr
};

// Runs the built laserslam CLI with `arguments` (shell-quoted here) and captures its output.
CommandResult run_cli(const std::vector<std::string>& arguments);

std::filesystem::path source_dir();
std::filesystem::path cli_path();
void write_text_file(const std::filesystem::path& path, const std::string& text);
std::string read_text_file(const std::filesystem::path& path);
// Every regular file below `directory` (recursively), sorted.
std::vector<std::filesystem::path> list_files(const std::filesystem::path& directory);

}  // namespace laserslam::testing
