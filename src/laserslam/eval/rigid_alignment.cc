#include "laserslam/eval/rigid_alignment.h"

#include <cmath>

namespace laserslam {

std::optional<Pose2> align_rigid_2d(const std::vector<Eigen::Vector2d>& estimate,
                                    const std::vector<Eigen::Vector2d>& reference) {
  if (estimate.size() != reference.size() || estimate.size() < 2) return std::nullopt;
  const auto n = static_cast<double>(estimate.size());
  Eigen::Vector2d estimate_mean = Eigen::Vector2d::Zero();
  Eigen::Vector2d reference_mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    estimate_mean += estimate[i];
    reference_mean += reference[i];
  }
  estimate_mean /= n;
  reference_mean /= n;
  // Σ e·r and Σ e×r are the trace and the antisymmetric part of the cross-covariance matrix; in
  // the plane the SVD of Umeyama's method reduces to this angle, and no reflection can arise.
  double dot = 0.0;
  double cross = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Vector2d e = estimate[i] - estimate_mean;
    const Eigen::Vector2d r = reference[i] - reference_mean;
    dot += e.dot(r);
    cross += e.x() * r.y() - e.y() * r.x();
  }
  const double theta = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  const Pose2 rotation(0.0, 0.0, theta);
  return Pose2(reference_mean - rotation * estimate_mean, theta);
}

}  // namespace laserslam
