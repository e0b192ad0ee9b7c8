#pragma once

// Landmarks with isotropic covariances, as the slam tests build them.
#include <Eigen/Core>

#include "laserslam/landmarks/landmark.h"
#include "laserslam/slam/landmark_ekf.h"

namespace laserslam::testing {

// A landmark observed at `position_m` (base frame), sigma_m in every direction.
inline Landmark observation(const Eigen::Vector2d& position_m, double sigma_m) {
  Landmark l;
  l.position_m = position_m;
  l.covariance = Eigen::Matrix2d::Identity() * sigma_m * sigma_m;
  return l;
}

// A landmark's EKF at `mean_m` (map frame), sigma_m in every direction.
inline LandmarkEstimate estimate(const Eigen::Vector2d& mean_m, double sigma_m,
                                 LandmarkKind kind = LandmarkKind::kCorner) {
  LandmarkEstimate e;
  e.mean = mean_m;
  e.covariance = Eigen::Matrix2d::Identity() * sigma_m * sigma_m;
  e.kind = kind;
  return e;
}

}  // namespace laserslam::testing
