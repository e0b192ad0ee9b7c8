#include "laserslam/perception/scan_projection.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

const char* height_class_name(HeightClass height_class) {
  switch (height_class) {
    case HeightClass::kGround:
      return "ground";
    case HeightClass::kLowObject:
      return "low_object";
    case HeightClass::kObstacle:
      return "obstacle";
  }
  return "?";
}

void HeightClassOptions::validate() const {
  require_non_negative(ground_margin_m, "ground_margin_m");
  require_non_negative(obstacle_margin_m, "obstacle_margin_m");
  require_non_negative(crossing_margin_m, "crossing_margin_m");
  require(ground_margin_m < 5.0, "ground_margin_m", "must be < 5 m");
  require(obstacle_margin_m < 5.0, "obstacle_margin_m", "must be < 5 m");
}

void ScanProjectionOptions::validate() const {
  validate_nested(height, "height");
  require_non_negative(no_return_clear_distance_m, "no_return_clear_distance_m");
}

HeightClass classify_height(double height_m, double laser_height_m,
                            const HeightClassOptions& options) {
  if (height_m < options.ground_margin_m) return HeightClass::kGround;
  if (height_m >= laser_height_m - options.obstacle_margin_m) return HeightClass::kObstacle;
  return HeightClass::kLowObject;
}

ProjectedGimbalScan project_scan(const LaserScan& scan, double tilt_rad,
                                 const Eigen::Isometry3d& map_from_laser, double ground_z_m,
                                 const ScanProjectionOptions& options) {
  ProjectedGimbalScan result;
  result.timestamp_s = scan.timestamp_s;
  result.tilt_rad = tilt_rad;
  result.origin_m = map_from_laser.translation();
  result.laser_height_m = result.origin_m.z() - ground_z_m;
  result.ground_z_m = ground_z_m;
  result.crossing_height_m = result.laser_height_m - options.height.crossing_margin_m;
  result.points.reserve(scan.size());
  const Eigen::Matrix3d rotation = map_from_laser.linear();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double angle = scan.angle(i);
    const Eigen::Vector3d direction =
        rotation * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    if (scan.is_hit(i)) {
      ProjectedPoint point;
      point.point_m = result.origin_m + static_cast<double>(scan.ranges_m[i]) * direction;
      point.height_m = point.point_m.z() - ground_z_m;
      point.height_class = classify_height(point.height_m, result.laser_height_m, options.height);
      result.points.push_back(point);
      continue;
    }
    double reach = options.no_return_clear_distance_m;
    if (reach <= 0.0) continue;
    // A beam going down meets the ground after laser_height / sin(depression).
    if (direction.z() < -1e-9) reach = std::min(reach, result.laser_height_m / -direction.z());
    if (reach > 0.0) result.free_ends_m.push_back(result.origin_m + reach * direction);
  }
  return result;
}

}  // namespace laserslam
