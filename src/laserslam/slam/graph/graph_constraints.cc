#include "laserslam/slam/graph/graph_constraints.h"

#include <algorithm>
#include <cmath>

namespace laserslam {

Eigen::Matrix3d information_in_body_frame(const Eigen::Matrix3d& map_frame_information,
                                          const Pose2& pose) {
  // δ_map = M δ_body with M = diag(R(theta), 1), so Ω_body = Mᵀ Ω_map M.
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = pose.rotation();
  return m.transpose() * map_frame_information * m;
}

GraphSolution solve_graph(const GraphPoses& initial,
                          const std::vector<SubmapConstraint>& submap_constraints,
                          const std::vector<NodeConstraint>& node_constraints,
                          const PoseGraphSolveOptions& options) {
  GraphSolution solution;
  const std::size_t nodes = initial.nodes.size();
  PoseGraph graph;
  for (const Pose2& pose : initial.nodes) graph.add_node(pose);
  for (const Pose2& pose : initial.submaps) graph.add_node(pose);
  if (nodes > 0) graph.set_fixed(0);
  std::vector<std::size_t> loop_indices;
  for (const SubmapConstraint& c : submap_constraints) {
    if (c.node >= nodes || c.submap >= initial.submaps.size()) continue;
    const std::size_t index =
        graph.add_relative(nodes + c.submap, c.node, c.relative, c.information, c.kernel);
    if (c.kind == SubmapConstraint::Kind::kLoopClosure) loop_indices.push_back(index);
  }
  for (const NodeConstraint& c : node_constraints) {
    if (c.from >= nodes || c.to >= nodes) continue;
    graph.add_relative(c.from, c.to, c.relative, c.information);
  }
  std::vector<std::size_t> redescending;
  std::vector<RobustKernel> final_kernels;
  for (std::size_t i = 0; i < graph.constraint_count(); ++i) {
    const RobustLoss loss = graph.kernel(i).loss;
    if (loss == RobustLoss::kCauchy || loss == RobustLoss::kDcs) {
      redescending.push_back(i);
      final_kernels.push_back(graph.kernel(i));
    }
  }
  // The first scale makes every robust constraint an inlier (the largest error where the solve
  // starts); each next one is a third of it, down to the configured scales.
  double widest = 1.0;
  for (std::size_t k = 0; k < redescending.size(); ++k) {
    widest = std::max(widest, std::sqrt(graph.constraint_squared_error(redescending[k])) /
                                  final_kernels[k].scale);
  }
  std::vector<double> schedule;
  for (double factor = widest; factor > 1.0; factor /= 3.0) schedule.push_back(factor);
  schedule.push_back(1.0);
  for (std::size_t phase = 0; phase < schedule.size(); ++phase) {
    for (std::size_t k = 0; k < redescending.size(); ++k) {
      RobustKernel kernel = final_kernels[k];
      kernel.scale *= schedule[phase];
      graph.set_kernel(redescending[k], kernel);
    }
    const PoseGraphSolveSummary summary = graph.solve(options);
    if (phase == 0) solution.summary.cost_before = summary.cost_before;
    solution.summary.iterations += summary.iterations;
    solution.summary.cost_after = summary.cost_after;
  }
  solution.poses.nodes.assign(graph.poses().begin(), graph.poses().begin() + nodes);
  solution.poses.submaps.assign(graph.poses().begin() + nodes, graph.poses().end());
  for (const std::size_t index : loop_indices) {
    solution.loop_weights.push_back(graph.constraint_weight(index));
  }
  return solution;
}

}  // namespace laserslam
