#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "laserslam/sensors/imu_sample.h"

namespace laserslam {

// A time-ordered IMU stream with orientation look-up at any time inside it (slerp between the
// two neighbouring samples). Samples must be added in strictly increasing time.
class ImuTrack {
 public:
  // Returns false (and ignores the sample) if it is not later than the last one.
  bool add(const ImuSample& sample);

  bool empty() const { return samples_.empty(); }
  const std::vector<ImuSample>& samples() const { return samples_; }
  double first_time_s() const { return samples_.front().timestamp_s; }
  double last_time_s() const { return samples_.back().timestamp_s; }

  // Orientation (sensor → world) at `timestamp_s`; nullopt outside the stream (beyond
  // `tolerance_s` of either end), or when the samples carry no orientation.
  std::optional<Eigen::Quaterniond> orientation_at(double timestamp_s,
                                                   double tolerance_s = 0.05) const;

 private:
  std::vector<ImuSample> samples_;
};

}  // namespace laserslam
