#include "laserslam/navigation/planning_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/navigation/distance_transform.h"

namespace laserslam {

void PlanningGridOptions::validate() const {
  require_positive(robot_radius_m, "robot_radius_m");
  require_non_negative(safety_margin_m, "safety_margin_m");
  require(comfort_distance_m >= robot_radius_m + safety_margin_m, "comfort_distance_m",
          "must be >= robot_radius_m + safety_margin_m");
  require_non_negative(wall_cost_weight, "wall_cost_weight");
  require_in_range(occupied_probability, 0.5, 1.0, "occupied_probability");
}

PlanningGrid::PlanningGrid(std::vector<std::uint8_t> blocked, int width, int height,
                           double resolution_m, const Eigen::Vector2d& origin_m,
                           const PlanningGridOptions& options)
    : blocked_(std::move(blocked)),
      width_(width),
      height_(height),
      resolution_m_(resolution_m),
      origin_m_(origin_m),
      options_(options) {
  options_.validate();
  require_positive(resolution_m, "resolution_m");
  require(width > 0 && height > 0, "size", "planning grid must not be empty");
  require(blocked_.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
          "size", "blocked raster has the wrong size");
  compute_costs();
}

PlanningGrid PlanningGrid::from_image(const GrayImage& image, double resolution_m,
                                      const Eigen::Vector2d& origin_m,
                                      const PlanningGridOptions& options) {
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(image.width) *
                                    static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      // Image row 0 is the top: grid row height-1-y.
      blocked[static_cast<std::size_t>(image.height - 1 - y) *
                  static_cast<std::size_t>(image.width) +
              static_cast<std::size_t>(x)] = image.at(x, y) < 128 ? 1 : 0;
    }
  }
  return {std::move(blocked), image.width, image.height, resolution_m, origin_m, options};
}

PlanningGrid PlanningGrid::from_occupancy(const OccupancyGrid& grid, const Eigen::Vector2d& min_m,
                                          const Eigen::Vector2d& max_m,
                                          const PlanningGridOptions& options) {
  const double r = grid.resolution_m();
  const Cell low = grid.cell_of(min_m);
  const Cell high = grid.cell_of(max_m);
  const int width = std::max(1, high.x - low.x + 1);
  const int height = std::max(1, high.y - low.y + 1);
  std::vector<std::uint8_t> blocked(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  const double threshold = options.occupied_probability;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Cell cell{low.x + x, low.y + y};
      if (grid.is_known(cell) && grid.probability(cell) >= threshold) {
        blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)] = 1;
      }
    }
  }
  return {std::move(blocked), width, height, r, Eigen::Vector2d(low.x * r, low.y * r), options};
}

PlanningGrid PlanningGrid::with_obstacles_from(const OccupancyGrid& grid) const {
  std::vector<std::uint8_t> blocked = blocked_;
  const double threshold = options_.occupied_probability;
  // Only the observed part of the occupancy grid can add obstacles.
  if (const auto bounds = grid.known_bounds()) {
    for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
      for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
        const Cell source{x, y};
        if (!grid.is_known(source) || grid.probability(source) < threshold) continue;
        const Cell cell = cell_of(grid.cell_center(source));
        if (contains(cell)) blocked[index(cell)] = 1;
      }
    }
  }
  return {std::move(blocked), width_, height_, resolution_m_, origin_m_, options_};
}

bool PlanningGrid::reset_obstacles(const std::vector<std::uint8_t>& base,
                                   const OccupancyGrid& grid) {
  require(base.size() == blocked_.size(), "base", "obstacle raster has the wrong size");
  std::vector<std::uint8_t> blocked = base;
  if (const auto bounds = grid.known_bounds()) {
    for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
      for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
        const Cell source{x, y};
        if (!grid.is_known(source) || grid.probability(source) < options_.occupied_probability) {
          continue;
        }
        const Cell cell = cell_of(grid.cell_center(source));
        if (contains(cell)) blocked[index(cell)] = 1;
      }
    }
  }
  // Obstacles only added: clearances can only fall, and only within comfort_distance_m of a new
  // obstacle does that change a cost or traversability, so only those discs are updated.
  std::vector<std::size_t> added;
  for (std::size_t i = 0; i < blocked.size(); ++i) {
    if (blocked[i] == blocked_[i]) continue;
    if (blocked[i] == 0) {  // one removed: recompute everything
      blocked_ = std::move(blocked);
      compute_costs();
      return true;
    }
    added.push_back(i);
  }
  if (added.empty()) return false;
  const int reach = static_cast<int>(std::ceil(options_.comfort_distance_m / resolution_m_)) + 1;
  if (added.size() * static_cast<std::size_t>((2 * reach + 1) * (2 * reach + 1)) >
      blocked.size() / 4) {
    blocked_ = std::move(blocked);
    compute_costs();
    return true;
  }
  blocked_ = std::move(blocked);
  const auto w = static_cast<std::size_t>(width_);
  for (const std::size_t i : added) {
    const int cx = static_cast<int>(i % w);
    const int cy = static_cast<int>(i / w);
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell cell{cx + dx, cy + dy};
        if (!contains(cell)) continue;
        const double distance = std::max(
            0.0, (std::sqrt(static_cast<double>(dx * dx + dy * dy)) - 0.5) * resolution_m_);
        const std::size_t k = index(cell);
        if (distance >= clearance_m_[k]) continue;
        set_clearance(k, dx == 0 && dy == 0 ? 0.0 : distance);
      }
    }
  }
  return true;
}

Cell PlanningGrid::cell_of(const Eigen::Vector2d& point_m) const {
  return {static_cast<int>(std::floor((point_m.x() - origin_m_.x()) / resolution_m_)),
          static_cast<int>(std::floor((point_m.y() - origin_m_.y()) / resolution_m_))};
}

Eigen::Vector2d PlanningGrid::center(const Cell& cell) const {
  return origin_m_ +
         Eigen::Vector2d((cell.x + 0.5) * resolution_m_, (cell.y + 0.5) * resolution_m_);
}

void PlanningGrid::compute_costs() {
  const std::vector<float> squared = squared_distance_transform(blocked_, width_, height_);
  clearance_m_.resize(squared.size());
  cost_factor_.resize(squared.size());
  traversable_.resize(squared.size());
  for (std::size_t i = 0; i < squared.size(); ++i) {
    // Centre-to-centre distance less half a cell: the distance to the obstacle cell's edge.
    set_clearance(
        i, std::max(0.0, (std::sqrt(static_cast<double>(squared[i])) - 0.5) * resolution_m_));
  }
}

void PlanningGrid::set_clearance(std::size_t i, double clearance) {
  const double inflation = inflation_m();
  const double comfort = options_.comfort_distance_m;
  clearance_m_[i] = static_cast<float>(clearance);
  traversable_[i] = clearance >= inflation ? 1 : 0;
  double factor = 1.0;
  if (clearance < comfort && comfort > inflation) {
    const double closeness = std::clamp((comfort - clearance) / (comfort - inflation), 0.0, 1.0);
    factor += options_.wall_cost_weight * closeness * closeness;
  }
  cost_factor_[i] = static_cast<float>(factor);
}

double PlanningGrid::segment_cost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Samples at a quarter cell: a segment cannot cross a cell corner unseen at this spacing
  // (inflation is several cells wide, so a blocked region is never thinner than one cell).
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_m_))));
  double cost = 0.0;
  for (int i = 0; i <= samples; ++i) {
    const Cell cell = cell_of(a + (b - a) * (static_cast<double>(i) / samples));
    if (!traversable(cell)) return std::numeric_limits<double>::infinity();
    const double weight = (i == 0 || i == samples) ? 0.5 : 1.0;  // trapezoid rule
    cost += weight * cost_factor(cell) * length / samples;
  }
  return cost;
}

bool PlanningGrid::segment_traversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::isfinite(segment_cost(a, b));
}

std::optional<Cell> PlanningGrid::nearest_traversable(const Cell& cell, int max_cells) const {
  if (traversable(cell)) return cell;
  std::optional<Cell> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int ring = 1; ring <= max_cells; ++ring) {
    for (int dy = -ring; dy <= ring; ++dy) {
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
        const Cell candidate{cell.x + dx, cell.y + dy};
        const double distance = std::hypot(dx, dy);
        if (distance < best_distance && traversable(candidate)) {
          best = candidate;
          best_distance = distance;
        }
      }
    }
    if (best && best_distance <= ring) return best;
  }
  return best;
}

}  // namespace laserslam
