#include "laserslam/slam/fastslam2_proposal.h"

#include <Eigen/LU>
#include <cmath>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

// Weight: each observation under the prior prediction (Montemerlo et al. 2003, eq. 22).
double proposal_log_weight(const Pose2& predicted, const Eigen::Matrix3d& prior,
                           const std::vector<MatchedObservation>& matched) {
  double log_weight = 0.0;
  for (const MatchedObservation& match : matched) {
    const LandmarkEstimate& landmark = *match.landmark;
    const Eigen::Matrix<double, 2, 3> h_x = observation_pose_jacobian(predicted, landmark.mean);
    const Eigen::Matrix2d h_m = observation_landmark_jacobian(predicted);
    const Eigen::Matrix2d l = h_x * prior * h_x.transpose() +
                              h_m * landmark.covariance * h_m.transpose() +
                              match.observation->covariance;
    log_weight += gaussian_log_likelihood(
        match.observation->position_m - predict_observation(predicted, landmark.mean), l);
  }
  return log_weight;
}

}  // namespace

LandmarkPoseProposal landmark_pose_proposal(const Pose2& predicted, const Eigen::Matrix3d& prior,
                                            const std::vector<MatchedObservation>& matched) {
  const Eigen::Vector3d prior_mean(predicted.x(), predicted.y(), predicted.theta());
  LandmarkPoseProposal proposal;
  proposal.mean = prior_mean;
  proposal.covariance = prior;
  const Eigen::Matrix3d prior_information = (prior + Eigen::Matrix3d::Identity() * 1e-12).inverse();
  Eigen::Vector3d& mean = proposal.mean;
  for (int iteration = 0; !matched.empty() && iteration < 5; ++iteration) {
    const Pose2 at(mean.x(), mean.y(), mean.z());
    Eigen::Matrix3d information = prior_information;
    Eigen::Vector3d gradient = prior_information * (prior_mean - mean);
    gradient.z() = prior_information.row(2).dot(
        Eigen::Vector3d(prior_mean.x() - mean.x(), prior_mean.y() - mean.y(),
                        normalize_angle(prior_mean.z() - mean.z())));
    for (const MatchedObservation& match : matched) {
      const LandmarkEstimate& landmark = *match.landmark;
      const Eigen::Matrix<double, 2, 3> h_x = observation_pose_jacobian(at, landmark.mean);
      const Eigen::Matrix2d h_m = observation_landmark_jacobian(at);
      const Eigen::Matrix2d s_inverse =
          (h_m * landmark.covariance * h_m.transpose() + match.observation->covariance).inverse();
      information += h_x.transpose() * s_inverse * h_x;
      gradient += h_x.transpose() * s_inverse *
                  (match.observation->position_m - predict_observation(at, landmark.mean));
    }
    proposal.covariance = information.inverse();
    const Eigen::Vector3d step = proposal.covariance * gradient;
    mean += step;
    if (step.head<2>().norm() < 1e-6 && std::abs(step.z()) < 1e-7) break;
  }
  proposal.covariance = 0.5 * (proposal.covariance + proposal.covariance.transpose());
  proposal.log_weight = proposal_log_weight(predicted, prior, matched);
  return proposal;
}

}  // namespace laserslam
