#pragma once

#include <Eigen/Core>
#include <array>

#include "laserslam/geometry/convex_hull.h"

namespace laserslam {

// A rectangle of any orientation: `length_m` along the axis at `angle_rad` (in (-pi/2, pi/2]),
// `width_m` across it, length >= width.
struct OrientedRectangle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double length_m = 0.0;
  double width_m = 0.0;
  double angle_rad = 0.0;

  Eigen::Vector2d length_axis() const;  // unit vector at angle_rad
  Eigen::Vector2d width_axis() const;   // length axis turned +90°
  double area_m2() const { return length_m * width_m; }
  // Counter-clockwise corners, starting at -length/2, -width/2 in the rectangle's frame.
  std::array<Eigen::Vector2d, 4> corners() const;
  bool contains(const Eigen::Vector2d& point_m, double margin_m = 0.0) const;
};

// A rectangle from any two perpendicular axis extents, normalised so that length >= width and
// the angle lies in (-pi/2, pi/2].
OrientedRectangle make_oriented_rectangle(const Eigen::Vector2d& center_m, double extent_a_m,
                                          double extent_b_m, double angle_a_rad);

// The minimum-area rectangle enclosing a convex polygon (counter-clockwise, as convex_hull
// gives it). One side of the optimum lies on a hull edge (Freeman & Shapira 1975); the rotating
// calipers of Toussaint (1983) visit every edge with the three other extreme vertices advancing
// monotonically, O(n). Fewer than three vertices give a degenerate rectangle (width 0).
OrientedRectangle min_area_rectangle(const Polygon2& hull);

}  // namespace laserslam
