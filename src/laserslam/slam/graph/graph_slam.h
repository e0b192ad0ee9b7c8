#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/slam/graph/graph_constraints.h"
#include "laserslam/slam/graph/local_slam.h"
#include "laserslam/slam/graph/loop_closure.h"
#include "laserslam/slam/motion_model.h"
#include "laserslam/slam/pose_graph.h"

namespace laserslam {

struct GraphSlamOptions {
  LoopClosureOptions loop_closure;
  // The graph is solved every this many nodes, beside the front end (the result is applied a
  // fixed number of nodes later, so it never depends on how fast the thread ran), and at the end.
  std::size_t optimize_every_n_nodes = 25;
  bool background = true;
  // Front-end constraints (node in its submaps): the match's information times this, plus a
  // floor that keeps every submap tied to its nodes when matching failed.
  double intra_submap_information_scale = 0.1;
  double intra_submap_floor_sigma_m = 0.5;
  double intra_submap_floor_sigma_rad = 0.1;
  // The front end can fail (a fast turn, a crowd): its constraints have a robust loss too, so
  // that closures which agree with each other can break the chain where it went wrong.
  RobustLoss intra_submap_loss = RobustLoss::kDcs;
  double intra_submap_loss_scale = 5.0;
  // Odometry between consecutive nodes (the front end's motion without odometry), with this
  // noise: it carries the graph along directions the scans leave open (a corridor's axis).
  MotionModelOptions odometry{0.1, 0.1, 0.05, 0.1, 0.3, 0.01, 0.005};
  PoseGraphSolveOptions solve{10, 1e-6, 1e-6};
  int final_iterations = 50;
  std::size_t threads = 0;  // 0: all cores; never changes a result

  template <typename Visitor>
  void visit(Visitor& v) {
    v("loop_closure", loop_closure);
    v("optimize_every_n_nodes", optimize_every_n_nodes);
    v("background", background);
    v("intra_submap_information_scale", intra_submap_information_scale);
    v("intra_submap_floor_sigma_m", intra_submap_floor_sigma_m);
    v("intra_submap_floor_sigma_rad", intra_submap_floor_sigma_rad);
    v("intra_submap_loss", intra_submap_loss);
    v("intra_submap_loss_scale", intra_submap_loss_scale);
    v("odometry", odometry);
    v("solve_iterations", solve.max_iterations);
    v("final_iterations", final_iterations);
    v("threads", threads);
  }
  void validate() const;
};

// A loop closure the back end took, for reports: when, which node and submap, where the match
// put the node, and the weight the robust loss left it at the end (1: agrees, near 0: rejected).
struct LoopClosureEvent {
  std::size_t node = 0;
  std::size_t submap = 0;
  double timestamp_s = 0.0;
  Pose2 relative;
  double score = 0.0;
  double weight = 1.0;
};

// A loop closure as a shortcut along the trajectory: the node at `node_path_m` was tied to the
// submap whose last node lies at `submap_path_m`. How far a node can have drifted from a submap
// is bounded by the path between them, through at most one such shortcut.
struct PathTie {
  double node_path_m = 0.0;
  double submap_path_m = 0.0;
};

// The path between a node and a submap (at the given path lengths) along the trajectory, or
// back to a tie, across it and on to the submap, whichever is shorter.
double drift_path_m(double node_path_m, double submap_path_m, const std::vector<PathTie>& ties);

struct GraphSlamStatistics {
  std::size_t nodes = 0;
  std::size_t submaps = 0;
  std::size_t optimizations = 0;
  std::size_t closure_searches = 0;  // node-submap pairs searched
  std::size_t closure_matches = 0;   // of those, matched
  std::size_t closures_taken = 0;    // passed the geometric checks
  double optimization_s = 0.0;       // time spent solving (all threads)
  double search_s = 0.0;             // time spent searching for closures
};

// The back end (Hess et al. 2016, Sec. V; Karto and slam_toolbox do the same with scan chains):
// nodes and submaps are the unknowns; each node is tied to the submaps it went into by the front
// end's match, to its predecessor by odometry, and, when its scan is found in an older finished
// submap outside its local window, by a loop closure. The graph is solved with a robust loss
// every few nodes in the background and once at the end.
class GraphSlam {
 public:
  GraphSlam(const GraphSlamOptions& options, const ScanMapOptions& map);
  ~GraphSlam();
  GraphSlam(const GraphSlam&) = delete;
  GraphSlam& operator=(const GraphSlam&) = delete;

  void add_node(LocalNode node);
  // Waits for the background work, searches the last nodes and solves the graph to the end.
  void finish();

  std::size_t node_count() const { return nodes_.size(); }
  // Global poses of the nodes (the latest solution, and the local poses carried over since).
  Pose2 node_pose(std::size_t node) const { return poses_.nodes[node]; }
  Pose2 submap_pose(std::size_t submap) const { return poses_.submaps[submap]; }
  double node_timestamp_s(std::size_t node) const { return nodes_[node]->timestamp_s; }
  Pose2 node_local_pose(std::size_t node) const { return nodes_[node]->local_pose; }
  const std::vector<LoopClosureEvent>& loop_closures() const { return closures_; }
  const GraphSlamStatistics& statistics() const { return statistics_; }
  // The map of every node's scan at its global pose.
  OccupancyGrid build_map() const;
  // One node's scan into `grid` at the node's global pose (a map kept up to date node by node).
  void insert_node_scan(std::size_t node, OccupancyGrid& grid) const;

 private:
  struct SubmapRecord {
    std::shared_ptr<const Submap> submap;
    std::size_t last_node = 0;
  };
  struct Job;
  struct JobResult;
  struct Running;  // the background job and its result to come
  class Worker;

  void add_submaps(const LocalNode& node);
  Job make_job(std::vector<std::size_t> search_nodes) const;
  void apply(JobResult result);
  Pose2 to_global(const Pose2& local) const;

  GraphSlamOptions options_;
  ScanMapOptions map_;
  ScanInserter inserter_;
  MotionModel odometry_;
  std::vector<std::shared_ptr<const LocalNode>> nodes_;
  std::vector<SubmapRecord> submaps_;
  std::vector<SubmapConstraint> submap_constraints_;
  std::vector<NodeConstraint> node_constraints_;
  GraphPoses poses_;
  std::vector<double> path_m_;  // path length along the local trajectory at each node
  std::vector<PathTie> ties_;   // the closures taken, as shortcuts between path lengths
  Pose2 local_to_global_;       // from the latest solution
  std::vector<std::size_t> unsearched_;
  std::vector<LoopClosureEvent> closures_;
  GraphSlamStatistics statistics_;
  std::unique_ptr<Worker> worker_;
  std::unique_ptr<Running> running_;
};

}  // namespace laserslam
