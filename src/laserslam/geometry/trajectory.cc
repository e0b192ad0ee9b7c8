#include "laserslam/geometry/trajectory.h"

#include <algorithm>

namespace laserslam {

std::optional<Pose2> pose_at(const Trajectory& trajectory, double timestamp_s, double tolerance_s) {
  if (trajectory.empty()) return std::nullopt;
  if (timestamp_s < trajectory.front().timestamp_s - tolerance_s ||
      timestamp_s > trajectory.back().timestamp_s + tolerance_s) {
    return std::nullopt;
  }
  const auto after =
      std::lower_bound(trajectory.begin(), trajectory.end(), timestamp_s,
                       [](const StampedPose2& pose, double t) { return pose.timestamp_s < t; });
  if (after == trajectory.begin()) return after->pose;
  if (after == trajectory.end()) return trajectory.back().pose;
  const auto before = after - 1;
  const double span = after->timestamp_s - before->timestamp_s;
  if (span <= 0.0) return after->pose;
  return interpolate(before->pose, after->pose, (timestamp_s - before->timestamp_s) / span);
}

double path_length_m(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    length += (trajectory[i].pose.translation() - trajectory[i - 1].pose.translation()).norm();
  }
  return length;
}

}  // namespace laserslam
