#include "laserslam/devices/scan_resampling.h"

#include <cmath>

namespace laserslam {

long nearest_beam(const LaserScan& scan, double angle_rad) {
  if (scan.size() == 0 || scan.angle_increment_rad <= 0.0) return -1;
  const double index = (angle_rad - scan.angle_min_rad) / scan.angle_increment_rad;
  const long nearest = std::lround(index);
  if (nearest < 0 || nearest >= static_cast<long>(scan.size())) return -1;
  return nearest;
}

}  // namespace laserslam
