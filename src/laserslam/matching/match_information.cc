#include "laserslam/matching/match_information.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace laserslam {

double rotation_scale(const std::vector<Eigen::Vector2d>& points) {
  double sum = 0.0;
  for (const auto& p : points) sum += p.squaredNorm();
  return std::max(0.1,
                  std::sqrt(sum / static_cast<double>(std::max<std::size_t>(points.size(), 1))));
}

NormalisedEigen normalised_eigen(const Eigen::Matrix3d& hessian, double rotation_scale_m) {
  NormalisedEigen result;
  result.scale = Eigen::Vector3d(1.0, 1.0, 1.0 / rotation_scale_m).asDiagonal();
  const Eigen::Matrix3d normalised = result.scale.transpose() * hessian * result.scale;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(normalised);
  result.vectors = solver.eigenvectors();
  result.values = solver.eigenvalues();
  return result;
}

bool is_degenerate(const NormalisedEigen& eigen, int k, double degeneracy_ratio) {
  const double largest = std::max(eigen.values.maxCoeff(), 1e-300);
  return eigen.values[k] < degeneracy_ratio * largest;
}

MatchInformation match_information(const Eigen::Matrix3d& hessian, double rotation_scale_m,
                                   double degeneracy_ratio) {
  const NormalisedEigen eigen = normalised_eigen(hessian, rotation_scale_m);
  const double largest = std::max(eigen.values.maxCoeff(), 1e-300);
  MatchInformation result;
  result.information = hessian;
  Eigen::Vector3d inverse_values;
  Eigen::Vector3d constrained_values;
  for (int k = 0; k < 3; ++k) {
    const bool degenerate = is_degenerate(eigen, k, degeneracy_ratio);
    if (degenerate) ++result.degenerate_directions;
    inverse_values[k] = 1.0 / std::max(eigen.values[k], 1e-12 * largest);
    constrained_values[k] = degenerate ? 0.0 : eigen.values[k];
  }
  const Eigen::Matrix3d unscale = eigen.scale.inverse();
  result.constrained_information = unscale.transpose() * eigen.vectors *
                                   constrained_values.asDiagonal() * eigen.vectors.transpose() *
                                   unscale;
  result.covariance = eigen.scale * eigen.vectors * inverse_values.asDiagonal() *
                      eigen.vectors.transpose() * eigen.scale.transpose();
  return result;
}

}  // namespace laserslam
