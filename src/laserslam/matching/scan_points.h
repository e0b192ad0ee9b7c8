#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

struct ScanPointsOptions {
  // Hits farther than this are not matched (their angular error spreads them most).
  double max_range_m = 30.0;
  // Consecutive points closer than this are thinned out, so that a wall next to the sensor does
  // not outvote the rest of the scan (and matching costs less).
  double min_spacing_m = 0.1;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("max_range_m", max_range_m);
    v("min_spacing_m", min_spacing_m);
  }
  void validate() const;
};

// The end points a scan matcher aligns: hits up to max_range_m, thinned, in the base frame
// (LaserScan::laser_offset applied), so that a matched pose is the base pose.
std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const ScanPointsOptions& options);

}  // namespace laserslam
