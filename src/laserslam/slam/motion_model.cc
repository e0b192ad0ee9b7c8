#include "laserslam/slam/motion_model.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void MotionModelOptions::validate() const {
  require_non_negative(translation_per_translation, "translation_per_translation");
  require_non_negative(translation_per_rotation_m_per_rad, "translation_per_rotation_m_per_rad");
  require_non_negative(rotation_per_translation_rad_per_m, "rotation_per_translation_rad_per_m");
  require_non_negative(rotation_per_rotation, "rotation_per_rotation");
  require_non_negative(lateral_fraction, "lateral_fraction");
  require_positive(min_translation_sigma_m, "min_translation_sigma_m");
  require_positive(min_rotation_sigma_rad, "min_rotation_sigma_rad");
}

MotionModel::MotionModel(const MotionModelOptions& options) : options_(options) {
  options_.validate();
}

Eigen::Vector3d MotionModel::sigmas(const Pose2& delta) const {
  const double dx = std::abs(delta.x());
  const double dy = std::abs(delta.y());
  const double dtheta = std::abs(delta.theta());
  const double srr = options_.translation_per_translation;
  const double lateral = options_.lateral_fraction * srr;
  const double from_rotation = options_.translation_per_rotation_m_per_rad * dtheta;
  return {std::max(options_.min_translation_sigma_m, srr * dx + lateral * dy + from_rotation),
          std::max(options_.min_translation_sigma_m, srr * dy + lateral * dx + from_rotation),
          std::max(options_.min_rotation_sigma_rad,
                   options_.rotation_per_rotation * dtheta +
                       options_.rotation_per_translation_rad_per_m * std::hypot(dx, dy))};
}

PoseGaussian MotionModel::predict(const Pose2& start, const Pose2& delta) const {
  const Eigen::Vector3d s = sigmas(delta);
  PoseGaussian result;
  result.mean = start * delta;
  const Eigen::Matrix2d rotation = start.rotation();
  result.covariance.setZero();
  result.covariance.topLeftCorner<2, 2>() =
      rotation * Eigen::Vector2d(s.x() * s.x(), s.y() * s.y()).asDiagonal() * rotation.transpose();
  result.covariance(2, 2) = s.z() * s.z();
  return result;
}

Pose2 MotionModel::sample(const Pose2& start, const Pose2& delta, Rng& rng) const {
  const Eigen::Vector3d s = sigmas(delta);
  const double nx = s.x() * standard_normal(rng);
  const double ny = s.y() * standard_normal(rng);
  const double ntheta = s.z() * standard_normal(rng);
  return start * Pose2(delta.x() + nx, delta.y() + ny, delta.theta() + ntheta);
}

}  // namespace laserslam
