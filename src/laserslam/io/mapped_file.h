#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace laserslam {

// A file's bytes mapped read-only into memory (mmap): pages are read on first touch and can be
// dropped again by the kernel, so a large log is never copied whole into the process. Throws
// InputError (naming the file) when it is missing or cannot be read.
class MappedFile {
 public:
  explicit MappedFile(std::string path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const std::string& path() const { return path_; }
  std::string_view bytes() const { return {data_, size_}; }

 private:
  std::string path_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace laserslam
