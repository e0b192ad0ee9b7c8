#pragma once

#include <Eigen/Core>
#include <vector>

namespace laserslam {

// RMS distance of the points from the origin of their frame: the lever arm that makes a rotation
// comparable with a translation (a turn by θ moves a typical point by θ times it).
double rotation_scale(const std::vector<Eigen::Vector2d>& points);

// The eigen-decomposition of a pose Hessian in (x, y, θ · lever arm), where the three directions
// are in one unit and so comparable.
struct NormalisedEigen {
  Eigen::Matrix3d vectors;  // columns, in normalised coordinates
  Eigen::Vector3d values;   // ascending
  Eigen::Matrix3d scale;    // diag(1, 1, 1 / lever arm): normalised -> (x, y, theta)
};
NormalisedEigen normalised_eigen(const Eigen::Matrix3d& hessian, double rotation_scale_m);

// Whether the k-th eigen direction is degenerate: its information below degeneracy_ratio of the
// best constrained one's (Zhang et al. 2016, "On degeneracy of optimization-based state
// estimation problems": a corridor along its axis, a round room in rotation).
bool is_degenerate(const NormalisedEigen& eigen, int k, double degeneracy_ratio);

// What a match says about the pose, from the Hessian of its data term (no prior).
struct MatchInformation {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // the Hessian, (x, y, theta)
  // Its inverse, with the degenerate directions' variance huge rather than infinite.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // The information without its degenerate directions: what the scan really says (the rest is
  // wall-quantisation noise that a corridor would otherwise pass off as a constraint).
  Eigen::Matrix3d constrained_information = Eigen::Matrix3d::Zero();
  int degenerate_directions = 0;
};
MatchInformation match_information(const Eigen::Matrix3d& hessian, double rotation_scale_m,
                                   double degeneracy_ratio);

}  // namespace laserslam
