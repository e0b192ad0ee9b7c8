#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/matching/distance_field.h"
#include "laserslam/matching/pose_refinement.h"

namespace laserslam {

// The end-point model's per-point terms (Thrun et al., "Probabilistic Robotics", eq. 6.33: a beam
// end point lies N(0, σ²) from the nearest obstacle, mixed with a uniform part of relative weight
// outlier_weight) as functions of the distance d, tabulated (the exp/log pair would otherwise
// dominate the matcher's time): cost ρ(d) = -log(e + w), IRLS weight ρ'(d) / d and
// e = exp(-d²/2σ²).
class EndPointKernel {
 public:
  // to_surfaces: distances to wall surfaces (fine) or between cell centres (coarse).
  EndPointKernel(double sigma_m, double outlier_weight, bool to_surfaces);

  bool to_surfaces() const { return surface_; }
  double cost(double d) const { return at(cost_, d * inverse_step_); }
  double weight(double d) const { return at(weight_, d * inverse_step_); }
  double likelihood(double d) const { return at(likelihood_, d * inverse_step_); }

 private:
  static double at(const std::vector<double>& row, double index) {
    const auto i = static_cast<std::size_t>(index);
    if (i + 1 >= row.size()) return row.back();
    const double fraction = index - static_cast<double>(i);
    return row[i] + fraction * (row[i + 1] - row[i]);
  }
  double inverse_step_ = 0.0;
  std::vector<double> cost_;
  std::vector<double> weight_;
  std::vector<double> likelihood_;
  bool surface_ = false;
};

// The end-point residual of scan points (base frame) in a distance field at a pose: the robust
// cost, its IRLS Gauss-Newton system (bilinear interpolation gives the gradient, for sub-cell
// accuracy) and the mean likelihood as the score; every point counts as matched.
PoseLinearization linearize_end_points(const DistanceField& field,
                                       const std::vector<Eigen::Vector2d>& points,
                                       const Eigen::Vector3d& pose, const EndPointKernel& kernel);
double end_point_cost(const DistanceField& field, const std::vector<Eigen::Vector2d>& points,
                      const Eigen::Vector3d& pose, const EndPointKernel& kernel);

}  // namespace laserslam
