#include "laserslam/slam/sensor_view.h"

#include <algorithm>
#include <cmath>

namespace laserslam {

SensorView SensorView::of(const LaserScan& scan) {
  SensorView view;
  view.laser_offset = scan.laser_offset;
  view.angle_min_rad = scan.angle_min_rad;
  view.angle_max_rad = scan.angle_max_rad();
  view.angle_increment_rad = scan.angle_increment_rad;
  view.max_range_m = scan.range_max_m;
  view.ranges_m = scan.ranges_m;
  for (float& range : view.ranges_m) {
    if (!is_hit_range(range, scan.range_min_m, scan.range_max_m)) {
      range = static_cast<float>(scan.range_max_m);  // a no-return saw free space
    }
  }
  return view;
}

bool SensorView::sees(const Pose2& pose, const Eigen::Vector2d& point, double range_margin_m,
                      double occlusion_margin_m, double max_range_limit_m) const {
  const Eigen::Vector2d in_laser = (pose * laser_offset).inverse() * point;
  const double range = in_laser.norm();
  if (range > std::min(max_range_m, max_range_limit_m) - range_margin_m || range < 0.3)
    return false;
  const double bearing = std::atan2(in_laser.y(), in_laser.x());
  if (bearing < angle_min_rad || bearing > angle_max_rad) return false;
  if (ranges_m.empty() || !(angle_increment_rad > 0.0)) return true;
  // Occluded when the beams around the bearing ended well before the landmark.
  const auto beam = static_cast<long>(std::lround((bearing - angle_min_rad) / angle_increment_rad));
  for (long b = beam - 1; b <= beam + 1; ++b) {
    if (b < 0 || b >= static_cast<long>(ranges_m.size())) continue;
    if (ranges_m[static_cast<std::size_t>(b)] < range - occlusion_margin_m) return false;
  }
  return true;
}

std::vector<Landmark> to_base_frame(const std::vector<Landmark>& in_laser,
                                    const Pose2& laser_offset) {
  std::vector<Landmark> in_base = in_laser;
  const Eigen::Matrix2d rotation = laser_offset.rotation();
  for (Landmark& landmark : in_base) {
    landmark.position_m = laser_offset * landmark.position_m;
    landmark.covariance = rotation * landmark.covariance * rotation.transpose();
  }
  return in_base;
}

}  // namespace laserslam
