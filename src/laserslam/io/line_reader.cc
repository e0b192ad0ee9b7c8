#include "laserslam/io/line_reader.h"

#include <zlib.h>

#include <array>
#include <filesystem>
#include <system_error>
#include <utility>

#include "laserslam/common/error.h"

namespace laserslam {

struct LineReader::GzFile {
  gzFile handle = nullptr;
  ~GzFile() {
    if (handle != nullptr) gzclose(handle);
  }
};

LineReader::LineReader(std::string path, bool follow)
    : path_(std::move(path)), file_(std::make_unique<GzFile>()), follow_(follow) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path_, error)) {
    throw InputError(path_, 0, "", "no such file");
  }
  file_size_bytes_ = std::filesystem::file_size(path_, error);
  file_->handle = gzopen(path_.c_str(), "rb");
  if (file_->handle == nullptr) throw InputError(path_, 0, "", "cannot open for reading");
  gzbuffer(file_->handle, 1U << 17U);
}

LineReader::~LineReader() = default;

std::optional<std::string_view> LineReader::next_line() {
  if (!partial_) line_.clear();
  partial_ = false;
  std::array<char, 8192> chunk{};
  bool got_any = false;
  bool complete = false;
  while (gzgets(file_->handle, chunk.data(), static_cast<int>(chunk.size())) != nullptr) {
    got_any = true;
    std::string_view piece(chunk.data());
    line_.append(piece);
    if (!piece.empty() && piece.back() == '\n') {
      complete = true;
      break;
    }
  }
  int status = Z_OK;
  const char* message = gzerror(file_->handle, &status);
  // zlib flags a cut-short stream while filling its buffer; the complete lines decoded before
  // the cut are still good, so the error is reported at the first incomplete line.
  if (status != Z_OK && status != Z_STREAM_END && !complete) {
    std::string detail = status == Z_BUF_ERROR ? "unexpected end of file" : message;
    if (detail.rfind(path_ + ": ", 0) == 0) detail = detail.substr(path_.size() + 2);
    throw InputError(path_, line_number_ + 1, "gzip",
                     "compressed data truncated or corrupt (" + detail + ")");
  }
  if (follow_ && !complete) {
    // The writer is not done with this line: keep its start, read on from here next time.
    gzclearerr(file_->handle);
    partial_ = true;
    return std::nullopt;
  }
  if (!got_any) return std::nullopt;
  ++line_number_;
  while (!line_.empty() && (line_.back() == '\n' || line_.back() == '\r')) line_.pop_back();
  return std::string_view(line_);
}

double LineReader::fraction_consumed() const {
  if (file_size_bytes_ == 0) return 1.0;
  const auto offset = static_cast<double>(gzoffset(file_->handle));
  const double fraction = offset / static_cast<double>(file_size_bytes_);
  return fraction > 1.0 ? 1.0 : fraction;
}

}  // namespace laserslam
