#include "laserslam/matching/pose_refinement.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "laserslam/matching/match_information.h"

namespace laserslam {

double PosePrior::cost(const Eigen::Vector3d& pose) const {
  const Eigen::Vector3d r = residual(pose);
  return 0.5 * r.dot(weights().cwiseProduct(r));
}

void PosePrior::add_to(PoseLinearization& lin, const Eigen::Vector3d& pose) const {
  const Eigen::Vector3d w = weights();
  lin.cost += cost(pose);
  lin.hessian += Eigen::Matrix3d(w.asDiagonal());
  lin.gradient += w.cwiseProduct(residual(pose));
}

Eigen::Vector3d TrustRegion::clamp(const Eigen::Vector3d& pose) const {
  Eigen::Vector3d out = pose;
  const Eigen::Vector2d moved = pose.head<2>() - center.head<2>();
  if (moved.norm() > radius_m) out.head<2>() = center.head<2>() + radius_m / moved.norm() * moved;
  out.z() = std::clamp(pose.z(), center.z() - radius_rad, center.z() + radius_rad);
  return out;
}

namespace {

// The Newton step in the normalised coordinates, along the well-constrained eigenvectors only;
// nullopt when the Hessian holds no information at all.
std::optional<Eigen::Vector3d> constrained_step(const PoseLinearization& lin,
                                                double rotation_scale_m, double degeneracy_ratio) {
  const NormalisedEigen eigen = normalised_eigen(lin.hessian, rotation_scale_m);
  if (!(eigen.values.maxCoeff() > 0.0)) return std::nullopt;
  const Eigen::Vector3d gradient = eigen.scale.transpose() * lin.gradient;
  Eigen::Vector3d step_normalised = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (is_degenerate(eigen, k, degeneracy_ratio) || eigen.values[k] <= 0.0) continue;
    const Eigen::Vector3d v = eigen.vectors.col(k);
    step_normalised -= v * (v.dot(gradient) / eigen.values[k]);
  }
  return Eigen::Vector3d(eigen.scale * step_normalised);
}

}  // namespace

RefinedPose refine_pose(const LinearizeAt& linearize, const CostAt& cost,
                        const Eigen::Vector3d& start, double rotation_scale_m,
                        const PoseRefinementOptions& options) {
  RefinedPose result{start, 0};
  Eigen::Vector3d& pose = result.pose;
  const auto clamped = [&](const Eigen::Vector3d& p) {
    return options.trust_region ? options.trust_region->clamp(p) : p;
  };
  const auto total_cost = [&](const Eigen::Vector3d& p) {
    return cost(p) + (options.prior ? options.prior->cost(p) : 0.0);
  };
  int& iterations = result.iterations;
  for (; iterations < options.max_iterations; ++iterations) {
    PoseLinearization lin = linearize(pose);
    if (options.prior) options.prior->add_to(lin, pose);
    const std::optional<Eigen::Vector3d> newton =
        constrained_step(lin, rotation_scale_m, options.degeneracy_ratio);
    if (!newton) break;
    Eigen::Vector3d step = *newton;
    // Backtracking: accept the first of step, step/2, ... that lowers the cost.
    bool accepted = !options.line_search;
    for (int halving = 0; halving < 5 && !accepted; ++halving) {
      if (total_cost(clamped(pose + step)) < lin.cost) {
        accepted = true;
      } else {
        step *= 0.5;
      }
    }
    if (!accepted) break;
    if (options.trust_region) {
      const Eigen::Vector3d next = clamped(pose + step);
      step = next - pose;
      pose = next;
    } else {
      pose += step;
    }
    // Converged when no point moves by more than the tolerance.
    if (step.head<2>().norm() + std::abs(step.z()) * rotation_scale_m < options.tolerance_m) {
      ++iterations;
      break;
    }
  }
  return result;
}

std::optional<Eigen::Vector3d> without_degenerate_motion(const Eigen::Vector3d& start,
                                                         const Eigen::Vector3d& pose,
                                                         const Eigen::Matrix3d& hessian,
                                                         double rotation_scale_m,
                                                         double degeneracy_ratio) {
  const NormalisedEigen eigen = normalised_eigen(hessian, rotation_scale_m);
  Eigen::Vector3d moved = eigen.scale.inverse() * (pose - start);
  bool projected = false;
  for (int k = 0; k < 3; ++k) {
    if (!is_degenerate(eigen, k, degeneracy_ratio)) continue;
    const Eigen::Vector3d v = eigen.vectors.col(k);
    moved -= v * v.dot(moved);
    projected = true;
  }
  if (!projected) return std::nullopt;
  return Eigen::Vector3d(start + eigen.scale * moved);
}

}  // namespace laserslam
