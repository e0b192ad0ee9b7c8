#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace laserslam {

// Streams the lines of a text file, plain or gzip-compressed (detected by content), without
// loading it whole. Throws InputError naming the file when it is missing or when compressed
// data is truncated or corrupt. With `follow`, the file is one another program is still writing
// (a plain-text log): a last line without its end of line is held back until it is complete,
// and next_line() after the end reads what has been appended since (zlib's gzclearerr).
class LineReader {
 public:
  explicit LineReader(std::string path, bool follow = false);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its end-of-line characters, or nullopt at the end of the file (when
  // following: at the end of what has been written so far). The view stays valid until the
  // next call.
  std::optional<std::string_view> next_line();

  std::size_t line_number() const { return line_number_; }
  const std::string& path() const { return path_; }
  // Fraction of the (compressed) file consumed, in [0, 1].
  double fraction_consumed() const;

 private:
  struct GzFile;
  std::string path_;
  std::unique_ptr<GzFile> file_;
  std::string line_;
  bool follow_ = false;
  bool partial_ = false;  // following: line_ holds the start of a line not yet complete
  std::size_t line_number_ = 0;
  std::uintmax_t file_size_bytes_ = 0;
};

}  // namespace laserslam
