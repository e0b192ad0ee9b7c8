#include "laserslam/matching/scan_points.h"

#include "laserslam/common/validate.h"

namespace laserslam {

void ScanPointsOptions::validate() const {
  require_positive(max_range_m, "max_range_m");
  require_non_negative(min_spacing_m, "min_spacing_m");
}

std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const ScanPointsOptions& options) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.size());
  const double min_spacing_squared = options.min_spacing_m * options.min_spacing_m;
  Eigen::Vector2d last_kept(1e300, 1e300);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.is_hit(i) || scan.ranges_m[i] > options.max_range_m) continue;
    const Eigen::Vector2d point = scan.point(i);
    if ((point - last_kept).squaredNorm() < min_spacing_squared) continue;
    last_kept = point;
    points.push_back(scan.laser_offset * point);
  }
  return points;
}

}  // namespace laserslam
