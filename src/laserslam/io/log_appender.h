#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "laserslam/sensors/measurement.h"

namespace laserslam {

// A log written while it is being recorded (`laserslam record`): measurements appended as they
// arrive, handed to the file in whole records at least every flush interval, so that a reader
// can read the file at any moment up to its last whole record; close() ends it cleanly.
class LogAppender {
 public:
  virtual ~LogAppender() = default;
  virtual void append(const Measurement& measurement) = 0;
  // Writes what is buffered (whole records). Throws OutputError.
  virtual void flush() = 0;
  virtual void close() = 0;
};

// By the file's extension: `.mcap` a ROS 2 MCAP log (McapLogAppender), anything else a CARMEN
// log (CarmenLogAppender). `comment` says who recorded it (a comment line of a CARMEN log; an
// MCAP log has none).
std::unique_ptr<LogAppender> open_log_appender(const std::filesystem::path& path,
                                               double flush_interval_s, const std::string& comment);

// Whether open_log_appender writes a log the readers take back for this name: `.clf` or `.log`
// (CARMEN) or `.mcap`; `run.bag` would otherwise become a CARMEN log under a bag's name.
bool is_recording_path(const std::filesystem::path& path);

}  // namespace laserslam
