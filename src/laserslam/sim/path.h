#pragma once

#include <Eigen/Core>
#include <vector>

namespace laserslam {

// A planar path through waypoints whose corners are rounded by circular arcs (tangent
// continuous), parameterised by arc length: what a person or a vehicle actually walks or drives
// when told to go through a sequence of points without stopping.
class SmoothPath {
 public:
  // Each corner's arc has radius corner_radius_m, or less where the adjacent segments are short.
  SmoothPath(const std::vector<Eigen::Vector2d>& waypoints, double corner_radius_m);

  double length_m() const { return length_m_; }
  Eigen::Vector2d position(double s_m) const;
  double heading(double s_m) const;  // rad, direction of travel
  double start_heading() const { return heading(0.0); }
  double end_heading() const { return heading(length_m_); }

 private:
  struct Piece {
    double s0;
    double length;
    Eigen::Vector2d start;
    double heading0;
    double radius;  // 0 for a straight line
    double turn_sign;
    Eigen::Vector2d center;
  };
  const Piece& piece_at(double s) const;

  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
};

// Distance along a path over time for a walk or drive that starts and ends at rest: speed rises
// along a half cosine for ramp_time_s, cruises, and falls again (no jerk spikes at the ends).
class SpeedProfile {
 public:
  SpeedProfile(double length_m, double cruise_speed_mps, double ramp_time_s);

  double duration_s() const { return duration_s_; }
  double cruise_speed_mps() const { return speed_; }
  double distance(double t_s) const;
  double speed(double t_s) const;

 private:
  double length_;
  double speed_;
  double ramp_;
  double duration_s_;
};

}  // namespace laserslam
