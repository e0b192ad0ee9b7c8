#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// How a constraint's squared Mahalanobis error s = eᵀ Ω e enters the cost: as it is, or through
// a robust function ρ(s) that grows more slowly for large errors, so that one wrong loop closure
// cannot pull a whole map apart. Solved by iteratively reweighted least squares (each iteration
// weighs the constraint by ρ'(s)).
enum class RobustLoss {
  kNone,    // ρ(s) = s
  kHuber,   // quadratic up to √s = k, linear beyond
  kCauchy,  // ρ(s) = k² log(1 + s / k²)
  // Dynamic covariance scaling (Agarwal, Tipaldi, Spinello, Stachniss, Burgard 2013, "Robust
  // map optimization using dynamic covariance scaling", eq. 14): the closed form of switchable
  // constraints, scale = min(1, 2Φ / (Φ + s)) with Φ = k²; a gross outlier's weight falls as 1/s².
  kDcs,
};
inline std::array<std::pair<RobustLoss, std::string_view>, 4> enum_names(RobustLoss) {
  return {{{RobustLoss::kNone, "none"},
           {RobustLoss::kHuber, "huber"},
           {RobustLoss::kCauchy, "cauchy"},
           {RobustLoss::kDcs, "dcs"}}};
}

struct RobustKernel {
  RobustLoss loss = RobustLoss::kNone;
  double scale = 1.0;  // k: the error (in standard deviations, √s) where the loss turns robust

  double cost(double squared_error) const;    // ρ(s)
  double weight(double squared_error) const;  // ρ'(s)
};

struct PoseGraphSolveOptions {
  int max_iterations = 20;
  // Stop when no pose moves by more than this (m, or rad for the heading).
  double step_tolerance = 1e-6;
  // Levenberg-Marquardt damping λ, relative to the largest diagonal entry of the system.
  double initial_damping = 1e-6;
};

struct PoseGraphSolveSummary {
  int iterations = 0;
  double cost_before = 0.0;  // Σ ρ(s) over the constraints
  double cost_after = 0.0;
};

// A 2D pose graph solved by Levenberg-Marquardt over sparse Cholesky factorisations (Grisetti,
// Kümmerle, Stachniss, Burgard 2010, "A tutorial on graph-based SLAM", Sec. IV): nodes are
// poses, constraints are measured relative poses between two nodes or absolute poses of one
// node, each with an information matrix in (x, y, theta) of the measurement's frame and a
// robust kernel. Fixed nodes hold still (the gauge); without any, absolute constraints must fix
// the graph in the map frame.
class PoseGraph {
 public:
  PoseGraph();
  ~PoseGraph();
  PoseGraph(PoseGraph&&) noexcept;
  PoseGraph& operator=(PoseGraph&&) noexcept;
  PoseGraph(const PoseGraph& other);
  PoseGraph& operator=(const PoseGraph& other);

  std::size_t add_node(const Pose2& initial);
  void set_pose(std::size_t node, const Pose2& pose) { poses_[node] = pose; }
  void set_fixed(std::size_t node, bool fixed = true);
  // Measured pose of node `to` in the frame of node `from`. Returns the constraint's index.
  std::size_t add_relative(std::size_t from, std::size_t to, const Pose2& measurement,
                           const Eigen::Matrix3d& information, const RobustKernel& kernel = {});
  // Measured pose of node `node` in the map frame.
  std::size_t add_absolute(std::size_t node, const Pose2& measurement,
                           const Eigen::Matrix3d& information, const RobustKernel& kernel = {});

  void set_kernel(std::size_t constraint, const RobustKernel& kernel) {
    constraints_[constraint].kernel = kernel;
  }
  const RobustKernel& kernel(std::size_t constraint) const {
    return constraints_[constraint].kernel;
  }

  PoseGraphSolveSummary solve(const PoseGraphSolveOptions& options = {});
  // Gauss-Newton steps (no damping), as before: returns the number run. Throws
  // std::runtime_error when the system is singular (a node constrained by nothing).
  int optimize(int iterations = 10);
  double chi_squared() const;  // Σ s, without the robust kernels
  double cost() const;         // Σ ρ(s)

  // The weight ρ'(s) the robust kernel gives constraint `index` at the current poses (1 for a
  // constraint that agrees or has no kernel, near 0 for one the solution rejects).
  double constraint_weight(std::size_t index) const;
  // Its squared Mahalanobis error s at the current poses.
  double constraint_squared_error(std::size_t index) const;

  const std::vector<Pose2>& poses() const { return poses_; }
  std::size_t size() const { return poses_.size(); }
  std::size_t constraint_count() const { return constraints_.size(); }

 private:
  struct Constraint {
    std::size_t from = 0;  // the node of an absolute constraint
    std::size_t to = 0;
    bool absolute = false;
    Pose2 measurement;
    Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
    RobustKernel kernel;
  };
  struct Linearization;
  struct Assembly;
  Linearization linearize() const;
  Assembly& assembly(const Linearization& lin);
  Eigen::Vector3d error(const Constraint& constraint) const;

  std::vector<Pose2> poses_;
  std::vector<bool> fixed_;
  std::vector<Constraint> constraints_;
  // The structure of the normal equations and its symbolic factorisation, kept from one solve
  // to the next while no node or constraint is added (the robust kernels may change).
  std::unique_ptr<Assembly> assembly_;
};

}  // namespace laserslam
