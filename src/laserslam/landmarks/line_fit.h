#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace laserslam {

// Total least squares line through points: the line through the centroid along the principal
// direction of their scatter.
struct LineFit {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();     // unit, direction turned +90°
  std::size_t points = 0;
  double sum_squared_residuals_m2 = 0.0;  // squared distances to the line
  double spread_m2 = 0.0;                 // Σ t², t = position along the line from the centroid

  double rms_m() const;
  // Variances of the normal offset at the centroid and of the direction, for points with
  // independent noise of standard deviation `noise_m` across the line.
  double offset_variance(double noise_m) const;
  double angle_variance(double noise_m) const;
};

// Needs at least two distinct points.
std::optional<LineFit> fit_line(const std::vector<Eigen::Vector2d>& points, std::size_t first,
                                std::size_t count);

struct LineIntersection {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};

// Where two fitted lines cross, with the covariance propagated from each line's offset and
// direction uncertainty (first order). nullopt for (nearly) parallel lines.
std::optional<LineIntersection> intersect(const LineFit& a, double noise_a_m, const LineFit& b,
                                          double noise_b_m);

}  // namespace laserslam
