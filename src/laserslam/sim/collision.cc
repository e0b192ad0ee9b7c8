#include "laserslam/sim/collision.h"

#include <algorithm>
#include <limits>

namespace laserslam {
namespace {

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

}  // namespace

FootprintCollision::FootprintCollision(const World& world, double min_height_m,
                                       double max_height_m) {
  for (std::size_t i = 0; i < world.prisms.size(); ++i) {
    const Prism& prism = world.prisms[i];
    if (prism.top_m <= min_height_m || prism.base_m >= max_height_m) continue;
    Polygon polygon{i, prism.footprint, prism.footprint[0], prism.footprint[0]};
    for (const auto& p : prism.footprint) {
      polygon.min = polygon.min.cwiseMin(p);
      polygon.max = polygon.max.cwiseMax(p);
    }
    polygons_.push_back(std::move(polygon));
  }
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const Cylinder& c = world.cylinders[i];
    if (c.top_m <= min_height_m || c.base_m >= max_height_m) continue;
    circles_.push_back({world.prisms.size() + i, c.center, c.radius_m});
  }
}

std::optional<std::size_t> FootprintCollision::collides(const Eigen::Vector2d& center,
                                                        double radius_m) const {
  for (const Polygon& polygon : polygons_) {
    if (center.x() + radius_m < polygon.min.x() || center.x() - radius_m > polygon.max.x() ||
        center.y() + radius_m < polygon.min.y() || center.y() - radius_m > polygon.max.y()) {
      continue;
    }
    if (point_in_polygon(polygon.points, center)) return polygon.object;
    const std::size_t n = polygon.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (segment_distance(polygon.points[k], polygon.points[(k + 1) % n], center) < radius_m) {
        return polygon.object;
      }
    }
  }
  for (const Circle& circle : circles_) {
    if ((circle.center - center).norm() < circle.radius + radius_m) return circle.object;
  }
  return std::nullopt;
}

double FootprintCollision::clearance(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& polygon : polygons_) {
    if (point_in_polygon(polygon.points, point)) return 0.0;
    const std::size_t n = polygon.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      best =
          std::min(best, segment_distance(polygon.points[k], polygon.points[(k + 1) % n], point));
    }
  }
  for (const Circle& circle : circles_) {
    best = std::min(best, std::max(0.0, (circle.center - point).norm() - circle.radius));
  }
  return best;
}

}  // namespace laserslam
