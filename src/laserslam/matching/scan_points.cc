#include "laserslam/matching/scan_points.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "laserslam/common/validate.h"

namespace laserslam {

void ScanPointsOptions::validate() const {
  require_positive(max_range_m, "max_range_m");
  require_non_negative(min_spacing_m, "min_spacing_m");
}

std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const ScanPointsOptions& options) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.size());
  const double min_spacing_squared = options.min_spacing_m * options.min_spacing_m;
  Eigen::Vector2d last_kept(1e300, 1e300);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.is_hit(i) || scan.ranges_m[i] > options.max_range_m) continue;
    const Eigen::Vector2d point = scan.point(i);
    if ((point - last_kept).squaredNorm() < min_spacing_squared) continue;
    last_kept = point;
    points.push_back(scan.laser_offset * point);
  }
  return points;
}

std::vector<float> hit_normal_angles(const LaserScan& scan, const RangeDataOptions& options) {
  const auto kept = [&](std::size_t i) {
    return scan.is_hit(i) && scan.ranges_m[i] <= options.max_usable_range_m;
  };
  const auto wrap = [](double angle) {
    double wrapped = std::fmod(angle, std::numbers::pi);
    return wrapped < 0.0 ? wrapped + std::numbers::pi : wrapped;
  };
  std::vector<float> angles;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!kept(i)) continue;
    const Eigen::Vector2d point = scan.point(i);
    // Neighbours continue the surface when no farther apart than a few beam spacings.
    const double reach =
        std::max(0.15, 4.0 * scan.ranges_m[i] * std::abs(scan.angle_increment_rad));
    const auto neighbour = [&](std::size_t j) -> std::optional<Eigen::Vector2d> {
      if (j >= scan.size() || !kept(j)) return std::nullopt;
      const Eigen::Vector2d other = scan.point(j);
      if ((other - point).norm() > reach) return std::nullopt;
      return other;
    };
    const auto before = i > 0 ? neighbour(i - 1) : std::nullopt;
    const auto after = neighbour(i + 1);
    Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
    if (before && after) {
      tangent = *after - *before;
    } else if (before) {
      tangent = point - *before;
    } else if (after) {
      tangent = *after - point;
    }
    const double angle = tangent.squaredNorm() > 0.0
                             ? std::atan2(tangent.y(), tangent.x()) + 0.5 * std::numbers::pi
                             : scan.angle(i);
    angles.push_back(static_cast<float>(wrap(angle)));
  }
  return angles;
}

}  // namespace laserslam
