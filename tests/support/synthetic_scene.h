#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/geometry/pose2.h"
#include "laserslam/sensors/laser_scan.h"

namespace laserslam::testing {

// A flat 2D world of wall segments and round poles for unit tests that need laser scans with
// known geometry (the full simulator lives in src/laserslam/sim).
struct LaserSpec {
  double fov_deg = 270.0;
  double increment_deg = 0.5;
  double range_max_m = 18.0;
  double range_noise_m = 0.01;

  static LaserSpec lms100() { return {}; }
};

class SyntheticScene {
 public:
  void add_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  // Polyline through `points`; `closed` joins the last point to the first.
  void add_polyline(const std::vector<Eigen::Vector2d>& points, bool closed);
  void add_box(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner);
  void add_circle(const Eigen::Vector2d& center, double radius_m);

  // Distance along the ray to the first surface, or nullopt within `max_range_m`.
  std::optional<double> cast(const Eigen::Vector2d& origin, double angle_rad,
                             double max_range_m) const;
  // A scan from a laser at `laser_pose` (map frame), Gaussian range noise drawn from `rng`;
  // beams without a hit read range_max (a no-return).
  LaserScan scan(const Pose2& laser_pose, const LaserSpec& spec, Rng& rng,
                 double timestamp_s = 0.0) const;
  // Whether a disc of `radius_m` at `center` touches any wall or pole.
  bool collides(const Eigen::Vector2d& center, double radius_m) const;
  double clearance(const Eigen::Vector2d& point) const;  // distance to the nearest surface

  struct Segment {
    Eigen::Vector2d a;
    Eigen::Vector2d b;
  };
  struct Circle {
    Eigen::Vector2d center;
    double radius_m;
  };
  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Circle>& circles() const { return circles_; }

 private:
  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
};

}  // namespace laserslam::testing
