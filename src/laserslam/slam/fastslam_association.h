#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/landmark_ekf.h"

namespace laserslam {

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
