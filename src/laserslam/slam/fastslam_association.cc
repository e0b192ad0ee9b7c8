#include "laserslam/slam/fastslam_association.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace laserslam {

std::vector<std::optional<std::size_t>> associate_observations(
    const Pose2& pose, const Eigen::Matrix3d& pose_covariance,
    const std::vector<Landmark>& observations, const PersistentArray<LandmarkEstimate>& landmarks,
    const AssociationSettings& settings) {
  struct Pair {
    double cost;
    std::size_t observation;
    std::size_t landmark;
  };
  std::vector<Pair> pairs;
  std::vector<Eigen::Vector2d> in_map(observations.size());
  double reach = 0.0;  // no landmark further than this from the pose can match
  for (std::size_t i = 0; i < observations.size(); ++i) {
    in_map[i] = pose * observations[i].position_m;
    reach = std::max(reach, observations[i].position_m.norm());
  }
  const Eigen::Matrix2d h_m = observation_landmark_jacobian(pose);
  const double gate2 = settings.mahalanobis_gate * settings.mahalanobis_gate;
  const double coarse_gate = settings.method == FastSlamAssociation::kLocation
                                 ? settings.location_gate_m
                                 : 5.0;  // metres; the Mahalanobis gate decides below
  landmarks.for_each([&](std::size_t j, const LandmarkEstimate& landmark) {
    if (!landmark.alive) return;
    if ((landmark.mean - pose.translation()).norm() > reach + coarse_gate) return;
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (observations[i].kind != landmark.kind) continue;
      if (settings.method == FastSlamAssociation::kLocation) {
        const double distance = (in_map[i] - landmark.mean).norm();
        if (distance <= settings.location_gate_m) pairs.push_back({distance, i, j});
        continue;
      }
      const Eigen::Vector2d innovation =
          observations[i].position_m - predict_observation(pose, landmark.mean);
      const Eigen::Matrix<double, 2, 3> h_x = observation_pose_jacobian(pose, landmark.mean);
      const Eigen::Matrix2d covariance = h_m * landmark.covariance * h_m.transpose() +
                                         observations[i].covariance +
                                         h_x * pose_covariance * h_x.transpose();
      const double distance2 = innovation.dot(covariance.inverse() * innovation);
      if (distance2 > gate2) continue;
      pairs.push_back({-gaussian_log_likelihood(innovation, covariance), i, j});
    }
  });
  // Best pairs first; ties by index, so the result does not depend on the visiting order.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.observation != b.observation) return a.observation < b.observation;
    return a.landmark < b.landmark;
  });
  std::vector<std::optional<std::size_t>> result(observations.size());
  std::vector<bool> landmark_taken(landmarks.size(), false);
  for (const Pair& pair : pairs) {
    if (result[pair.observation] || landmark_taken[pair.landmark]) continue;
    result[pair.observation] = pair.landmark;
    landmark_taken[pair.landmark] = true;
  }
  return result;
}

}  // namespace laserslam
