#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam {

// Where the laser could see at one scan, for FastSLAM's "expected but not observed" count: the
// field of view and, when `ranges_m` is given, how far each beam got (a landmark behind a nearer
// hit is occluded, not missed).
struct SensorView {
  Pose2 laser_offset;  // base → laser
  double angle_min_rad = -2.356;
  double angle_max_rad = 2.356;
  double angle_increment_rad = 0.0;  // of ranges_m
  double max_range_m = 18.0;
  std::vector<float> ranges_m;  // empty: no occlusion test

  // A no-return beam counts as seeing free space up to the scan's maximum range.
  static SensorView of(const LaserScan& scan);
  // Whether a landmark at `point` (map frame) would be seen from base pose `pose`: within the
  // field of view, closer than min(max_range_m, max_range_limit_m) − range_margin_m, and not
  // behind a beam that ended more than occlusion_margin_m nearer.
  bool sees(const Pose2& pose, const Eigen::Vector2d& point, double range_margin_m,
            double occlusion_margin_m, double max_range_limit_m) const;
};

// Landmarks extracted in the laser frame, moved to the base frame.
std::vector<Landmark> to_base_frame(const std::vector<Landmark>& in_laser,
                                    const Pose2& laser_offset);

}  // namespace laserslam
