#include "laserslam/slam/fastslam_motion_model.h"

#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {

void FastSlamMotionOptions::validate() const {
  require_in_range(alpha1_distance_per_m, 0.0, 10.0, "alpha1_distance_per_m");
  require_in_range(alpha2_heading_per_rad, 0.0, 10.0, "alpha2_heading_per_rad");
  require_in_range(heading_noise_per_m, 0.0, 10.0, "heading_noise_per_m");
  require_in_range(lateral_noise_per_m, 0.0, 10.0, "lateral_noise_per_m");
  require_in_range(rotation_per_rotation, 0.0, 10.0, "rotation_per_rotation");
  require_in_range(rotation_per_translation, 0.0, 10.0, "rotation_per_translation");
  require_in_range(translation_per_translation, 0.0, 10.0, "translation_per_translation");
  require_in_range(translation_per_rotation, 0.0, 10.0, "translation_per_rotation");
}

FastSlamMotionModel::FastSlamMotionModel(FastSlamMotionOptions options) : options_(options) {
  options_.validate();
}

namespace {

// The odometry increment as rotate (rot1), translate (trans), rotate (rot2). A pure rotation
// has no direction of travel: rot1 = 0 then.
struct RotateTranslateRotate {
  double rot1 = 0.0;
  double trans = 0.0;
  double rot2 = 0.0;
};

RotateTranslateRotate decompose(const Pose2& delta) {
  RotateTranslateRotate u;
  u.trans = delta.translation().norm();
  u.rot1 = u.trans > 1e-6 ? std::atan2(delta.y(), delta.x()) : 0.0;
  // Travel backwards (a wheelchair reversing) is a negative translation, not a half turn.
  if (std::abs(u.rot1) > std::numbers::pi / 2.0) {
    u.rot1 = normalize_angle(u.rot1 + std::numbers::pi);
    u.trans = -u.trans;
  }
  u.rot2 = normalize_angle(delta.theta() - u.rot1);
  return u;
}

Pose2 apply(const Pose2& pose, const RotateTranslateRotate& u) {
  const double heading = pose.theta() + u.rot1;
  return {pose.x() + u.trans * std::cos(heading), pose.y() + u.trans * std::sin(heading),
          normalize_angle(pose.theta() + u.rot1 + u.rot2)};
}

// Distance-heading: d along the mean heading of the step (θ + Δθ/2), `lateral` across it, then
// the full turn.
Pose2 apply_distance_heading(const Pose2& pose, double distance, double turn,
                             double lateral = 0.0) {
  const double heading = pose.theta() + turn / 2.0;
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return {pose.x() + distance * c - lateral * s, pose.y() + distance * s + lateral * c,
          normalize_angle(pose.theta() + turn)};
}

double signed_distance(const Pose2& delta) {
  // Distance with the sign of the motion along the base's x axis (reversing is negative).
  const double d = delta.translation().norm();
  return delta.x() >= 0.0 ? d : -d;
}

}  // namespace

Pose2 FastSlamMotionModel::predict(const Pose2& pose, const Pose2& delta) const {
  if (options_.model == FastSlamMotionModelKind::kDistanceHeading) {
    return apply_distance_heading(pose, signed_distance(delta), delta.theta());
  }
  return apply(pose, decompose(delta));
}

Pose2 FastSlamMotionModel::sample(const Pose2& pose, const Pose2& delta, Rng& rng) const {
  const FastSlamMotionOptions& o = options_;
  if (o.model == FastSlamMotionModelKind::kDistanceHeading) {
    const double d = signed_distance(delta);
    const double turn = delta.theta();
    const double sigma_d = o.alpha1_distance_per_m * std::abs(d);
    const double sigma_turn =
        o.alpha2_heading_per_rad * std::abs(turn) + o.heading_noise_per_m * std::abs(d);
    const double noisy_d = d + sigma_d * standard_normal(rng);
    const double noisy_turn = turn + sigma_turn * standard_normal(rng);
    const double lateral = o.lateral_noise_per_m > 0.0
                               ? o.lateral_noise_per_m * std::abs(d) * standard_normal(rng)
                               : 0.0;
    return apply_distance_heading(pose, noisy_d, noisy_turn, lateral);
  }
  RotateTranslateRotate u = decompose(delta);
  const double rot1 = std::abs(normalize_angle(u.rot1));
  const double rot2 = std::abs(u.rot2);
  const double trans = std::abs(u.trans);
  const double n1 = standard_normal(rng);
  const double n2 = standard_normal(rng);
  const double n3 = standard_normal(rng);
  u.rot1 += (o.rotation_per_rotation * rot1 + o.rotation_per_translation * trans) * n1;
  u.trans +=
      (o.translation_per_translation * trans + o.translation_per_rotation * (rot1 + rot2)) * n2;
  u.rot2 += (o.rotation_per_rotation * rot2 + o.rotation_per_translation * trans) * n3;
  return apply(pose, u);
}

Eigen::Matrix3d FastSlamMotionModel::covariance(const Pose2& pose, const Pose2& delta) const {
  const FastSlamMotionOptions& o = options_;
  // Numerical Jacobian of the pose update with respect to the noise terms (small, smooth).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  const auto add = [&](const auto& perturbed, double sigma) {
    if (sigma <= 0.0) return;
    const double h = 1e-6;
    const Pose2 plus = perturbed(h);
    const Pose2 minus = perturbed(-h);
    const Eigen::Vector3d column((plus.x() - minus.x()) / (2 * h), (plus.y() - minus.y()) / (2 * h),
                                 normalize_angle(plus.theta() - minus.theta()) / (2 * h));
    covariance += sigma * sigma * column * column.transpose();
  };
  if (o.model == FastSlamMotionModelKind::kDistanceHeading) {
    const double d = signed_distance(delta);
    const double turn = delta.theta();
    add([&](double e) { return apply_distance_heading(pose, d + e, turn); },
        o.alpha1_distance_per_m * std::abs(d));
    add([&](double e) { return apply_distance_heading(pose, d, turn + e); },
        o.alpha2_heading_per_rad * std::abs(turn) + o.heading_noise_per_m * std::abs(d));
    add([&](double e) { return apply_distance_heading(pose, d, turn, e); },
        o.lateral_noise_per_m * std::abs(d));
  } else {
    const RotateTranslateRotate u = decompose(delta);
    const double rot1 = std::abs(u.rot1);
    const double rot2 = std::abs(u.rot2);
    const double trans = std::abs(u.trans);
    add(
        [&](double e) {
          return apply(pose, {u.rot1 + e, u.trans, u.rot2});
        },
        o.rotation_per_rotation * rot1 + o.rotation_per_translation * trans);
    add(
        [&](double e) {
          return apply(pose, {u.rot1, u.trans + e, u.rot2});
        },
        o.translation_per_translation * trans + o.translation_per_rotation * (rot1 + rot2));
    add(
        [&](double e) {
          return apply(pose, {u.rot1, u.trans, u.rot2 + e});
        },
        o.rotation_per_rotation * rot2 + o.rotation_per_translation * trans);
  }
  return covariance;
}

}  // namespace laserslam
