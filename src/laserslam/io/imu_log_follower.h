#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "laserslam/io/growing_log.h"

namespace laserslam {

// The IMU beside a live scanner as its logger writes it (a GrowingLog), handed out in time
// order with the scans: `record --sensor URI --imu FILE` writes, before each scan at time t,
// the samples stamped up to t; what the logger has written beyond t waits for a later scan.
// Lines of the log that are not IMU samples are skipped.
class ImuLogFollower {
 public:
  struct Rest {
    std::vector<ImuSample> samples;
    bool covered = false;  // the log passed the time asked for
  };

  explicit ImuLogFollower(GrowingLog& log) : log_(&log) {}

  // The samples stamped up to `t`, from what the log holds now (never waits).
  std::vector<ImuSample> take_until(double t);
  // At the end: reads on until the log passes `t` or `wait_s` went by, then every sample read
  // (nothing the logger wrote is left behind).
  Rest take_rest(double t, double wait_s);

  std::size_t samples_read() const { return samples_read_; }
  // Stamp of the newest sample read (-inf before the first).
  double end_s() const { return end_s_; }

 private:
  // Reads one more IMU sample into waiting_ if one is complete within timeout_s.
  bool read_one(double timeout_s);

  GrowingLog* log_;
  std::deque<ImuSample> waiting_;
  std::size_t samples_read_ = 0;
  double end_s_ = -1e300;
};

}  // namespace laserslam
