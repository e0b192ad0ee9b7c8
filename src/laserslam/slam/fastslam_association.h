#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/slam/fastslam.h"

namespace laserslam {

// The FastSLAM measurement model: a landmark m seen from base pose x = (t, θ) at
// h(x, m) = R(θ)ᵀ (m − t), in the base frame.
Eigen::Vector2d predict_observation(const Pose2& pose, const Eigen::Vector2d& landmark);
Eigen::Matrix2d observation_landmark_jacobian(const Pose2& pose);  // ∂h/∂m = R(θ)ᵀ
Eigen::Matrix<double, 2, 3> observation_pose_jacobian(const Pose2& pose,
                                                      const Eigen::Vector2d& landmark);

// Log of the Gaussian density N(innovation; 0, covariance).
double gaussian_log_likelihood(const Eigen::Vector2d& innovation,
                               const Eigen::Matrix2d& covariance);

struct AssociationSettings {
  FastSlamAssociation method = FastSlamAssociation::kMaximumLikelihood;
  double location_gate_m = 0.6;
  double mahalanobis_gate = 3.0;
};

// For each observation (base frame) the index of its landmark in `landmarks`, or nullopt for a
// new one. One-to-one: candidate pairs are taken greedily, best first (nearest for kLocation,
// most likely for kMaximumLikelihood), so two observations never update one landmark.
// `pose_covariance` widens the ML innovation (FastSLAM 2.0 associates before sampling the pose).
std::vector<std::optional<std::size_t>> associate_observations(
    const Pose2& pose, const Eigen::Matrix3d& pose_covariance,
    const std::vector<Landmark>& observations, const PersistentArray<LandmarkEstimate>& landmarks,
    const AssociationSettings& settings);

}  // namespace laserslam
