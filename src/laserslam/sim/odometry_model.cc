#include "laserslam/sim/odometry_model.h"

#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void OdometryModelOptions::validate() const {
  require_positive(rate_hz, "rate_hz");
  require(rate_hz <= 1000.0, "rate_hz", "must be <= 1000");
  require_non_negative(translation_noise_m_per_sqrt_m, "translation_noise_m_per_sqrt_m");
  require_non_negative(rotation_noise_rad_per_sqrt_m, "rotation_noise_rad_per_sqrt_m");
  require_non_negative(rotation_noise_rad_per_sqrt_rad, "rotation_noise_rad_per_sqrt_rad");
  require_in_range(translation_scale_error, -0.5, 0.5, "translation_scale_error");
  require_in_range(rotation_scale_error, -0.5, 0.5, "rotation_scale_error");
}

OdometrySimulator::OdometrySimulator(const OdometryModelOptions& options, Rng rng,
                                     const Pose2& initial_true_pose)
    : options_(options), rng_(std::move(rng)), last_true_pose_(initial_true_pose) {
  options_.validate();
}

Odometry OdometrySimulator::update(double t, const Pose2& true_pose) {
  const Pose2 delta = Pose2::between(last_true_pose_, true_pose);
  const double distance = delta.translation().norm();
  const double turn = delta.theta();
  const double noise_d = standard_normal(rng_);
  const double noise_a = standard_normal(rng_);
  const double measured_distance =
      distance * (1.0 + options_.translation_scale_error) +
      options_.translation_noise_m_per_sqrt_m * std::sqrt(distance) * noise_d;
  const double turn_sigma = std::sqrt(
      options_.rotation_noise_rad_per_sqrt_m * options_.rotation_noise_rad_per_sqrt_m * distance +
      options_.rotation_noise_rad_per_sqrt_rad * options_.rotation_noise_rad_per_sqrt_rad *
          std::abs(turn));
  const double measured_turn = turn * (1.0 + options_.rotation_scale_error) + turn_sigma * noise_a;
  // The direction of travel in the start frame shifts by half the extra turn (mid-point rule).
  const double direction = distance > 0.0 ? std::atan2(delta.y(), delta.x()) : 0.0;
  const double measured_direction = direction + 0.5 * (measured_turn - turn);
  const Pose2 measured(measured_distance * std::cos(measured_direction),
                       measured_distance * std::sin(measured_direction), measured_turn);
  odometry_pose_ = odometry_pose_ * measured;
  last_true_pose_ = true_pose;

  Odometry odometry;
  odometry.timestamp_s = t;
  odometry.pose = odometry_pose_;
  const double dt = started_ ? t - last_time_s_ : 0.0;
  if (dt > 0.0) {
    const bool backwards = std::abs(direction) > 0.5 * std::numbers::pi && distance > 0.0;
    odometry.translational_velocity_mps = (backwards ? -1.0 : 1.0) * measured_distance / dt;
    odometry.rotational_velocity_radps = measured_turn / dt;
  }
  started_ = true;
  last_time_s_ = t;
  return odometry;
}

}  // namespace laserslam
