#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/slam/pose_graph.h"

namespace laserslam {

// A measured pose of a node in the frame of a submap: from the front end (the node went into
// the submap) or from a loop closure (the node's scan matched the finished submap later on).
struct SubmapConstraint {
  enum class Kind { kIntraSubmap, kLoopClosure };
  std::size_t submap = 0;
  std::size_t node = 0;
  Pose2 relative;  // node in the submap's frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  Kind kind = Kind::kIntraSubmap;
  RobustKernel kernel;
  double score = 0.0;  // the match's score (loop closures)
};

// The measured motion between two nodes (odometry, or the front end's own motion without it).
struct NodeConstraint {
  std::size_t from = 0;
  std::size_t to = 0;
  Pose2 relative;  // `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
};

// The unknowns of the graph: a global pose per node and per submap.
struct GraphPoses {
  std::vector<Pose2> nodes;
  std::vector<Pose2> submaps;
};

struct GraphSolution {
  GraphPoses poses;
  std::vector<double> loop_weights;  // robust weight of each loop closure, in constraint order
  PoseGraphSolveSummary summary;
};

// A matcher's information about a pose, taken in the map frame's (x, y, theta), expressed in
// the pose's own frame, where a relative constraint's error is measured (Grisetti et al. 2010,
// eq. 30: e = t2v(Z⁻¹ X_i⁻¹ X_j) has its translation in the measured pose's frame).
Eigen::Matrix3d information_in_body_frame(const Eigen::Matrix3d& map_frame_information,
                                          const Pose2& pose);

// Solves the graph from `initial` (node 0 held fixed: the gauge), the sparse pose-graph problem
// of Hess et al. 2016, Sec. V (eq. 2, with the robust loss of each constraint). A redescending
// loss (Cauchy, DCS) judges a closure by its error where the solve starts, where a true closure
// that must pull the graph a long way looks as bad as a false one; so its scale starts wide
// enough for every constraint to count and narrows by thirds to the configured one (graduated
// non-convexity, Yang, Antonante, Tzoumas, Carlone 2020): the constraints that agree pull the
// graph together first, and one the others contradict is left with a large error when the scale
// narrows.
GraphSolution solve_graph(const GraphPoses& initial,
                          const std::vector<SubmapConstraint>& submap_constraints,
                          const std::vector<NodeConstraint>& node_constraints,
                          const PoseGraphSolveOptions& options);

}  // namespace laserslam
