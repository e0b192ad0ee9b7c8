#include "laserslam/slam/landmark_ekf.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace laserslam {

Eigen::Vector2d predict_observation(const Pose2& pose, const Eigen::Vector2d& landmark) {
  return pose.rotation().transpose() * (landmark - pose.translation());
}

Eigen::Matrix2d observation_landmark_jacobian(const Pose2& pose) {
  return pose.rotation().transpose();
}

Eigen::Matrix<double, 2, 3> observation_pose_jacobian(const Pose2& pose,
                                                      const Eigen::Vector2d& landmark) {
  const double c = std::cos(pose.theta());
  const double s = std::sin(pose.theta());
  const Eigen::Vector2d d = landmark - pose.translation();
  Eigen::Matrix<double, 2, 3> jacobian;
  // ∂/∂t = −R(θ)ᵀ; ∂/∂θ of R(θ)ᵀ d = [−s c; −c −s] d.
  jacobian << -c, -s, -s * d.x() + c * d.y(), s, -c, -c * d.x() - s * d.y();
  return jacobian;
}

double gaussian_log_likelihood(const Eigen::Vector2d& innovation,
                               const Eigen::Matrix2d& covariance) {
  const double determinant = covariance.determinant();
  if (!(determinant > 0.0)) return -1e300;
  return -0.5 * innovation.dot(covariance.inverse() * innovation) -
         std::log(2.0 * std::numbers::pi) - 0.5 * std::log(determinant);
}

LandmarkEstimate initialize_landmark(const Pose2& pose, const Landmark& observation) {
  LandmarkEstimate landmark;
  landmark.kind = observation.kind;
  landmark.mean = pose * observation.position_m;
  const Eigen::Matrix2d rotation = pose.rotation();
  landmark.covariance = rotation * observation.covariance * rotation.transpose();
  landmark.hits = 1;
  return landmark;
}

LandmarkEstimate update_landmark(const LandmarkEstimate& landmark, const Pose2& pose,
                                 const Landmark& observation) {
  LandmarkEstimate updated = landmark;
  const Eigen::Matrix2d h = observation_landmark_jacobian(pose);
  const Eigen::Matrix2d s = h * landmark.covariance * h.transpose() + observation.covariance;
  const Eigen::Matrix2d gain = landmark.covariance * h.transpose() * s.inverse();
  const Eigen::Vector2d innovation =
      observation.position_m - predict_observation(pose, landmark.mean);
  updated.mean += gain * innovation;
  const Eigen::Matrix2d i_kh = Eigen::Matrix2d::Identity() - gain * h;
  updated.covariance = i_kh * landmark.covariance * i_kh.transpose() +
                       gain * observation.covariance * gain.transpose();
  updated.covariance = 0.5 * (updated.covariance + updated.covariance.transpose());
  return updated;
}

double new_landmark_log_likelihood(const Landmark& observation, double mahalanobis_gate) {
  return -0.5 * mahalanobis_gate * mahalanobis_gate - std::log(2.0 * std::numbers::pi) -
         0.5 * std::log(std::max(observation.covariance.determinant(), 1e-300));
}

}  // namespace laserslam
