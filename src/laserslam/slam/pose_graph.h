#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// A 2D pose graph solved by Gauss-Newton with a sparse Cholesky factorisation (Grisetti,
// Kümmerle, Stachniss, Burgard 2010, "A tutorial on graph-based SLAM", Sec. IV): nodes are
// poses, constraints are measured relative poses between two nodes or absolute poses of one
// node, each with an information matrix in (x, y, theta) of the measurement's frame.
class PoseGraph {
 public:
  std::size_t add_node(const Pose2& initial);
  // Measured pose of node `to` in the frame of node `from`.
  void add_relative(std::size_t from, std::size_t to, const Pose2& measurement,
                    const Eigen::Matrix3d& information);
  // Measured pose of node `node` in the map frame.
  void add_absolute(std::size_t node, const Pose2& measurement, const Eigen::Matrix3d& information);

  // Runs up to `iterations` Gauss-Newton steps (stopping when the largest update is tiny) and
  // returns the number run. Throws std::runtime_error when the system is singular (a node
  // constrained by nothing).
  int optimize(int iterations = 10);
  double chi_squared() const;

  const std::vector<Pose2>& poses() const { return poses_; }
  std::size_t size() const { return poses_.size(); }

 private:
  struct Relative {
    std::size_t from;
    std::size_t to;
    Pose2 measurement;
    Eigen::Matrix3d information;
  };
  struct Absolute {
    std::size_t node;
    Pose2 measurement;
    Eigen::Matrix3d information;
  };
  std::vector<Pose2> poses_;
  std::vector<Relative> relatives_;
  std::vector<Absolute> absolutes_;
};

}  // namespace laserslam
