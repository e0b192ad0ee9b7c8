#pragma once

#include <Eigen/Core>
#include <vector>

namespace laserslam {

// A planar path through waypoints whose corners are rounded, parameterised by arc length: what
// a person or a vehicle actually walks or drives when told to go through a sequence of points
// without stopping. In a corner the heading follows a smoothstep in arc length, so curvature
// (and with it the turn rate and the centripetal acceleration an IMU feels) rises from zero and
// falls back to zero instead of jumping as on a circular arc.
class SmoothPath {
 public:
  // The tightest radius of curvature in a corner is min_turn_radius_m, or less where the
  // adjacent segments are too short to fit the turn.
  SmoothPath(const std::vector<Eigen::Vector2d>& waypoints, double min_turn_radius_m);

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
    double turn;                           // total heading change; 0 for a straight line
    std::vector<Eigen::Vector2d> samples;  // positions every length / (samples - 1) of a turn
  };
  const Piece& piece_at(double s) const;
  static double turn_heading(const Piece& p, double local);
  static Eigen::Vector2d integrate(const Piece& p, double from, double to);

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
