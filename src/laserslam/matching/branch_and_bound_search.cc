#include "laserslam/matching/branch_and_bound_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

// A node of the search tree: every offset in [dx, dx + 2^level) × [dy, dy + 2^level) cells at
// one angle, with an upper bound of their scores (an exact score at level 0).
struct Candidate {
  int angle = 0;
  int dx = 0;
  int dy = 0;
  int level = 0;
  double score = 0.0;
};

// The points rotated to each angle of the search and discretised to cells of the map, with the
// initial translation applied (Cartographer's DiscreteScans).
struct DiscreteScans {
  std::vector<double> angles_rad;
  std::vector<double> angle_offsets_rad;  // from the initial heading
  std::vector<std::vector<Cell>> cells;   // one set per angle
};

DiscreteScans discretize(const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                         const SearchWindow& window, double resolution_m) {
  double max_range = resolution_m;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  // Hess et al. eq. 7: the step that moves a point at max_range by about one cell.
  const double step = std::acos(
      std::clamp(1.0 - resolution_m * resolution_m / (2.0 * max_range * max_range), -1.0, 1.0));
  const bool full_circle = window.angular_rad >= std::numbers::pi;
  const int half = full_circle ? static_cast<int>(std::ceil(std::numbers::pi / step))
                               : static_cast<int>(std::ceil(window.angular_rad / step));
  const int last = full_circle ? half - 1 : half;
  DiscreteScans scans;
  for (int a = -half; a <= last; ++a) {
    const double theta = initial.theta() + a * step;
    const Pose2 pose(initial.translation(), theta);
    std::vector<Cell> cells;
    cells.reserve(points.size());
    for (const auto& p : points) cells.push_back(cell_of(pose * p, resolution_m));
    scans.angles_rad.push_back(theta);
    scans.angle_offsets_rad.push_back(a * step);
    scans.cells.push_back(std::move(cells));
  }
  return scans;
}

double bound(const PrecomputationStack& stack, const std::vector<Cell>& cells, int level, int dx,
             int dy) {
  int sum = 0;
  for (const Cell& c : cells) sum += stack.value(level, c.x + dx, c.y + dy);
  return static_cast<double>(sum) / (255.0 * static_cast<double>(cells.size()));
}

void sort_by_score(std::vector<Candidate>& candidates) {
  // Stable, with ties in creation order: the result never depends on the sort's internals.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
}

// The least squared offset, in cells, over [low, low + width).
double least_square(int low, int width) {
  if (low <= 0 && low + width > 0) return 0.0;
  const int nearest = low > 0 ? low : low + width - 1;
  return static_cast<double>(nearest) * static_cast<double>(nearest);
}

class Search {
 public:
  Search(const PrecomputationStack& stack, const DiscreteScans& scans, const SearchWindow& window,
         const BranchAndBoundOptions& options, const Pose2& initial)
      : stack_(stack),
        scans_(scans),
        window_cells_(static_cast<int>(std::ceil(window.linear_m / stack.resolution_m()))),
        best_score_(options.min_score),
        options_(options),
        initial_(initial) {
    if (options.edge_penalty > 0.0) {
      const double cells = std::max(window_cells_, 1);
      linear_penalty_ = options.edge_penalty / (cells * cells);
      angular_penalty_ = window.angular_rad > 0.0
                             ? options.edge_penalty / (window.angular_rad * window.angular_rad)
                             : 0.0;
    }
  }

  std::optional<Candidate> run() {
    std::vector<Candidate> candidates = roots();
    descend(candidates);
    return best_;
  }

 private:
  // Depth-first: children in order of their bounds; a subtree is dropped as soon as its bound is
  // no better than the best leaf found (Algorithm 3).
  void descend(std::vector<Candidate>& candidates) {
    sort_by_score(candidates);
    for (const Candidate& candidate : candidates) {
      if (candidate.score <= best_score_) return;
      if (candidate.level == 0) {
        if (excluded(candidate)) continue;
        best_ = candidate;
        best_score_ = candidate.score;
        continue;
      }
      const int level = candidate.level - 1;
      const int half = 1 << level;
      std::vector<Candidate> children;
      children.reserve(4);
      for (int oy = 0; oy <= half; oy += half) {
        for (int ox = 0; ox <= half; ox += half) {
          const int dx = candidate.dx + ox;
          const int dy = candidate.dy + oy;
          if (dx > window_cells_ || dy > window_cells_) continue;
          children.push_back(scored(candidate.angle, dx, dy, level));
        }
      }
      descend(children);
    }
  }

  std::vector<Candidate> roots() const {
    const int top = stack_.depth() - 1;
    const int width = 1 << top;
    std::vector<Candidate> candidates;
    for (std::size_t a = 0; a < scans_.cells.size(); ++a) {
      for (int dy = -window_cells_; dy <= window_cells_; dy += width) {
        for (int dx = -window_cells_; dx <= window_cells_; dx += width) {
          candidates.push_back(scored(static_cast<int>(a), dx, dy, top));
        }
      }
    }
    return candidates;
  }

  bool excluded(const Candidate& leaf) const {
    if (!options_.excluded_pose) return false;
    const double resolution = stack_.resolution_m();
    const Eigen::Vector2d position(initial_.x() + leaf.dx * resolution,
                                   initial_.y() + leaf.dy * resolution);
    const double theta = scans_.angles_rad[static_cast<std::size_t>(leaf.angle)];
    return (position - options_.excluded_pose->translation()).norm() <=
               options_.excluded_radius_m &&
           std::abs(normalize_angle(theta - options_.excluded_pose->theta())) <=
               options_.excluded_radius_rad;
  }

  // The bound of a node: the best score any of its offsets can reach, less the least penalty.
  Candidate scored(int angle, int dx, int dy, int level) const {
    const auto a = static_cast<std::size_t>(angle);
    const int width = 1 << level;
    const double offset = scans_.angle_offsets_rad[a];
    const double penalty = linear_penalty_ * (least_square(dx, width) + least_square(dy, width)) +
                           angular_penalty_ * offset * offset;
    return {angle, dx, dy, level, bound(stack_, scans_.cells[a], level, dx, dy) - penalty};
  }

  const PrecomputationStack& stack_;
  const DiscreteScans& scans_;
  int window_cells_;
  double best_score_;
  double linear_penalty_ = 0.0;   // per squared cell
  double angular_penalty_ = 0.0;  // per squared radian
  const BranchAndBoundOptions& options_;
  Pose2 initial_;
  std::optional<Candidate> best_;
};

}  // namespace

PrecomputationStack::PrecomputationStack(const OccupancyGrid& grid, const DistanceField& field,
                                         const Cell& min_cell, const Cell& max_cell,
                                         const PrecomputationOptions& options)
    : resolution_m_(field.resolution_m()),
      outside_(static_cast<std::uint8_t>(std::lround(255.0 * options.unknown_score))) {
  const int depth = std::max(options.depth, 1);
  // Level h at cell x covers level 0 over [x, x + 2^h): cells up to 2^h − 1 below min_cell can
  // still bound a point that lands there.
  const int reach = (1 << (depth - 1)) - 1;
  origin_ = {min_cell.x - reach, min_cell.y - reach};
  width_ = max_cell.x - origin_.x + 1;
  height_ = max_cell.y - origin_.y + 1;
  const auto cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  const double sigma = options.likelihood_sigma_m;
  std::array<std::uint8_t, 256> likelihood_of_code{};
  for (int code = 0; code < 256; ++code) {
    const double d = field.distance_of_code(static_cast<DistanceField::Code>(code));
    const double value =
        code == DistanceField::kFar ? 0.0 : std::exp(-d * d / (2.0 * sigma * sigma));
    likelihood_of_code[static_cast<std::size_t>(code)] =
        static_cast<std::uint8_t>(std::lround(255.0 * value));
  }
  levels_.assign(static_cast<std::size_t>(depth), std::vector<std::uint8_t>(cells, outside_));
  std::vector<std::uint8_t>& base = levels_[0];
  for (int y = min_cell.y; y <= max_cell.y; ++y) {
    for (int x = min_cell.x; x <= max_cell.x; ++x) {
      const std::uint8_t near = likelihood_of_code[field.code({x, y})];
      base[static_cast<std::size_t>(y - origin_.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x - origin_.x)] =
          grid.is_known({x, y}) ? near : std::max(near, outside_);
    }
  }
  // M_h(x, y) = max of M_{h−1} at (x, y), (x + s, y), (x, y + s), (x + s, y + s), s = 2^(h−1).
  for (int level = 1; level < depth; ++level) {
    const int s = 1 << (level - 1);
    const std::vector<std::uint8_t>& below = levels_[static_cast<std::size_t>(level - 1)];
    std::vector<std::uint8_t>& above = levels_[static_cast<std::size_t>(level)];
    const auto at = [&](int x, int y) -> std::uint8_t {
      if (x >= width_ || y >= height_) return outside_;
      return below[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(x)];
    };
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        above[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
              static_cast<std::size_t>(x)] =
            std::max({at(x, y), at(x + s, y), at(x, y + s), at(x + s, y + s)});
      }
    }
  }
}

std::size_t PrecomputationStack::bytes() const {
  std::size_t total = 0;
  for (const auto& level : levels_) total += level.size();
  return total;
}

std::optional<BranchAndBoundMatch> branch_and_bound_search(
    const PrecomputationStack& stack, const std::vector<Eigen::Vector2d>& points,
    const Pose2& initial, const SearchWindow& window, const BranchAndBoundOptions& options) {
  if (points.empty()) return std::nullopt;
  const double resolution = stack.resolution_m();
  const DiscreteScans scans = discretize(points, initial, window, resolution);
  const std::optional<Candidate> best = Search(stack, scans, window, options, initial).run();
  if (!best) return std::nullopt;
  const auto a = static_cast<std::size_t>(best->angle);
  return BranchAndBoundMatch{Pose2(initial.x() + best->dx * resolution,
                                   initial.y() + best->dy * resolution, scans.angles_rad[a]),
                             bound(stack, scans.cells[a], 0, best->dx, best->dy)};
}

}  // namespace laserslam
