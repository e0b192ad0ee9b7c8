#pragma once

#include <Eigen/Core>

#include "laserslam/geometry/pose2.h"
#include "laserslam/landmarks/landmark.h"

namespace laserslam {

// One landmark's EKF in one FastSLAM particle (map frame), with the counts that decide whether
// it is kept.
struct LandmarkEstimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  LandmarkKind kind = LandmarkKind::kCorner;
  int hits = 0;
  int misses = 0;
  bool alive = true;
};

// The FastSLAM measurement model: a landmark m seen from base pose x = (t, θ) at
// h(x, m) = R(θ)ᵀ (m − t), in the base frame.
Eigen::Vector2d predict_observation(const Pose2& pose, const Eigen::Vector2d& landmark);
Eigen::Matrix2d observation_landmark_jacobian(const Pose2& pose);  // ∂h/∂m = R(θ)ᵀ
Eigen::Matrix<double, 2, 3> observation_pose_jacobian(const Pose2& pose,
                                                      const Eigen::Vector2d& landmark);

// Log of the Gaussian density N(innovation; 0, covariance).
double gaussian_log_likelihood(const Eigen::Vector2d& innovation,
                               const Eigen::Matrix2d& covariance);

// A landmark first seen from `pose`: the observation moved to the map frame (hits = 1).
LandmarkEstimate initialize_landmark(const Pose2& pose, const Landmark& observation);

// The landmark after the Kalman update with an observation made from `pose` (Joseph form: keeps
// the covariance symmetric positive definite). Counts are left to the caller.
LandmarkEstimate update_landmark(const LandmarkEstimate& landmark, const Pose2& pose,
                                 const Landmark& observation);

// log p0 of FastSLAM: the likelihood of an observation at the edge of a Mahalanobis gate, the
// weight of an observation that starts a new landmark.
double new_landmark_log_likelihood(const Landmark& observation, double mahalanobis_gate);

}  // namespace laserslam
