#pragma once

#include <filesystem>
#include <string>

#include "laserslam/io/log_appender.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Writes a CARMEN log while it is being recorded (`laserslam record`, the live runs): each
// measurement becomes one whole line, lines are handed to the file in whole records only
// (one write(2) of complete lines), and the buffer goes out at least every flush_interval_s.
// So the file on disk always ends at a record boundary and CarmenReader reads it at any
// moment: a kill loses at most the last interval, never leaves a torn record. close() (or the
// destructor) flushes and syncs. Unlike CarmenWriter there is no temporary file: a recording
// must be visible and valid while it grows.
class CarmenLogAppender final : public LogAppender {
 public:
  explicit CarmenLogAppender(std::filesystem::path path, double flush_interval_s = 0.5,
                             double flaser_range_max_m = 40.0);
  ~CarmenLogAppender() override;
  CarmenLogAppender(const CarmenLogAppender&) = delete;
  CarmenLogAppender& operator=(const CarmenLogAppender&) = delete;

  void append(const Measurement& measurement) override;
  void comment(const std::string& text);
  // Writes what is buffered (whole lines). Throws OutputError.
  void flush() override;
  void close() override;
  std::size_t records() const { return records_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush_if_due();

  std::filesystem::path path_;
  double flush_interval_s_;
  double flaser_range_max_m_;
  int fd_ = -1;
  std::string buffer_;
  double last_flush_s_ = 0.0;
  std::size_t records_ = 0;
};

}  // namespace laserslam
