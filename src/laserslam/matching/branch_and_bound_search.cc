#include "laserslam/matching/branch_and_bound_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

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
  int slot = 0;  // which of its parent's children (where its running sums are kept)
};

constexpr std::size_t kChunk = 16;  // cells summed between two checks of the early stop

// Running sums of a node's bound after each chunk of its cells. A child covers part of its
// parent's offsets at one level lower, so at every cell its value is at most the parent's
// (eq. 14): the parent's sum over the cells left bounds the child's.
struct ChunkSums {
  std::vector<int> running;
};

// The sum of level `level` at the cells shifted by (dx, dy); the bounds of the stack are checked
// once for the whole scan when its bounding box lies inside. Stops early, returning −1, once the
// cells left cannot lift the sum above `limit` (limit −1: never): at most 255 each, or what the
// parent's running sums (if given) leave for them. Writes its own running sums to `out`.
int level_sum(const PrecomputationStack& stack, const DiscreteScans::AtAngle& scan, int level,
              int dx, int dy, int limit, const ChunkSums* parent = nullptr,
              ChunkSums* out = nullptr) {
  const std::uint8_t* data = stack.level_data(level);
  const int width = stack.width();
  const int height = stack.height();
  const bool inside = scan.min_cell.x + dx >= 0 && scan.min_cell.y + dy >= 0 &&
                      scan.max_cell.x + dx < width && scan.max_cell.y + dy < height;
  const std::uint8_t outside = stack.outside_value();
  const std::size_t count = scan.cells.size();
  const int parent_total = parent != nullptr ? parent->running.back() : 0;
  if (out != nullptr) out->running.resize((count + kChunk - 1) / kChunk);
  int sum = 0;
  for (std::size_t begin = 0, chunk = 0; begin < count; begin += kChunk, ++chunk) {
    const std::size_t end = std::min(count, begin + kChunk);
    if (inside) {
      for (std::size_t k = begin; k < end; ++k) {
        const Cell& c = scan.cells[k];
        sum += data[static_cast<std::size_t>(c.y + dy) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(c.x + dx)];
      }
    } else {
      for (std::size_t k = begin; k < end; ++k) {
        const int x = scan.cells[k].x + dx;
        const int y = scan.cells[k].y + dy;
        sum += x < 0 || y < 0 || x >= width || y >= height
                   ? outside
                   : data[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(x)];
      }
    }
    if (out != nullptr) out->running[chunk] = sum;
    const int rest = parent != nullptr ? parent_total - parent->running[chunk]
                                       : 255 * static_cast<int>(count - end);
    if (sum + rest <= limit) return -1;
  }
  return sum;
}

double score_of(int sum, std::size_t count) {
  return static_cast<double>(sum) / (255.0 * static_cast<double>(count));
}

// The largest sum whose penalised score is at most `best` (−1: none): a node whose sum cannot
// exceed it would be dropped anyway, so its bound need not be summed to the end.
int sum_limit(double best, double penalty, std::size_t count) {
  const int most = 255 * static_cast<int>(count);
  const double guess = std::floor((best + penalty) * 255.0 * static_cast<double>(count));
  int limit = guess < -1.0 ? -1 : guess > most ? most : static_cast<int>(guess);
  // The score is monotone in the sum: step to the exact limit of the rounded arithmetic.
  while (limit < most && score_of(limit + 1, count) - penalty <= best) ++limit;
  while (limit >= 0 && score_of(limit, count) - penalty > best) --limit;
  return limit;
}

void sort_by_score(std::span<Candidate> candidates) {
  // Stable, with ties in creation order: the result never depends on the sort's internals. The
  // four children of a node are sorted in place (the same order, without a buffer).
  if (candidates.size() > 4) {
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    return;
  }
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const Candidate moving = candidates[i];
    std::size_t j = i;
    for (; j > 0 && candidates[j - 1].score < moving.score; --j) candidates[j] = candidates[j - 1];
    candidates[j] = moving;
  }
}

// The least squared offset, in cells, over [low, low + width).
double least_square(int low, int width) {
  if (low <= 0 && low + width > 0) return 0.0;
  const int nearest = low > 0 ? low : low + width - 1;
  return static_cast<double>(nearest) * static_cast<double>(nearest);
}

class Search {
 public:
  Search(const PrecomputationStack& stack, const DiscreteScans& scans,
         const BranchAndBoundOptions& options)
      : stack_(stack),
        scans_(scans),
        window_cells_(static_cast<int>(std::ceil(scans.window.linear_m / stack.resolution_m()))),
        best_score_(options.min_score),
        options_(options),
        initial_(scans.initial) {
    const SearchWindow& window = scans.window;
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
  void descend(std::span<Candidate> candidates) {
    sort_by_score(candidates);
    for (const Candidate& candidate : candidates) {
      if (candidate.score <= best_score_ || found_enough()) return;
      if (candidate.level == 0) {
        if (excluded(candidate)) continue;
        best_ = candidate;
        best_score_ = candidate.score;
        continue;
      }
      const int level = candidate.level - 1;
      const int half = 1 << level;
      // A root's running sums are not kept (there are many roots); a lower node's are.
      const ChunkSums* parent =
          candidate.level < stack_.depth() - 1
              ? &sums_[static_cast<std::size_t>(candidate.level)][candidate.slot]
              : nullptr;
      std::array<Candidate, 4> children;
      std::size_t count = 0;
      for (int oy = 0; oy <= half; oy += half) {
        for (int ox = 0; ox <= half; ox += half) {
          const int dx = candidate.dx + ox;
          const int dy = candidate.dy + oy;
          if (dx > window_cells_ || dy > window_cells_) continue;
          if (all_excluded(candidate.angle, dx, dy, level)) continue;
          children[count] = scored(candidate.angle, dx, dy, level, parent,
                                   &sums_[static_cast<std::size_t>(level)][count]);
          children[count].slot = static_cast<int>(count);
          ++count;
        }
      }
      descend(std::span<Candidate>(children.data(), count));
    }
  }

  std::vector<Candidate> roots() const {
    const int top = stack_.depth() - 1;
    const int width = 1 << top;
    std::vector<Candidate> candidates;
    for (std::size_t a = 0; a < scans_.angles.size(); ++a) {
      for (int dy = -window_cells_; dy <= window_cells_; dy += width) {
        for (int dx = -window_cells_; dx <= window_cells_; dx += width) {
          candidates.push_back(scored(static_cast<int>(a), dx, dy, top));
        }
      }
    }
    return candidates;
  }

  bool found_enough() const { return options_.any_above_min_score && best_.has_value(); }

  bool excluded(const Candidate& leaf) const {
    return all_excluded(leaf.angle, leaf.dx, leaf.dy, 0);
  }

  // Whether every offset of a node is an excluded pose. The excluded region is a disk (convex),
  // so a node's square of offsets lies in it when its four corners do. Such a node holds no
  // candidate: skipping it, instead of descending to its leaves to drop them one by one, changes
  // nothing but the time. (Measured on raw ACES it saves little: a rival search costs most
  // because its bar is lower than the match's, not because of the excluded poses.)
  bool all_excluded(int angle, int dx, int dy, int level) const {
    if (!options_.excluded_pose) return false;
    const double theta = scans_.angles[static_cast<std::size_t>(angle)].angle_rad;
    if (std::abs(normalize_angle(theta - options_.excluded_pose->theta())) >
        options_.excluded_radius_rad) {
      return false;
    }
    const int last = (1 << level) - 1;
    const double resolution = stack_.resolution_m();
    for (const int cx : {dx, std::min(dx + last, window_cells_)}) {
      for (const int cy : {dy, std::min(dy + last, window_cells_)}) {
        const Eigen::Vector2d position(initial_.x() + cx * resolution,
                                       initial_.y() + cy * resolution);
        if ((position - options_.excluded_pose->translation()).norm() >
            options_.excluded_radius_m) {
          return false;
        }
      }
    }
    return true;
  }

  // The bound of a node: the best score any of its offsets can reach, less the least penalty.
  // A node that cannot beat the best score so far gets −∞ instead: it sorts after its siblings
  // that can, and is dropped when reached, as it would be with its exact bound (the best score
  // only rises), so the search visits the same nodes and returns the same pose.
  Candidate scored(int angle, int dx, int dy, int level, const ChunkSums* parent = nullptr,
                   ChunkSums* out = nullptr) const {
    const auto a = static_cast<std::size_t>(angle);
    const DiscreteScans::AtAngle& scan = scans_.angles[a];
    const int width = 1 << level;
    const double offset = scan.offset_rad;
    const double penalty = linear_penalty_ * (least_square(dx, width) + least_square(dy, width)) +
                           angular_penalty_ * offset * offset;
    const std::size_t count = scan.cells.size();
    const int sum =
        level_sum(stack_, scan, level, dx, dy, sum_limit(best_score_, penalty, count), parent, out);
    const double score =
        sum < 0 ? -std::numeric_limits<double>::infinity() : score_of(sum, count) - penalty;
    return {angle, dx, dy, level, score};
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
  // The running sums of the children being searched, per level (a node's children at level
  // h are scored before the search goes deeper, which only writes levels below h).
  std::vector<std::array<ChunkSums, 4>> sums_ =
      std::vector<std::array<ChunkSums, 4>>(static_cast<std::size_t>(stack_.depth()));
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

DiscreteScans discretize_scans(const PrecomputationStack& stack,
                               const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                               const SearchWindow& window) {
  const double resolution_m = stack.resolution_m();
  DiscreteScans scans{initial, window, resolution_m, {}};
  if (points.empty()) return scans;
  double max_range = resolution_m;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  // Hess et al. eq. 7: the step that moves a point at max_range by about one cell.
  const double step = std::acos(
      std::clamp(1.0 - resolution_m * resolution_m / (2.0 * max_range * max_range), -1.0, 1.0));
  const bool full_circle = window.angular_rad >= std::numbers::pi;
  const int half = full_circle ? static_cast<int>(std::ceil(std::numbers::pi / step))
                               : static_cast<int>(std::ceil(window.angular_rad / step));
  const int last = full_circle ? half - 1 : half;
  const Cell& origin = stack.origin();
  scans.angles.reserve(static_cast<std::size_t>(half) + static_cast<std::size_t>(last) + 1);
  for (int a = -half; a <= last; ++a) {
    DiscreteScans::AtAngle scan;
    scan.angle_rad = initial.theta() + a * step;
    scan.offset_rad = a * step;
    const Pose2 pose(initial.translation(), scan.angle_rad);
    // pose * p, with the rotation taken once per angle instead of once per point.
    const Eigen::Matrix2d rotation = pose.rotation();
    scan.cells.reserve(points.size());
    for (const auto& p : points) {
      const Cell c = cell_of(pose.translation() + rotation * p, resolution_m);
      scan.cells.push_back({c.x - origin.x, c.y - origin.y});
    }
    scan.min_cell = scan.max_cell = scan.cells.front();
    for (const Cell& c : scan.cells) {
      scan.min_cell = {std::min(scan.min_cell.x, c.x), std::min(scan.min_cell.y, c.y)};
      scan.max_cell = {std::max(scan.max_cell.x, c.x), std::max(scan.max_cell.y, c.y)};
    }
    scans.angles.push_back(std::move(scan));
  }
  return scans;
}

std::optional<BranchAndBoundMatch> branch_and_bound_search(const PrecomputationStack& stack,
                                                           const DiscreteScans& scans,
                                                           const BranchAndBoundOptions& options) {
  if (scans.angles.empty()) return std::nullopt;
  const std::optional<Candidate> best = Search(stack, scans, options).run();
  if (!best) return std::nullopt;
  const DiscreteScans::AtAngle& scan = scans.angles[static_cast<std::size_t>(best->angle)];
  const double resolution = scans.resolution_m;
  return BranchAndBoundMatch{
      Pose2(scans.initial.x() + best->dx * resolution, scans.initial.y() + best->dy * resolution,
            scan.angle_rad),
      score_of(level_sum(stack, scan, 0, best->dx, best->dy, -1), scan.cells.size())};
}

std::optional<BranchAndBoundMatch> branch_and_bound_search(
    const PrecomputationStack& stack, const std::vector<Eigen::Vector2d>& points,
    const Pose2& initial, const SearchWindow& window, const BranchAndBoundOptions& options) {
  return branch_and_bound_search(stack, discretize_scans(stack, points, initial, window), options);
}

}  // namespace laserslam
