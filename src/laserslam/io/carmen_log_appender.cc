#include "laserslam/io/carmen_log_appender.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "laserslam/common/error.h"
#include "laserslam/common/stopwatch.h"
#include "laserslam/io/carmen_writer.h"

namespace laserslam {
CarmenLogAppender::CarmenLogAppender(std::filesystem::path path, double flush_interval_s,
                                     double flaser_range_max_m)
    : path_(std::move(path)),
      flush_interval_s_(flush_interval_s),
      flaser_range_max_m_(flaser_range_max_m) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path_.string(), std::strerror(errno));
  buffer_ = carmen_header();
  last_flush_s_ = steady_seconds();
  flush();
}

CarmenLogAppender::~CarmenLogAppender() {
  try {
    close();
  } catch (const OutputError&) {
    // Reported by an explicit close(); a destructor must not throw.
  }
}

void CarmenLogAppender::append(const Measurement& measurement) {
  const std::string line = carmen_line(measurement, flaser_range_max_m_);
  if (line.empty()) return;
  buffer_ += line;
  ++records_;
  flush_if_due();
}

void CarmenLogAppender::comment(const std::string& text) {
  buffer_ += "# " + text + "\n";
  flush_if_due();
}

void CarmenLogAppender::flush_if_due() {
  if (steady_seconds() - last_flush_s_ >= flush_interval_s_) flush();
}

void CarmenLogAppender::flush() {
  if (fd_ < 0) return;
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t count = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) throw OutputError(path_.string(), std::strerror(errno));
    written += static_cast<std::size_t>(count);
  }
  buffer_.clear();
  last_flush_s_ = steady_seconds();
}

void CarmenLogAppender::close() {
  if (fd_ < 0) return;
  flush();
  ::fsync(fd_);
  ::close(fd_);
  fd_ = -1;
}

}  // namespace laserslam
