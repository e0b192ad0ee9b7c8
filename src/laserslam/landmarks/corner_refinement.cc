#include "laserslam/landmarks/corner_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/validate.h"
#include "laserslam/landmarks/line_fit.h"

namespace laserslam {

void CornerRefinementOptions::validate() const {
  require_positive(side_length_m, "side_length_m");
  require_in_range(min_side_points, 2, 10000, "min_side_points");
  require_in_range(max_shift_points, 0, 100, "max_shift_points");
  require_positive(max_line_rms_m, "max_line_rms_m");
  require_positive(max_offset_m, "max_offset_m");
  require_positive(range_noise_m, "range_noise_m");
  require_non_negative(min_position_sigma_m, "min_position_sigma_m");
}

namespace {

Eigen::Matrix2d floored(Eigen::Matrix2d covariance, double min_sigma_m) {
  covariance += Eigen::Matrix2d::Identity() * (min_sigma_m * min_sigma_m);
  return covariance;
}

// Contour point and covariance from beam geometry: range noise along the beam, a uniform
// spread over the beam spacing across it.
Landmark point_landmark(const Contour& contour, std::size_t index,
                        const CornerRefinementOptions& options) {
  Landmark landmark;
  landmark.position_m = contour.points[index];
  const double range = landmark.position_m.norm();
  const std::size_t other = index + 1 < contour.size() ? index + 1 : index - 1;
  const double spacing = (contour.points[other] - contour.points[index]).norm();
  const Eigen::Vector2d along =
      range > 0.0 ? Eigen::Vector2d(landmark.position_m / range) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  const double noise = options.range_noise_m;
  landmark.covariance = noise * noise * along * along.transpose() +
                        spacing * spacing / 12.0 * across * across.transpose();
  landmark.covariance = floored(landmark.covariance, options.min_position_sigma_m);
  return landmark;
}

// The contour split at `at` into two sides, each fitted with a line.
struct Split {
  LineFit before;
  LineFit after;
  double cost = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
};

// The split at `at`: the points before it (excluded) back to side_length_m and after it
// likewise, each side's line; nullopt when a side has too few points or no line.
std::optional<Split> split_at(const std::vector<Eigen::Vector2d>& points, std::size_t at,
                              const CornerRefinementOptions& options) {
  const std::size_t n = points.size();
  const auto min_side = static_cast<std::size_t>(options.min_side_points);
  std::size_t first = at - 1;
  while (first > 0 && (points[at - 1] - points[first - 1]).norm() <= options.side_length_m) {
    --first;
  }
  std::size_t last = at + 1;
  while (last + 1 < n && (points[last + 1] - points[at + 1]).norm() <= options.side_length_m) {
    ++last;
  }
  const std::size_t count_before = at - first;
  const std::size_t count_after = last - at;
  if (count_before < min_side || count_after < min_side) return std::nullopt;
  const auto before = fit_line(points, first, count_before);
  const auto after = fit_line(points, at + 1, count_after);
  if (!before || !after) return std::nullopt;
  const double cost = (before->sum_squared_residuals_m2 + after->sum_squared_residuals_m2) /
                      static_cast<double>(count_before + count_after);
  return Split{*before, *after, cost, at};
}

// The split with the smallest mean squared residual within max_shift_points of the corner.
std::optional<Split> best_split(const std::vector<Eigen::Vector2d>& points, std::size_t index,
                                const CornerRefinementOptions& options) {
  const std::size_t n = points.size();
  std::optional<Split> best;
  const auto shift = static_cast<std::ptrdiff_t>(options.max_shift_points);
  for (std::ptrdiff_t delta = -shift; delta <= shift; ++delta) {
    const std::ptrdiff_t at_signed = static_cast<std::ptrdiff_t>(index) + delta;
    if (at_signed < 1 || at_signed + 1 >= static_cast<std::ptrdiff_t>(n)) continue;
    const auto split = split_at(points, static_cast<std::size_t>(at_signed), options);
    if (split && (!best || split->cost < best->cost)) best = split;
  }
  return best;
}

// A line's point noise: its residuals' standard deviation, at least the range noise.
double line_noise(const LineFit& line, double range_noise_m) {
  const double dof = static_cast<double>(line.points) - 2.0;
  const double estimated = dof > 0.0 ? std::sqrt(line.sum_squared_residuals_m2 / dof) : 0.0;
  return std::max(estimated, range_noise_m);
}

}  // namespace

std::optional<Landmark> refine_corner(const Contour& contour, const CssCorner& corner,
                                      double min_corner_angle_rad,
                                      const CornerRefinementOptions& options) {
  const auto& points = contour.points;
  const std::size_t n = points.size();
  if (corner.index >= n || n < 3) return std::nullopt;
  if (!options.intersect_sides) {
    Landmark landmark = point_landmark(contour, corner.index, options);
    landmark.kind = LandmarkKind::kCorner;
    landmark.shape = corner.turning_angle_rad;
    landmark.beam = contour.beams[corner.index];
    return landmark;
  }
  const std::optional<Split> best = best_split(points, corner.index, options);
  if (!best) return std::nullopt;
  if (best->before.rms_m() > options.max_line_rms_m ||
      best->after.rms_m() > options.max_line_rms_m) {
    return std::nullopt;
  }
  const double angle =
      std::acos(std::clamp(std::abs(best->before.direction.dot(best->after.direction)), 0.0, 1.0));
  if (angle < min_corner_angle_rad) return std::nullopt;
  const double noise = options.range_noise_m;
  const auto crossing = intersect(best->before, line_noise(best->before, noise), best->after,
                                  line_noise(best->after, noise));
  if (!crossing) return std::nullopt;
  if ((crossing->point - points[best->at]).norm() > options.max_offset_m) return std::nullopt;
  Landmark landmark;
  landmark.kind = LandmarkKind::kCorner;
  landmark.position_m = crossing->point;
  landmark.covariance = floored(crossing->covariance, options.min_position_sigma_m);
  landmark.shape = corner.turning_angle_rad;
  landmark.beam = contour.beams[best->at];
  return landmark;
}

}  // namespace laserslam
