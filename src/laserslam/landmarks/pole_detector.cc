#include "laserslam/landmarks/pole_detector.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void PoleDetectorOptions::validate() const {
  require_positive(min_radius_m, "min_radius_m");
  require(max_radius_m > min_radius_m, "max_radius_m", "must be > min_radius_m");
  require_in_range(min_points, 2, 10000, "min_points");
  require_positive(max_fit_rms_m, "max_fit_rms_m");
  require_positive(range_noise_m, "range_noise_m");
  require_non_negative(min_position_sigma_m, "min_position_sigma_m");
}

std::optional<Landmark> detect_pole(const Contour& contour, const PoleDetectorOptions& options) {
  const auto& points = contour.points;
  const std::size_t n = points.size();
  if (n < static_cast<std::size_t>(options.min_points)) return std::nullopt;
  if (options.require_isolated && !(contour.front_at_start && contour.front_at_end)) {
    return std::nullopt;
  }
  // A pole shows at most half its circumference: the chord cannot exceed the diameter.
  if ((points.back() - points.front()).norm() > 2.0 * options.max_radius_m) return std::nullopt;

  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  const double mean_range = mean.norm();
  if (mean_range < 1e-6) return std::nullopt;
  // Radius prior from the angular width: the n beams span n − 1 spacings between the first and
  // the last; the pole covers about one spacing more.
  const double span = std::abs(
      std::atan2(points.front().x() * points.back().y() - points.front().y() * points.back().x(),
                 points.front().dot(points.back())));
  const double spacing = span / static_cast<double>(n - 1);
  double nearest = HUGE_VAL;
  for (const auto& p : points) nearest = std::min(nearest, p.norm());
  const double half_sine = std::sin(std::min(0.5 * (span + spacing), 1.2));
  const double prior_radius = nearest * half_sine / (1.0 - half_sine);
  const double prior_sigma =
      nearest * spacing / 2.0 / ((1.0 - half_sine) * (1.0 - half_sine)) + options.range_noise_m;
  // Gauss-Newton on (cx, cy, r): residuals |p − c| − r plus the prior in point units, started
  // behind the points along the beam.
  Eigen::Vector3d x(0.0, 0.0, prior_radius);
  x.head<2>() = mean + prior_radius * mean / mean_range;
  const double prior_weight = options.range_noise_m / prior_sigma;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  double sum_squared = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    normal.setZero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    sum_squared = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector2d d = p - x.head<2>();
      const double distance = d.norm();
      if (distance < 1e-9) return std::nullopt;
      const double residual = distance - x(2);
      const Eigen::Vector3d jacobian(-d.x() / distance, -d.y() / distance, -1.0);
      normal += jacobian * jacobian.transpose();
      gradient += jacobian * residual;
      sum_squared += residual * residual;
    }
    const double prior_residual = prior_weight * (x(2) - prior_radius);
    normal(2, 2) += prior_weight * prior_weight;
    gradient(2) += prior_weight * prior_residual;
    const Eigen::Vector3d step = normal.ldlt().solve(-gradient);
    if (!step.allFinite()) return std::nullopt;
    x += step;
    if (step.norm() < 1e-7) break;
  }
  const double radius = x(2);
  if (!(radius >= options.min_radius_m && radius <= options.max_radius_m)) return std::nullopt;
  const double rms = std::sqrt(sum_squared / static_cast<double>(n));
  if (rms > options.max_fit_rms_m) return std::nullopt;
  // The centre lies behind the surface seen (a concave arc is not a pole).
  if (x.head<2>().norm() <= mean_range) return std::nullopt;

  const double dof = static_cast<double>(n) - 3.0;
  const double noise =
      std::max(options.range_noise_m, dof > 0.0 ? std::sqrt(sum_squared / dof) : 0.0);
  const Eigen::Matrix3d covariance = noise * noise * normal.inverse();
  Landmark landmark;
  landmark.kind = LandmarkKind::kPole;
  landmark.position_m = x.head<2>();
  landmark.covariance = covariance.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() *
                                                               options.min_position_sigma_m *
                                                               options.min_position_sigma_m;
  landmark.shape = radius;
  landmark.beam = contour.beams[n / 2];
  return landmark;
}

}  // namespace laserslam
