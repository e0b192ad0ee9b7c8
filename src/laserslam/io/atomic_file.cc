#include "laserslam/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <string>
#include <system_error>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
          std::to_string(counter.fetch_add(1)));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporary_path_for(target_)) {
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw OutputError(target_.string(), std::string("cannot write: ") + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail()) {
    throw OutputError(target_.string(), "write failed (disk full?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error) throw OutputError(target_.string(), "cannot rename into place: " + error.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
  AtomicFile file(target);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.commit();
}

void prepare_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw OutputError(directory.string(),
                      "cannot create output folder" + (error ? ": " + error.message() : ""));
  }
  // A probe file, rather than access(2), because root passes access checks on read-only mounts.
  const std::filesystem::path probe = temporary_path_for(directory / "write-probe");
  {
    std::ofstream stream(probe, std::ios::binary | std::ios::trunc);
    if (!stream) throw OutputError(directory.string(), "output folder is not writable");
  }
  std::filesystem::remove(probe, error);
}

namespace {

// The folders create_directories() will have to make for `directory`, innermost first.
std::vector<std::filesystem::path> missing_folders(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> missing;
  std::error_code error;
  std::filesystem::path start = std::filesystem::absolute(directory, error).lexically_normal();
  if (start.has_parent_path() && start.filename().empty()) start = start.parent_path();
  for (std::filesystem::path folder = start;
       !error && !folder.empty() && !std::filesystem::exists(folder, error);
       folder = folder.parent_path()) {
    missing.push_back(folder);
    if (folder == folder.parent_path()) break;
  }
  return missing;
}

}  // namespace

OutputDirectory::OutputDirectory(std::filesystem::path directory)
    : directory_(std::move(directory)),
      created_(missing_folders(directory_)),
      uncaught_exceptions_at_start_(std::uncaught_exceptions()) {
  prepare_output_directory(directory_);
}

OutputDirectory::~OutputDirectory() {
  if (std::uncaught_exceptions() <= uncaught_exceptions_at_start_) return;
  for (const std::filesystem::path& folder : created_) {
    std::error_code error;
    if (!std::filesystem::is_empty(folder, error) || error) return;
    std::filesystem::remove(folder, error);
    if (error) return;
  }
}

}  // namespace laserslam
