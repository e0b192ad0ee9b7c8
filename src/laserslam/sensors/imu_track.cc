#include "laserslam/sensors/imu_track.h"

#include <algorithm>

namespace laserslam {

bool ImuTrack::add(const ImuSample& sample) {
  if (!samples_.empty() && !(sample.timestamp_s > samples_.back().timestamp_s)) return false;
  samples_.push_back(sample);
  return true;
}

std::optional<Eigen::Quaterniond> ImuTrack::orientation_at(double timestamp_s,
                                                           double tolerance_s) const {
  if (samples_.empty() || timestamp_s < first_time_s() - tolerance_s ||
      timestamp_s > last_time_s() + tolerance_s) {
    return std::nullopt;
  }
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), timestamp_s,
                       [](const ImuSample& sample, double t) { return sample.timestamp_s < t; });
  if (after == samples_.begin()) return after->orientation;
  if (after == samples_.end()) return samples_.back().orientation;
  const auto before = after - 1;
  if (!before->orientation || !after->orientation) return std::nullopt;
  const double t = (timestamp_s - before->timestamp_s) / (after->timestamp_s - before->timestamp_s);
  return before->orientation->slerp(t, *after->orientation);
}

}  // namespace laserslam
