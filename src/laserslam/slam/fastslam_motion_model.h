#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>
#include <utility>

#include "laserslam/common/random.h"
#include "laserslam/geometry/pose2.h"

namespace laserslam {

enum class FastSlamMotionModelKind {
  // The wheelchair paper's model: the platform travels a distance d and turns by Δθ; both are
  // perturbed with noise proportional to the motion (σ_d = α1·|d|, σ_θ = α2·|Δθ|).
  kDistanceHeading,
  // The odometry model of Thrun, Burgard and Fox (Probabilistic Robotics, Table 5.6): rotate,
  // translate, rotate, each with noise from α1..α4.
  kOdometry,
};

inline constexpr std::array<std::pair<FastSlamMotionModelKind, std::string_view>, 2> enum_names(
    FastSlamMotionModelKind) {
  return {{{FastSlamMotionModelKind::kDistanceHeading, "distance_heading"},
           {FastSlamMotionModelKind::kOdometry, "odometry"}}};
}

struct FastSlamMotionOptions {
  FastSlamMotionModelKind model = FastSlamMotionModelKind::kDistanceHeading;
  // Distance-heading model. α1 and α2 are the paper's; heading_noise_per_m adds heading noise
  // while driving straight (wheel slip), which the paper's two terms cannot express: with it at
  // 0 a straight run keeps every particle's heading and the filter cannot absorb a heading drift.
  double alpha1_distance_per_m = 0.05;   // σ_d / |d|
  double alpha2_heading_per_rad = 0.05;  // σ_θ / |Δθ|
  double heading_noise_per_m = 0.02;     // rad of σ_θ per metre driven
  // Sideways slip (σ across the direction of travel per metre). 0 keeps the paper's two noise
  // terms; then the model's covariance has rank 2 (position and heading move together).
  double lateral_noise_per_m = 0.0;
  // Odometry model (Thrun's α1..α4): rotation noise from rotation and from translation,
  // translation noise from translation and from rotation.
  double rotation_per_rotation = 0.05;
  double rotation_per_translation = 0.02;  // rad/m
  double translation_per_translation = 0.05;
  double translation_per_rotation = 0.01;  // m/rad

  template <typename Visitor>
  void visit(Visitor& v) {
    v("model", model);
    v("alpha1_distance_per_m", alpha1_distance_per_m);
    v("alpha2_heading_per_rad", alpha2_heading_per_rad);
    v("heading_noise_per_m", heading_noise_per_m);
    v("lateral_noise_per_m", lateral_noise_per_m);
    v("rotation_per_rotation", rotation_per_rotation);
    v("rotation_per_translation", rotation_per_translation);
    v("translation_per_translation", translation_per_translation);
    v("translation_per_rotation", translation_per_rotation);
  }
  void validate() const;
};

// Samples and linearises the motion between two odometry readings, given as the pose change
// `odometry_delta` in the frame of the first reading (Pose2::between(previous, current)).
class FastSlamMotionModel {
 public:
  explicit FastSlamMotionModel(FastSlamMotionOptions options = {});

  // A pose drawn from p(x_t | x_{t-1}, u_t).
  Pose2 sample(const Pose2& pose, const Pose2& odometry_delta, Rng& rng) const;
  // The noise-free prediction (the mean of the motion model).
  Pose2 predict(const Pose2& pose, const Pose2& odometry_delta) const;
  // First-order covariance of the predicted pose (x, y, θ in the map frame), for the FastSLAM 2.0
  // proposal.
  Eigen::Matrix3d covariance(const Pose2& pose, const Pose2& odometry_delta) const;

 private:
  FastSlamMotionOptions options_;
};

}  // namespace laserslam
