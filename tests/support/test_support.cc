#include "support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace laserslam::testing {
namespace {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

}  // namespace

std::optional<std::filesystem::path> datasets_dir() {
  const char* environment = std::getenv("LASERSLAM_DATASETS");
  const std::filesystem::path dir = environment != nullptr ? environment : LASERSLAM_DATASETS_DIR;
  if (std::filesystem::is_directory(dir)) return dir;
  return std::nullopt;
}

std::optional<std::filesystem::path> dataset_directory(const std::string& relative_path) {
  const auto dir = datasets_dir();
  if (!dir) return std::nullopt;
  const auto path = *dir / relative_path;
  if (!std::filesystem::is_directory(path)) return std::nullopt;
  return path;
}

std::optional<std::filesystem::path> dataset_file(const std::string& relative_path) {
  const auto dir = datasets_dir();
  if (!dir) return std::nullopt;
  const auto path = *dir / relative_path;
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  return path;
}

TemporaryDirectory::TemporaryDirectory() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  path_ = std::filesystem::temp_directory_path() /
          ("laserslam-test-" + std::to_string(::getpid()) + "-" +
           std::to_string(counter.fetch_add(1)) + "-" + std::to_string(device()));
  std::filesystem::create_directories(path_);
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::add, ignored);
  std::filesystem::remove_all(path_, ignored);
}

CommandResult run_cli(const std::vector<std::string>& arguments) {
  const TemporaryDirectory capture;
  std::string command = shell_quote(LASERSLAM_CLI_PATH);
  for (const auto& argument : arguments) command.append(" ").append(shell_quote(argument));
  command += " >" + shell_quote((capture / "out").string()) + " 2>" +
             shell_quote((capture / "err").string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.output = read_text_file(capture / "out");
  result.error = read_text_file(capture / "err");
  return result;
}

std::filesystem::path source_dir() { return LASERSLAM_SOURCE_DIR; }
std::filesystem::path cli_path() { return LASERSLAM_CLI_PATH; }

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::filesystem::path> list_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::exists(directory)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace laserslam::testing
