#include "laserslam/grid/range_data.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void RangeDataOptions::validate() const {
  require_positive(max_usable_range_m, "max_usable_range_m");
  require_non_negative(no_return_clear_distance_m, "no_return_clear_distance_m");
}

RangeData make_range_data(const LaserScan& scan, const Pose2& laser_pose,
                          const RangeDataOptions& options) {
  RangeData data;
  data.origin = laser_pose.translation();
  data.hits.reserve(scan.size());
  const Eigen::Matrix2d rotation = laser_pose.rotation();
  const double clear_distance =
      std::min(options.no_return_clear_distance_m, options.max_usable_range_m);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double angle = scan.angle(i);
    const Eigen::Vector2d direction = rotation * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    if (scan.is_hit(i)) {
      const double range = scan.ranges_m[i];
      if (range <= options.max_usable_range_m) {
        data.hits.push_back(data.origin + range * direction);
      } else {
        data.misses.push_back(data.origin + options.max_usable_range_m * direction);
      }
    } else if (clear_distance > 0.0) {
      data.misses.push_back(data.origin + clear_distance * direction);
    }
  }
  return data;
}

}  // namespace laserslam
