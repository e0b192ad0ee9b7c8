#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>

namespace laserslam {

// Writes a file so that it appears whole or not at all: data goes to a temporary file beside the
// target and is renamed over it by commit(). A destroyed, uncommitted AtomicFile leaves nothing.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return stream_; }
  const std::filesystem::path& target() const { return target_; }
  // Flushes, checks for write errors and renames. Throws OutputError on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

// Creates `directory` (and parents) and checks that files can be written in it, so that a job
// fails before its work, not after. Throws OutputError.
void prepare_output_directory(const std::filesystem::path& directory);

// An output folder for one job: prepared like prepare_output_directory() on construction. If the
// job fails (the guard is destroyed while an exception unwinds) and the folders it created are
// still empty, they are removed again, so a rejected input leaves no empty output folder behind.
// A folder that existed before, or that holds anything, is never touched.
class OutputDirectory {
 public:
  explicit OutputDirectory(std::filesystem::path directory);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& path() const { return directory_; }

 private:
  std::filesystem::path directory_;
  std::vector<std::filesystem::path> created_;  // innermost first
  int uncaught_exceptions_at_start_;
};

}  // namespace laserslam
