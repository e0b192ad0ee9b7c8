#include "laserslam/geometry/oriented_rectangle.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace laserslam {

Eigen::Vector2d OrientedRectangle::length_axis() const {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

Eigen::Vector2d OrientedRectangle::width_axis() const {
  return {-std::sin(angle_rad), std::cos(angle_rad)};
}

std::array<Eigen::Vector2d, 4> OrientedRectangle::corners() const {
  const Eigen::Vector2d u = 0.5 * length_m * length_axis();
  const Eigen::Vector2d v = 0.5 * width_m * width_axis();
  return {center_m - u - v, center_m + u - v, center_m + u + v, center_m - u + v};
}

bool OrientedRectangle::contains(const Eigen::Vector2d& point_m, double margin_m) const {
  const Eigen::Vector2d d = point_m - center_m;
  return std::abs(d.dot(length_axis())) <= 0.5 * length_m + margin_m &&
         std::abs(d.dot(width_axis())) <= 0.5 * width_m + margin_m;
}

OrientedRectangle make_oriented_rectangle(const Eigen::Vector2d& center_m, double extent_a_m,
                                          double extent_b_m, double angle_a_rad) {
  OrientedRectangle rectangle;
  rectangle.center_m = center_m;
  double angle = angle_a_rad;
  if (extent_a_m >= extent_b_m) {
    rectangle.length_m = extent_a_m;
    rectangle.width_m = extent_b_m;
  } else {
    rectangle.length_m = extent_b_m;
    rectangle.width_m = extent_a_m;
    angle += 0.5 * std::numbers::pi;
  }
  // A rectangle is symmetric under a half turn: keep the length axis in (-pi/2, pi/2].
  angle = std::remainder(angle, std::numbers::pi);
  if (angle <= -0.5 * std::numbers::pi) angle += std::numbers::pi;
  rectangle.angle_rad = angle;
  return rectangle;
}

OrientedRectangle min_area_rectangle(const Polygon2& hull) {
  const std::size_t n = hull.size();
  if (n == 0) return {};
  if (n == 1) return make_oriented_rectangle(hull[0], 0.0, 0.0, 0.0);
  if (n == 2) {
    const Eigen::Vector2d d = hull[1] - hull[0];
    return make_oriented_rectangle(0.5 * (hull[0] + hull[1]), d.norm(), 0.0,
                                   std::atan2(d.y(), d.x()));
  }
  const auto at = [&](std::size_t i) -> const Eigen::Vector2d& { return hull[i % n]; };
  double best_area = std::numeric_limits<double>::infinity();
  OrientedRectangle best;
  // Calipers for edge i (direction u, inward normal v): `far` maximises v, `ahead` maximises u,
  // `behind` minimises u. Each only moves forward as i advances.
  std::size_t far = 1;
  std::size_t ahead = 1;
  std::size_t behind = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d u = (at(i + 1) - at(i)).normalized();
    const Eigen::Vector2d v(-u.y(), u.x());
    const Eigen::Vector2d& origin = at(i);
    const auto proj_u = [&](std::size_t k) { return u.dot(at(k) - origin); };
    const auto proj_v = [&](std::size_t k) { return v.dot(at(k) - origin); };
    if (i == 0) {
      // First edge: place the calipers by a full scan.
      for (std::size_t k = 0; k < n; ++k) {
        if (proj_v(k) > proj_v(far)) far = k;
        if (proj_u(k) > proj_u(ahead)) ahead = k;
        if (proj_u(k) < proj_u(behind)) behind = k;
      }
    } else {
      // Bounded walks: a convex polygon's projections are unimodal, so each stops in < n steps.
      for (std::size_t s = 0; s < n && proj_v(far + 1) >= proj_v(far); ++s) far = (far + 1) % n;
      for (std::size_t s = 0; s < n && proj_u(ahead + 1) >= proj_u(ahead); ++s) {
        ahead = (ahead + 1) % n;
      }
      for (std::size_t s = 0; s < n && proj_u(behind + 1) <= proj_u(behind); ++s) {
        behind = (behind + 1) % n;
      }
    }
    const double u_max = proj_u(ahead);
    const double u_min = proj_u(behind);
    const double height = proj_v(far);
    const double area = (u_max - u_min) * height;
    if (area < best_area) {
      best_area = area;
      const Eigen::Vector2d center = origin + 0.5 * (u_max + u_min) * u + 0.5 * height * v;
      best = make_oriented_rectangle(center, u_max - u_min, height, std::atan2(u.y(), u.x()));
    }
  }
  return best;
}

}  // namespace laserslam
