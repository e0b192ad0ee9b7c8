#include "laserslam/landmarks/curvature_scale_space.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

// Beyond this many σ the Gaussian's weight (< 1e-8) is dropped and Φ is 0 or 1.
constexpr double kSupportSigmas = 6.0;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double normal_cdf(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }

double gaussian(double u, double sigma) {
  return std::exp(-0.5 * u * u) / (sigma * std::sqrt(2.0 * std::numbers::pi));
}

}  // namespace

SmoothedCurve::SmoothedCurve(const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!source_index_.empty()) {
      const Eigen::Vector2d step = points[i] - points[source_index_.back()];
      const double length = step.norm();
      if (length < 1e-9) continue;
      tangent_.push_back(step / length);
      arc_length_m_.push_back(arc_length_m_.back() + length);
    } else {
      arc_length_m_.push_back(0.0);
    }
    source_index_.push_back(i);
  }
}

Eigen::Vector2d SmoothedCurve::first_derivative(double s_m, double sigma_m) const {
  if (tangent_.empty()) return Eigen::Vector2d::Zero();
  const std::size_t last_interior = tangent_.size() - 1;  // vertices 1..n-2 bend the curve
  const auto lower =
      std::lower_bound(arc_length_m_.begin(), arc_length_m_.end(), s_m - kSupportSigmas * sigma_m);
  const std::size_t first =
      std::max<std::size_t>(1, static_cast<std::size_t>(lower - arc_length_m_.begin()));
  // Every bend before the window has Φ = 1: the tangent there is simply the segment's.
  Eigen::Vector2d derivative = tangent_[std::min(first - 1, tangent_.size() - 1)];
  for (std::size_t j = first; j <= last_interior; ++j) {
    const double u = (s_m - arc_length_m_[j]) / sigma_m;
    if (u < -kSupportSigmas) break;
    derivative += (tangent_[j] - tangent_[j - 1]) * normal_cdf(u);
  }
  return derivative;
}

Eigen::Vector2d SmoothedCurve::second_derivative(double s_m, double sigma_m) const {
  Eigen::Vector2d derivative = Eigen::Vector2d::Zero();
  if (tangent_.size() < 2) return derivative;
  const auto lower =
      std::lower_bound(arc_length_m_.begin(), arc_length_m_.end(), s_m - kSupportSigmas * sigma_m);
  const std::size_t first =
      std::max<std::size_t>(1, static_cast<std::size_t>(lower - arc_length_m_.begin()));
  for (std::size_t j = first; j < tangent_.size(); ++j) {
    const double u = (s_m - arc_length_m_[j]) / sigma_m;
    if (u < -kSupportSigmas) break;
    derivative += (tangent_[j] - tangent_[j - 1]) * gaussian(u, sigma_m);
  }
  return derivative;
}

double SmoothedCurve::curvature(double s_m, double sigma_m) const {
  const Eigen::Vector2d d1 = first_derivative(s_m, sigma_m);
  const double speed = d1.norm();
  if (speed < 1e-9) return 0.0;
  return cross(d1, second_derivative(s_m, sigma_m)) / (speed * speed * speed);
}

double SmoothedCurve::turning_angle(double s_m, double half_width_m, double sigma_m) const {
  const Eigen::Vector2d before = first_derivative(s_m - half_width_m, sigma_m);
  const Eigen::Vector2d after = first_derivative(s_m + half_width_m, sigma_m);
  return std::atan2(cross(before, after), before.dot(after));
}

void CurvatureScaleSpaceOptions::validate() const {
  require_positive(sigma_min_normalized, "sigma_min_normalized");
  require(sigma_max_normalized >= sigma_min_normalized, "sigma_max_normalized",
          "must be >= sigma_min_normalized");
  require(sigma_max_normalized <= 0.5, "sigma_max_normalized", "must be <= 0.5");
  require_positive(sigma_step_normalized, "sigma_step_normalized");
  require((sigma_max_normalized - sigma_min_normalized) / sigma_step_normalized <= 1000.0,
          "sigma_step_normalized", "gives more than 1000 scales");
  require_non_negative(min_selection_sigma_m, "min_selection_sigma_m");
  require_in_range(min_corner_angle_deg, 1.0, 179.0, "min_corner_angle_deg");
  require_in_range(min_points, 3, 100000, "min_points");
  require_in_range(min_side_points, 1, 100000, "min_side_points");
  require_non_negative(min_side_length_m, "min_side_length_m");
}

namespace {

// The normalised scales σ_max, σ_max - step, ... down to σ_min, times the curve's length, that
// lie below the selection scale: the scales an extremum is followed down.
std::vector<double> finer_scales(const CurvatureScaleSpaceOptions& options, double length_m,
                                 double selection_sigma_m) {
  std::vector<double> sigmas;
  const auto steps =
      static_cast<int>(std::floor((options.sigma_max_normalized - options.sigma_min_normalized) /
                                      options.sigma_step_normalized +
                                  1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double sigma =
        (options.sigma_max_normalized - k * options.sigma_step_normalized) * length_m;
    if (sigma < selection_sigma_m) sigmas.push_back(sigma);
  }
  return sigmas;
}

// Whether |κ| at vertex j is a local maximum within ±σ (the first of equal values wins).
bool is_local_maximum(const SmoothedCurve& curve, const std::vector<double>& kappa, std::size_t j,
                      double sigma_m) {
  const double s = curve.arc_length_m(j);
  for (std::size_t i = j; i-- > 0 && s - curve.arc_length_m(i) <= sigma_m;) {
    if (std::abs(kappa[i]) >= std::abs(kappa[j])) return false;
  }
  for (std::size_t i = j + 1; i < curve.size() && curve.arc_length_m(i) - s <= sigma_m; ++i) {
    if (std::abs(kappa[i]) > std::abs(kappa[j])) return false;
  }
  return true;
}

// The vertex within `window` of `at` (interior vertices only) where sign·κ at scale σ is
// largest; `at` itself wins ties.
std::size_t strongest_near(const SmoothedCurve& curve, std::size_t at, double window, double sign,
                           double sigma_m) {
  const double centre = curve.arc_length_m(at);
  std::size_t best = at;
  double best_value = sign * curve.curvature(centre, sigma_m);
  const auto consider = [&](std::size_t i) {
    const double value = sign * curve.curvature(curve.arc_length_m(i), sigma_m);
    if (value > best_value) {
      best = i;
      best_value = value;
    }
  };
  for (std::size_t i = at; i-- > 1 && centre - curve.arc_length_m(i) <= window;) consider(i);
  for (std::size_t i = at + 1; i + 1 < curve.size() && curve.arc_length_m(i) - centre <= window;
       ++i) {
    consider(i);
  }
  return best;
}

// Follows the extremum at vertex j down the scales: at each finer scale it moves to the
// strongest same-sign curvature within the previous (coarser) scale's σ of where it was.
std::size_t follow_down(const SmoothedCurve& curve, std::size_t j, double kappa_j,
                        double selection_sigma_m, const std::vector<double>& finer_sigmas) {
  const double sign = kappa_j > 0.0 ? 1.0 : -1.0;
  std::size_t at = j;
  double window = selection_sigma_m;
  for (const double sigma : finer_sigmas) {
    at = strongest_near(curve, at, window, sign, sigma);
    window = sigma;
  }
  return at;
}

// Two coarse extrema that end on the same point are one corner: the sharper is kept.
void add_corner(std::vector<CssCorner>& corners, const CssCorner& corner) {
  if (!corners.empty() && corners.back().index == corner.index) {
    if (std::abs(corner.turning_angle_rad) > std::abs(corners.back().turning_angle_rad)) {
      corners.back() = corner;
    }
    return;
  }
  corners.push_back(corner);
}

}  // namespace

std::vector<CssCorner> find_css_corners(const std::vector<Eigen::Vector2d>& points,
                                        const CurvatureScaleSpaceOptions& options) {
  std::vector<CssCorner> corners;
  const SmoothedCurve curve(points);
  const std::size_t n = curve.size();
  if (n < static_cast<std::size_t>(options.min_points) || n < 3) return corners;
  const double length = curve.length_m();
  // Coarse to fine: the selection scale, then every normalised scale below it.
  const double selection_sigma =
      std::max(options.sigma_max_normalized * length, options.min_selection_sigma_m);
  const std::vector<double> finer_sigmas = finer_scales(options, length, selection_sigma);
  std::vector<double> kappa(n, 0.0);
  for (std::size_t j = 1; j + 1 < n; ++j) {
    kappa[j] = curve.curvature(curve.arc_length_m(j), selection_sigma);
  }
  const auto side_ok = [&](std::size_t j) {
    const auto side = static_cast<std::size_t>(options.min_side_points);
    const double s = curve.arc_length_m(j);
    return j >= side && n - 1 - j >= side && s >= options.min_side_length_m &&
           length - s >= options.min_side_length_m;
  };
  const double min_angle = deg_to_rad(options.min_corner_angle_deg);
  for (std::size_t j = 1; j + 1 < n; ++j) {
    if (!side_ok(j) || !is_local_maximum(curve, kappa, j, selection_sigma)) continue;
    const double s = curve.arc_length_m(j);
    const double angle = curve.turning_angle(s, 2.0 * selection_sigma, selection_sigma);
    if (std::abs(angle) < min_angle || angle * kappa[j] <= 0.0) continue;
    const std::size_t at = follow_down(curve, j, kappa[j], selection_sigma, finer_sigmas);
    CssCorner corner;
    corner.index = curve.source_index(at);
    corner.coarse_index = curve.source_index(j);
    corner.arc_length_m = curve.arc_length_m(at);
    corner.turning_angle_rad = angle;
    corner.selection_sigma_m = selection_sigma;
    corner.curvature_per_m = kappa[j];
    add_corner(corners, corner);
  }
  return corners;
}

}  // namespace laserslam
