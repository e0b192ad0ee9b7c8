#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace laserslam {

// A vertical prism: a simple polygon footprint (either orientation, not self-intersecting)
// extruded from base_m to top_m above the floor. Walls, doors, cupboards, table tops (base at
// table height), a flower bed (base 0, top 0.3 m), building blocks.
struct Prism {
  std::string name;
  std::vector<Eigen::Vector2d> footprint;
  double base_m = 0.0;
  double top_m = 0.0;
};

// A vertical circular cylinder: poles, tree trunks, table legs, flip-chart legs. Kept exact (not
// a polygon) so that pole detectors see a true circle.
struct Cylinder {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double base_m = 0.0;
  double top_m = 0.0;
};

struct Bounds2 {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  Eigen::Vector2d size() const { return max - min; }
};

// Everything a simulated laser can hit. The floor is the plane z = 0 (when `has_floor`), the
// optional ceiling the plane z = ceiling_height_m.
struct World {
  std::string name;
  std::vector<Prism> prisms;
  std::vector<Cylinder> cylinders;
  bool has_floor = true;
  std::optional<double> ceiling_height_m;

  // Bounding box of all footprints; nullopt for a world without objects.
  std::optional<Bounds2> bounds() const;
  std::size_t object_count() const { return prisms.size() + cylinders.size(); }
  // Name of object `index` (prisms first, then cylinders), as in RayHit::object.
  const std::string& object_name(std::size_t index) const;
  const Prism* find_prism(const std::string& wanted) const;
  const Cylinder* find_cylinder(const std::string& wanted) const;
};

// Why a footprint is unusable ("fewer than 3 vertices", "self-intersecting: edges 1 and 3
// cross", ...), or nullopt when it is a valid simple polygon.
std::optional<std::string> footprint_problem(const std::vector<Eigen::Vector2d>& footprint);
// Checks every object (finite coordinates, 0 <= base < top, radius > 0, simple footprints,
// ceiling above 0); throws ConfigError naming the object ("prisms[3] (door_2).footprint").
void validate_world(const World& world);

// Footprint helpers for building worlds in code.
std::vector<Eigen::Vector2d> rectangle_footprint(const Eigen::Vector2d& min_corner,
                                                 const Eigen::Vector2d& max_corner);
// A w × d rectangle centred at `center`, turned by yaw_rad (w along the turned x axis).
std::vector<Eigen::Vector2d> box_footprint(const Eigen::Vector2d& center, double width_m,
                                           double depth_m, double yaw_rad);
// A wall of `thickness_m` centred on the segment a-b.
std::vector<Eigen::Vector2d> wall_footprint(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                            double thickness_m);

double polygon_area(const std::vector<Eigen::Vector2d>& polygon);  // signed, CCW positive
bool point_in_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

}  // namespace laserslam
