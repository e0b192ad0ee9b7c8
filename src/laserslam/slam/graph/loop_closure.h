#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/matching/branch_and_bound_search.h"
#include "laserslam/matching/scan_matcher.h"
#include "laserslam/slam/graph/submap.h"
#include "laserslam/slam/pose_graph.h"

namespace laserslam {

struct LoopClosureOptions {
  bool enabled = true;
  // Which finished submaps a node is searched in: those with a node within this of the node's
  // estimate, nearest first, at most this many, and none that holds one of the node's
  // last `local_window_nodes` predecessors (that neighbourhood is the front end's).
  double max_candidate_distance_m = 15.0;
  std::size_t max_candidates_per_node = 3;
  std::size_t local_window_nodes = 30;
  std::size_t search_every_nth_node = 1;
  // Branch-and-bound search (Hess et al. 2016): depth of the precomputation stack and the width
  // of the likelihood field it starts from.
  int branch_and_bound_depth = 7;
  double likelihood_sigma_m = 0.075;
  // What a point in space the submap never saw scores (PrecomputationOptions), and the share of
  // the points that must land in observed space for the refined score to count.
  double unknown_score = 0.3;
  double min_overlap = 0.2;
  // The search window grows with the path travelled since the node's part of the graph was last
  // tied to an older part (by an accepted closure): the drift the front end can have gathered.
  double linear_window_floor_m = 1.0;
  double linear_window_per_m = 0.03;
  double linear_window_max_m = 7.0;
  double angular_window_floor_rad = 0.2;
  double angular_window_per_m = 0.004;
  double angular_window_max_rad = 3.15;  // π or more: the whole circle
  // Scores (mean likelihood at the points, in [0, 1]) a match needs: of the search, then of the
  // refined pose against the submap's distance field, over the points in its observed space.
  double min_search_score = 0.35;
  double min_match_score = 0.35;
  // How much score a pose at the edge of the window must give up to one at its centre
  // (BranchAndBoundOptions::edge_penalty).
  double edge_penalty = 0.1;
  // A match is ambiguous, and dropped, when another pose of the window at least
  // ambiguity_radius_m or ambiguity_radius_rad away scores above unknown_score + ambiguity_ratio
  // of what the match scores above it (a featureless hall, a row of identical doors).
  double ambiguity_ratio = 0.9;
  double ambiguity_radius_m = 0.3;
  double ambiguity_radius_rad = 0.05;
  // Geometric checks. A match that moves its node by no more than the `agree_*` bounds agrees
  // with the graph and is taken; a larger correction is taken only once
  // `corroborating_matches` matches of other nodes imply the same correction (their relative
  // poses agree within consistency_translation_m + consistency_per_m · path between them, and
  // consistency_rotation_rad); until then it waits `pending_nodes` nodes.
  double agree_translation_m = 0.1;
  double agree_rotation_rad = 0.05;
  std::size_t corroborating_matches = 2;
  double consistency_translation_m = 0.15;
  double consistency_per_m = 0.02;
  double consistency_rotation_rad = 0.05;
  std::size_t pending_nodes = 40;
  // The constraint: the match's information (without degenerate directions) times this, and a
  // robust loss, so that a wrong closure that slipped through cannot pull the map apart.
  double information_scale = 0.1;
  RobustLoss loss = RobustLoss::kDcs;
  double loss_scale = 3.0;
  // Precomputation stacks kept (least recently used dropped). Only CPU and memory depend on it,
  // never the result: 16 costs no CPU against 32 on raw ACES, CSAIL, Intel and noisy
  // freiburg-campus and saves 130 MB of the campus run's 1.1 GB (8 saves 220 MB, 5 % more CPU
  // on Intel).
  std::size_t cached_submaps = 16;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("enabled", enabled);
    v("max_candidate_distance_m", max_candidate_distance_m);
    v("max_candidates_per_node", max_candidates_per_node);
    v("local_window_nodes", local_window_nodes);
    v("search_every_nth_node", search_every_nth_node);
    v("branch_and_bound_depth", branch_and_bound_depth);
    v("likelihood_sigma_m", likelihood_sigma_m);
    v("unknown_score", unknown_score);
    v("min_overlap", min_overlap);
    v("linear_window_floor_m", linear_window_floor_m);
    v("linear_window_per_m", linear_window_per_m);
    v("linear_window_max_m", linear_window_max_m);
    v("angular_window_floor_rad", angular_window_floor_rad);
    v("angular_window_per_m", angular_window_per_m);
    v("angular_window_max_rad", angular_window_max_rad);
    v("min_search_score", min_search_score);
    v("min_match_score", min_match_score);
    v("edge_penalty", edge_penalty);
    v("ambiguity_ratio", ambiguity_ratio);
    v("ambiguity_radius_m", ambiguity_radius_m);
    v("ambiguity_radius_rad", ambiguity_radius_rad);
    v("agree_translation_m", agree_translation_m);
    v("agree_rotation_rad", agree_rotation_rad);
    v("corroborating_matches", corroborating_matches);
    v("consistency_translation_m", consistency_translation_m);
    v("consistency_per_m", consistency_per_m);
    v("consistency_rotation_rad", consistency_rotation_rad);
    v("pending_nodes", pending_nodes);
    v("information_scale", information_scale);
    v("loss", loss);
    v("loss_scale", loss_scale);
    v("cached_submaps", cached_submaps);
  }
  void validate() const;

  SearchWindow window_after(double path_since_tied_m) const;
};

// A node's scan found in a finished submap.
struct LoopClosureMatch {
  std::size_t node = 0;
  std::size_t submap = 0;
  Pose2 relative;  // the node in the submap's frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double search_score = 0.0;
  double match_score = 0.0;  // over the points in the submap's observed space
  double overlap = 0.0;      // share of the points there
};

// Searches `points` (base frame) in `submap` around `local_guess` (the node's pose in the
// submap's local frame), by branch and bound over `window` then Gauss-Newton against the
// submap's distance field; nullopt when either score is too low.
std::optional<LoopClosureMatch> match_in_submap(const std::vector<Eigen::Vector2d>& points,
                                                const Pose2& local_guess,
                                                const SearchWindow& window, const Submap& submap,
                                                const PrecomputationStack& stack,
                                                const ScanMatcher& matcher,
                                                const LoopClosureOptions& options);

// The geometric checks on matches, in node order: each is taken, left waiting for others that
// imply the same correction, or dropped when it has waited too long.
class LoopClosureFilter {
 public:
  explicit LoopClosureFilter(const LoopClosureOptions& options) : options_(options) {}

  // The node and submap global poses as the graph estimates them, and the path length along
  // the trajectory at each node (for how far apart two nodes are).
  struct Estimate {
    const std::vector<Pose2>* nodes = nullptr;
    const std::vector<Pose2>* submaps = nullptr;
    const std::vector<double>* path_m = nullptr;
  };
  // The matches to take now (their own and those waiting that they corroborate).
  std::vector<LoopClosureMatch> filter(const std::vector<LoopClosureMatch>& matches,
                                       const Estimate& estimate);
  std::size_t waiting() const { return pending_.size(); }

 private:
  bool agrees_with_graph(const LoopClosureMatch& match, const Estimate& estimate) const;
  bool consistent(const LoopClosureMatch& a, const LoopClosureMatch& b,
                  const Estimate& estimate) const;

  LoopClosureOptions options_;
  std::deque<LoopClosureMatch> pending_;
};

}  // namespace laserslam
