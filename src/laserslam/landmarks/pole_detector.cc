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

namespace {

// Radius prior from the angular width: the n beams span n − 1 spacings between the first and
// the last; the pole covers about one spacing more.
struct RadiusPrior {
  double radius_m;
  double sigma_m;
};

RadiusPrior radius_prior(const std::vector<Eigen::Vector2d>& points, double range_noise_m) {
  const std::size_t n = points.size();
  const double span = std::abs(
      std::atan2(points.front().x() * points.back().y() - points.front().y() * points.back().x(),
                 points.front().dot(points.back())));
  const double spacing = span / static_cast<double>(n - 1);
  double nearest = HUGE_VAL;
  for (const auto& p : points) nearest = std::min(nearest, p.norm());
  const double half_sine = std::sin(std::min(0.5 * (span + spacing), 1.2));
  return {nearest * half_sine / (1.0 - half_sine),
          nearest * spacing / 2.0 / ((1.0 - half_sine) * (1.0 - half_sine)) + range_noise_m};
}

// The circle (cx, cy, r), its normal matrix and the points' sum of squared residuals.
struct CircleFit {
  Eigen::Vector3d x;
  Eigen::Matrix3d normal;
  double sum_squared;
};

// Gauss-Newton on (cx, cy, r): residuals |p − c| − r plus the prior in point units, started
// behind the points along the beam; nullopt when a point lies on the centre or a step fails.
std::optional<CircleFit> fit_circle(const std::vector<Eigen::Vector2d>& points,
                                    const Eigen::Vector2d& mean, const RadiusPrior& prior,
                                    double range_noise_m) {
  CircleFit fit{Eigen::Vector3d(0.0, 0.0, prior.radius_m), Eigen::Matrix3d::Zero(), 0.0};
  fit.x.head<2>() = mean + prior.radius_m * mean / mean.norm();
  const double prior_weight = range_noise_m / prior.sigma_m;
  for (int iteration = 0; iteration < 20; ++iteration) {
    fit.normal.setZero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    fit.sum_squared = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector2d d = p - fit.x.head<2>();
      const double distance = d.norm();
      if (distance < 1e-9) return std::nullopt;
      const double residual = distance - fit.x(2);
      const Eigen::Vector3d jacobian(-d.x() / distance, -d.y() / distance, -1.0);
      fit.normal += jacobian * jacobian.transpose();
      gradient += jacobian * residual;
      fit.sum_squared += residual * residual;
    }
    const double prior_residual = prior_weight * (fit.x(2) - prior.radius_m);
    fit.normal(2, 2) += prior_weight * prior_weight;
    gradient(2) += prior_weight * prior_residual;
    const Eigen::Vector3d step = fit.normal.ldlt().solve(-gradient);
    if (!step.allFinite()) return std::nullopt;
    fit.x += step;
    if (step.norm() < 1e-7) break;
  }
  return fit;
}

Landmark pole_landmark(const CircleFit& fit, const Contour& contour,
                       const PoleDetectorOptions& options) {
  const std::size_t n = contour.points.size();
  const double dof = static_cast<double>(n) - 3.0;
  const double noise =
      std::max(options.range_noise_m, dof > 0.0 ? std::sqrt(fit.sum_squared / dof) : 0.0);
  const Eigen::Matrix3d covariance = noise * noise * fit.normal.inverse();
  Landmark landmark;
  landmark.kind = LandmarkKind::kPole;
  landmark.position_m = fit.x.head<2>();
  landmark.covariance = covariance.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() *
                                                               options.min_position_sigma_m *
                                                               options.min_position_sigma_m;
  landmark.shape = fit.x(2);
  landmark.beam = contour.beams[n / 2];
  return landmark;
}

}  // namespace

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
  const RadiusPrior prior = radius_prior(points, options.range_noise_m);
  const std::optional<CircleFit> fit = fit_circle(points, mean, prior, options.range_noise_m);
  if (!fit) return std::nullopt;
  const double radius = fit->x(2);
  if (!(radius >= options.min_radius_m && radius <= options.max_radius_m)) return std::nullopt;
  const double rms = std::sqrt(fit->sum_squared / static_cast<double>(n));
  if (rms > options.max_fit_rms_m) return std::nullopt;
  // The centre lies behind the surface seen (a concave arc is not a pole).
  if (fit->x.head<2>().norm() <= mean_range) return std::nullopt;
  return pole_landmark(*fit, contour, options);
}

}  // namespace laserslam
