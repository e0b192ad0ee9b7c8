#pragma once

#include <Eigen/Core>
#include <iosfwd>

namespace laserslam {

// A rigid motion of the plane, SE(2): rotation by `theta` (rad, kept in (-pi, pi]) then
// translation by (x, y). As a pose it is the base frame expressed in the map frame, so
// `pose * point_in_base` is the point in the map frame.
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x_m, double y_m, double theta_rad);
  Pose2(const Eigen::Vector2d& translation, double theta_rad);

  double x() const { return translation_.x(); }
  double y() const { return translation_.y(); }
  double theta() const { return theta_; }
  const Eigen::Vector2d& translation() const { return translation_; }
  Eigen::Matrix2d rotation() const;
  Eigen::Matrix3d matrix() const;  // homogeneous 3x3

  Pose2 inverse() const;
  Pose2 operator*(const Pose2& other) const;                      // composition (this ⊕ other)
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;  // transform a point

  // The motion that takes `from` to `to`, expressed in the frame of `from`: from⁻¹ · to.
  static Pose2 between(const Pose2& from, const Pose2& to);

  bool is_approx(const Pose2& other, double tolerance = 1e-9) const;

 private:
  Eigen::Vector2d translation_ = Eigen::Vector2d::Zero();
  double theta_ = 0.0;
};

std::ostream& operator<<(std::ostream& stream, const Pose2& pose);

// Linear interpolation of translation and shortest-arc interpolation of heading, t in [0, 1].
Pose2 interpolate(const Pose2& a, const Pose2& b, double t);

}  // namespace laserslam
