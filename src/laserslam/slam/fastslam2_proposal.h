#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/slam/landmark_ekf.h"

namespace laserslam {

// An observation (base frame) and the landmark it was associated with.
struct MatchedObservation {
  const Landmark* observation = nullptr;
  const LandmarkEstimate* landmark = nullptr;
};

// FastSLAM 2.0's proposal for one particle (Montemerlo et al. 2003): the Gaussian the new pose
// is drawn from, and the particle's importance weight.
struct LandmarkPoseProposal {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // x, y, θ
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // Σ log N(z; ĥ, L) over the matched observations, each under the prior prediction (eq. 22).
  double log_weight = 0.0;
};

// The MAP pose under the motion prior N(predicted, prior) and all matched observations, found by
// Gauss-Newton (an iterated EKF, at most 5 steps): a single linearisation at the predicted pose
// is poor when the prior's heading doubt is large, and sequential updates freeze the covariance
// before the mean has converged. `matched` must not be empty.
LandmarkPoseProposal landmark_pose_proposal(const Pose2& predicted, const Eigen::Matrix3d& prior,
                                            const std::vector<MatchedObservation>& matched);

}  // namespace laserslam
