#pragma once

#include <Eigen/Core>
#include <vector>

namespace laserslam {

using Polygon2 = std::vector<Eigen::Vector2d>;

// Convex hull of a point set, counter-clockwise, without repeated or collinear vertices
// (Andrew's monotone chain, O(n log n)). Fewer than three distinct points give those points.
Polygon2 convex_hull(std::vector<Eigen::Vector2d> points);

// Signed area (positive for counter-clockwise vertices), shoelace formula.
double signed_polygon_area(const Polygon2& polygon);

}  // namespace laserslam
