#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "laserslam/io/carmen_reader.h"

namespace laserslam {

// A CARMEN log that another program is still writing (an IMU logger running beside a live
// scanner, `laserslam sim --serve ... --imu-log FILE`): its measurements as their lines become
// complete. At the end of what is written so far it waits for more instead of ending; a file
// that does not exist yet is waited for too. Plain text only (a growing .gz is not readable).
class GrowingLog {
 public:
  explicit GrowingLog(std::string path, double poll_interval_s = 0.002);

  // The next measurement, or nullopt when none was complete within timeout_s (or `stop` became
  // true). Throws InputError for a malformed line, naming file and line.
  std::optional<Measurement> next(double timeout_s, const std::atomic<bool>* stop = nullptr);

  const std::string& path() const { return path_; }
  bool opened() const { return reader_ != nullptr; }
  // Line of the measurement next() returned last.
  std::size_t line_number() const { return reader_ ? reader_->line_number() : 0; }

 private:
  std::string path_;
  double poll_interval_s_;
  std::unique_ptr<CarmenReader> reader_;
};

}  // namespace laserslam
