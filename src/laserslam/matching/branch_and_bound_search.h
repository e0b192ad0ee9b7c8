#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/grid/cell.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/matching/distance_field.h"
#include "laserslam/matching/search_window.h"

namespace laserslam {

// The grids a branch-and-bound search scores against (Hess, Kohler, Rapp, Andor 2016, "Real-time
// loop closure in 2D LIDAR SLAM", Sec. V.C): level 0 is a likelihood field of the map,
// exp(−d² / 2σ²) of the distance d to the nearest obstacle, in [0, 255]; level h holds at each
// cell the maximum of level 0 over the 2^h × 2^h cells at and above it (eq. 14), so that one
// lookup per point bounds the score of every pose offset a node of height h stands for.
//
// A point in space the map never observed is neither evidence for a pose nor against it: it
// scores `unknown_score` (a point in observed free space, 0). A scan that shares only part of
// its view with a submap (a robot passing the edge of a mapped area) then still scores its
// shared part, and a wrong pose that throws points into known free space scores low.
struct PrecomputationOptions {
  int depth = 7;
  double likelihood_sigma_m = 0.075;
  double unknown_score = 0.3;
};

class PrecomputationStack {
 public:
  // Covers the cells [min_cell, max_cell] of a submap's grid and distance field.
  PrecomputationStack(const OccupancyGrid& grid, const DistanceField& field, const Cell& min_cell,
                      const Cell& max_cell, const PrecomputationOptions& options);

  int depth() const { return static_cast<int>(levels_.size()); }
  double resolution_m() const { return resolution_m_; }
  // Level `level` at cell (x, y); the unknown score outside the covered cells.
  std::uint8_t value(int level, int x, int y) const {
    const int ix = x - origin_.x;
    const int iy = y - origin_.y;
    if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return outside_;
    return levels_[static_cast<std::size_t>(level)]
                  [static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(ix)];
  }
  std::size_t bytes() const;

  // The raw grid of a level, row-major from origin() over width() × height() cells, and what
  // every cell outside it holds (for the search's inner loop, which checks bounds once per scan).
  const std::uint8_t* level_data(int level) const {
    return levels_[static_cast<std::size_t>(level)].data();
  }
  const Cell& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t outside_value() const { return outside_; }

 private:
  double resolution_m_ = 0.05;
  std::uint8_t outside_ = 0;
  Cell origin_;  // the cell of index (0, 0)
  int width_ = 0;
  int height_ = 0;
  std::vector<std::vector<std::uint8_t>> levels_;
};

struct BranchAndBoundMatch {
  Pose2 pose;
  double score = 0.0;  // mean level-0 value at the points, in [0, 1]
};

struct BranchAndBoundOptions {
  double min_score = 0.5;
  // Poses are ranked by score minus edge_penalty · ((Δx² + Δy²) / L² + Δθ² / A²) for a window of
  // ± L, ± A: among alignments that explain the scan about equally well (a corridor's repeated
  // doors, a partial view), the one nearer the prediction wins. The penalty of a subtree is the
  // least over its poses, so the search stays exact for the penalised score.
  double edge_penalty = 0.0;
  // Poses within these of `excluded_pose` are not candidates (the search for a rival of a match
  // already found: a corridor's other stretch, a room's mirror image).
  std::optional<Pose2> excluded_pose;
  double excluded_radius_m = 0.0;
  double excluded_radius_rad = 0.0;
  // Stop at the first pose that scores above min_score: whether one exists, not which is best
  // (a rival search asks no more).
  bool any_above_min_score = false;
};

// The points rotated to every angle step of a search and discretised to the cells of a stack
// (Cartographer's DiscreteScans): made once for a scan, a guess and a window, and searched as
// often as the options change (a match, then its rival).
struct DiscreteScans {
  struct AtAngle {
    double angle_rad = 0.0;
    double offset_rad = 0.0;  // from the initial heading
    std::vector<Cell> cells;  // in the stack's index frame (origin() at (0, 0))
    Cell min_cell;            // their bounding box
    Cell max_cell;
  };
  Pose2 initial;
  SearchWindow window;
  double resolution_m = 0.05;
  std::vector<AtAngle> angles;
};
DiscreteScans discretize_scans(const PrecomputationStack& stack,
                               const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                               const SearchWindow& window);

// The best pose within `window` around `initial` of the points (base frame) in the map of
// `stack`, scoring at least `min_score`, by depth-first branch and bound over the window's cell
// offsets at every angle step (Hess et al. 2016, Algorithm 3): exact on the cell lattice, and
// fast because whole subtrees are dropped when their bound falls below the best found so far.
// The angle step makes the farthest point move by about one cell (eq. 7). nullopt: no pose
// scores options.min_score (after the penalty).
std::optional<BranchAndBoundMatch> branch_and_bound_search(
    const PrecomputationStack& stack, const std::vector<Eigen::Vector2d>& points,
    const Pose2& initial, const SearchWindow& window, const BranchAndBoundOptions& options);
// The same search over scans already discretised (empty scans: nullopt).
std::optional<BranchAndBoundMatch> branch_and_bound_search(const PrecomputationStack& stack,
                                                           const DiscreteScans& scans,
                                                           const BranchAndBoundOptions& options);

}  // namespace laserslam
