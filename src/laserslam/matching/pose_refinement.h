#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// One linearisation of a match's data term at a pose (x, y, theta): its cost (negative
// log-likelihood), Gauss-Newton Hessian and gradient, and what the residual model reports with
// them.
struct PoseLinearization {
  double cost = 0.0;
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  double score = 0.0;             // how well the points fit, in [0, 1]
  std::size_t matched = 0;        // points that contributed a residual
  double squared_error_m2 = 0.0;  // sum of their squared residuals (metres)
};

// What is known of the pose before matching: N(mean, diag(σ_m², σ_m², σ_rad²)).
struct PosePrior {
  Pose2 mean;
  double sigma_m = 0.5;
  double sigma_rad = 0.02;

  Eigen::Vector3d weights() const {
    return {1.0 / (sigma_m * sigma_m), 1.0 / (sigma_m * sigma_m), 1.0 / (sigma_rad * sigma_rad)};
  }
  Eigen::Vector3d residual(const Eigen::Vector3d& pose) const {
    return pose - Eigen::Vector3d(mean.x(), mean.y(), mean.theta());
  }
  // 0.5 rᵀ W r, its Hessian and gradient added to a linearisation.
  double cost(const Eigen::Vector3d& pose) const;
  void add_to(PoseLinearization& lin, const Eigen::Vector3d& pose) const;
};

// A box the refinement may not leave: within radius_m (translation) and radius_rad of a centre.
struct TrustRegion {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  double radius_rad = 0.0;

  Eigen::Vector3d clamp(const Eigen::Vector3d& pose) const;
};

struct PoseRefinementOptions {
  int max_iterations = 15;
  double degeneracy_ratio = 0.01;  // steps only along directions better constrained than this
  // Backtracking (step, step/2, ... 5 times) until the cost drops; off for residuals whose cost
  // is not comparable between poses (ICP re-associates points at every pose).
  bool line_search = true;
  double tolerance_m = 1e-4;  // converged when no point moves farther than this in a step
  std::optional<PosePrior> prior;
  std::optional<TrustRegion> trust_region;
};

using LinearizeAt = std::function<PoseLinearization(const Eigen::Vector3d&)>;
using CostAt = std::function<double(const Eigen::Vector3d&)>;

struct RefinedPose {
  Eigen::Vector3d pose;
  int iterations = 0;
};

// Gauss-Newton from `start` on a pluggable residual (IRLS when the residual reweights, Fitzgibbon
// 2003), plus the prior when given. Steps are restricted to the well-constrained eigen directions
// of the normalised Hessian (Zhang et al. 2016), so that a featureless corridor leaves the pose
// where the start put it along the corridor. `cost` is read only with the line search.
RefinedPose refine_pose(const LinearizeAt& linearize, const CostAt& cost,
                        const Eigen::Vector3d& start, double rotation_scale_m,
                        const PoseRefinementOptions& options);

// Early iterations, with the heading still off, can drift along a direction that turns out
// degenerate at the solution: `pose` with any motion from `start` along the degenerate
// directions of `hessian` taken back (nullopt: there was none to take back).
std::optional<Eigen::Vector3d> without_degenerate_motion(const Eigen::Vector3d& start,
                                                         const Eigen::Vector3d& pose,
                                                         const Eigen::Matrix3d& hessian,
                                                         double rotation_scale_m,
                                                         double degeneracy_ratio);

}  // namespace laserslam
