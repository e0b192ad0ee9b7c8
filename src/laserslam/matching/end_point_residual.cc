#include "laserslam/matching/end_point_residual.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace laserslam {

EndPointKernel::EndPointKernel(double sigma_m, double outlier_weight, bool to_surfaces)
    : surface_(to_surfaces) {
  // Beyond 6 sigma e < 2e-8: every term is flat there.
  constexpr int kEntries = 2048;
  const double step_m = 6.0 * sigma_m / (kEntries - 1);
  inverse_step_ = 1.0 / step_m;
  for (int i = 0; i < kEntries; ++i) {
    const double d = i * step_m;
    const double e = std::exp(-0.5 * d * d / (sigma_m * sigma_m));
    cost_.push_back(-std::log(e + outlier_weight));
    // IRLS weight of the robust cost rho(d) = -log(e + w): rho'(d) = weight · d.
    weight_.push_back(e / (sigma_m * sigma_m * (e + outlier_weight)));
    likelihood_.push_back(e);
  }
}

double end_point_cost(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                      const Eigen::Vector3d& pose, const EndPointKernel& kernel) {
  const double c = std::cos(pose.z());
  const double s = std::sin(pose.z());
  double total = 0.0;
  for (const auto& l : points) {
    const Eigen::Vector2d p(c * l.x() - s * l.y() + pose.x(), s * l.x() + c * l.y() + pose.y());
    const double d =
        kernel.to_surfaces() ? field.sample_surface(p).distance_m : field.sample(p).distance_m;
    total += kernel.cost(d);
  }
  return total;
}

PoseLinearization linearize_end_points(const DistanceField& field,
                                       const std::vector<Eigen::Vector2d>& points,
                                       const Eigen::Vector3d& pose, const EndPointKernel& kernel) {
  const double c = std::cos(pose.z());
  const double s = std::sin(pose.z());
  PoseLinearization result;
  for (const auto& l : points) {
    const Eigen::Vector2d rotated(c * l.x() - s * l.y(), s * l.x() + c * l.y());
    const Eigen::Vector2d p = rotated + pose.head<2>();
    const DistanceField::Sample sample =
        kernel.to_surfaces() ? field.sample_surface(p) : field.sample(p);
    const double d = sample.distance_m;
    result.cost += kernel.cost(d);
    result.score += kernel.likelihood(d);
    result.squared_error_m2 += d * d;
    const double weight = kernel.weight(d);
    const Eigen::Vector3d jacobian(
        sample.gradient.x(), sample.gradient.y(),
        sample.gradient.x() * -rotated.y() + sample.gradient.y() * rotated.x());
    result.hessian.noalias() += weight * jacobian * jacobian.transpose();
    result.gradient.noalias() += weight * d * jacobian;
  }
  result.matched = points.size();
  result.score /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  return result;
}

}  // namespace laserslam
