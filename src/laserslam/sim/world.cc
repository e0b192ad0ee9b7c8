#include "laserslam/sim/world.h"

#include <cmath>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Proper or touching intersection of segments p1-p2 and q1-q2.
bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                        const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const double d1 = cross(p2 - p1, q1 - p1);
  const double d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1);
  const double d4 = cross(q2 - q1, p2 - q1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto on_segment = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& p, double d) {
    return d == 0.0 && p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
           p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
  };
  return on_segment(p1, p2, q1, d1) || on_segment(p1, p2, q2, d2) || on_segment(q1, q2, p1, d3) ||
         on_segment(q1, q2, p2, d4);
}

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void check_heights(double base, double top, const std::string& key) {
  if (!std::isfinite(base) || base < 0.0) {
    throw ConfigError(key + ".base_m", "must be a finite height >= 0, got " + std::to_string(base));
  }
  if (!std::isfinite(top) || !(top > base)) {
    throw ConfigError(key + ".top_m", "must be above base_m (" + std::to_string(base) + "), got " +
                                          std::to_string(top));
  }
}

void extend(Bounds2& bounds, const Eigen::Vector2d& point, bool& first) {
  if (first) {
    bounds.min = bounds.max = point;
    first = false;
  }
  bounds.min = bounds.min.cwiseMin(point);
  bounds.max = bounds.max.cwiseMax(point);
}

}  // namespace

std::optional<Bounds2> World::bounds() const {
  Bounds2 bounds;
  bool first = true;
  for (const auto& prism : prisms) {
    for (const auto& p : prism.footprint) extend(bounds, p, first);
  }
  for (const auto& cylinder : cylinders) {
    const Eigen::Vector2d r(cylinder.radius_m, cylinder.radius_m);
    extend(bounds, cylinder.center - r, first);
    extend(bounds, cylinder.center + r, first);
  }
  if (first) return std::nullopt;
  return bounds;
}

const std::string& World::object_name(std::size_t index) const {
  return index < prisms.size() ? prisms[index].name : cylinders.at(index - prisms.size()).name;
}

const Prism* World::find_prism(const std::string& wanted) const {
  for (const auto& prism : prisms) {
    if (prism.name == wanted) return &prism;
  }
  return nullptr;
}

const Cylinder* World::find_cylinder(const std::string& wanted) const {
  for (const auto& cylinder : cylinders) {
    if (cylinder.name == wanted) return &cylinder;
  }
  return nullptr;
}

std::optional<std::string> footprint_problem(const std::vector<Eigen::Vector2d>& footprint) {
  const std::size_t n = footprint.size();
  if (n < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(footprint[i])) return "vertex " + std::to_string(i) + " is not finite";
    if (footprint[i] == footprint[(i + 1) % n]) {
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide";
    }
  }
  // Every pair of non-adjacent edges must be disjoint (O(n²), footprints are small).
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(footprint[i], footprint[(i + 1) % n], footprint[j],
                             footprint[(j + 1) % n])) {
        return "self-intersecting: edges " + std::to_string(i) + " and " + std::to_string(j) +
               " cross";
      }
    }
  }
  if (std::abs(polygon_area(footprint)) < 1e-12) return "polygon has zero area";
  return std::nullopt;
}

void validate_world(const World& world) {
  if (world.ceiling_height_m &&
      !(*world.ceiling_height_m > 0.0 && std::isfinite(*world.ceiling_height_m))) {
    throw ConfigError("ceiling_height_m",
                      "must be > 0, got " + std::to_string(*world.ceiling_height_m));
  }
  for (std::size_t i = 0; i < world.prisms.size(); ++i) {
    const auto& prism = world.prisms[i];
    const std::string key = "prisms[" + std::to_string(i) + "] (" + prism.name + ")";
    check_heights(prism.base_m, prism.top_m, key);
    if (const auto problem = footprint_problem(prism.footprint)) {
      throw ConfigError(key + ".footprint", *problem);
    }
  }
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const auto& cylinder = world.cylinders[i];
    const std::string key = "cylinders[" + std::to_string(i) + "] (" + cylinder.name + ")";
    check_heights(cylinder.base_m, cylinder.top_m, key);
    if (!finite(cylinder.center)) throw ConfigError(key + ".center", "must be finite");
    if (!(cylinder.radius_m > 0.0) || !std::isfinite(cylinder.radius_m)) {
      throw ConfigError(key + ".radius_m", "must be > 0, got " + std::to_string(cylinder.radius_m));
    }
  }
}

std::vector<Eigen::Vector2d> rectangle_footprint(const Eigen::Vector2d& min_corner,
                                                 const Eigen::Vector2d& max_corner) {
  return {
      min_corner, {max_corner.x(), min_corner.y()}, max_corner, {min_corner.x(), max_corner.y()}};
}

std::vector<Eigen::Vector2d> box_footprint(const Eigen::Vector2d& center, double width_m,
                                           double depth_m, double yaw_rad) {
  const Eigen::Vector2d u(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * width_m * u;
  const Eigen::Vector2d b = 0.5 * depth_m * v;
  return {center - a - b, center + a - b, center + a + b, center - a + b};
}

std::vector<Eigen::Vector2d> wall_footprint(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                            double thickness_m) {
  const Eigen::Vector2d along = (b - a).normalized();
  const Eigen::Vector2d side = 0.5 * thickness_m * Eigen::Vector2d(-along.y(), along.x());
  return {a - side, b - side, b + side, a + side};
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * twice;
}

bool point_in_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point) {
  // Crossing-number test; points exactly on an edge may go either way.
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace laserslam
