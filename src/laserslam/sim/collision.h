#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "laserslam/sim/world.h"

namespace laserslam {

// Collision test of a circular footprint against the objects of a world that reach into a
// height band (a wheelchair hits a pole or a wall, not a kerb-high flower bed below its
// clearance nor a sign above its body).
class FootprintCollision {
 public:
  FootprintCollision(const World& world, double min_height_m, double max_height_m);

  // Index of an object (prisms, then cylinders, as World::object_name) the disc overlaps.
  std::optional<std::size_t> collides(const Eigen::Vector2d& center, double radius_m) const;
  // Distance from `point` to the nearest object in the band (0 inside one).
  double clearance(const Eigen::Vector2d& point) const;

 private:
  struct Polygon {
    std::size_t object;
    std::vector<Eigen::Vector2d> points;
    Eigen::Vector2d min, max;
  };
  struct Circle {
    std::size_t object;
    Eigen::Vector2d center;
    double radius;
  };
  std::vector<Polygon> polygons_;
  std::vector<Circle> circles_;
};

}  // namespace laserslam
