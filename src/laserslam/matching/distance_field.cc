#include "laserslam/matching/distance_field.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {}  // namespace

void DistanceFieldOptions::validate() const {
  require_positive(max_distance_m, "max_distance_m");
  require(max_distance_m <= 5.0, "max_distance_m", "must be at most 5 m");
  require_in_range(occupied_probability, 0.5, 0.999, "occupied_probability");
  require_in_range(free_probability, 0.001, occupied_probability, "free_probability");
}

DistanceField::DistanceField(double resolution_m, const DistanceFieldOptions& options)
    : layer_(kFar) {
  options.validate();
  require_positive(resolution_m, "resolution_m");
  resolution_m_ = resolution_m;
  max_distance_m_ = options.max_distance_m;
  metres_per_code_ = options.max_distance_m / kFar;
  occupied_value_ =
      cell_value_from_log_odds(log_odds_from_probability(options.occupied_probability));
  free_value_ = cell_value_from_log_odds(log_odds_from_probability(options.free_probability));
  auto kernel = std::make_shared<Kernel>();
  const double max_cells = max_distance_m_ / resolution_m_;
  kernel->radius_cells = static_cast<int>(std::ceil(max_cells));
  require(kernel->radius_cells <= 200, "max_distance_m", "must be at most 200 cells");
  const int side = kernel->radius_cells + 1;
  kernel->code_by_offset.resize(static_cast<std::size_t>(side * side));
  for (int dy = 0; dy < side; ++dy) {
    for (int dx = 0; dx < side; ++dx) {
      const double cells = std::hypot(dx, dy);
      const double code = std::round(cells / max_cells * kFar);
      kernel->code_by_offset[static_cast<std::size_t>(dy * side + dx)] =
          static_cast<Code>(std::min<double>(code, kFar));
    }
  }
  for (int dy = -kernel->radius_cells; dy <= kernel->radius_cells; ++dy) {
    for (int dx = -kernel->radius_cells; dx <= kernel->radius_cells; ++dx) {
      const Code code = kernel->at(dx, dy);
      if (code != kFar) kernel->by_distance.push_back({dx, dy, code});
    }
  }
  std::stable_sort(kernel->by_distance.begin(), kernel->by_distance.end(),
                   [](const Offset& a, const Offset& b) { return a.code < b.code; });
  std::size_t next = 0;
  for (int code = 0; code <= 256; ++code) {
    while (next < kernel->by_distance.size() && kernel->by_distance[next].code < code) ++next;
    kernel->first_with_code[static_cast<std::size_t>(code)] = next;
  }
  kernel_ = std::move(kernel);
}

DistanceField DistanceField::from_grid(const OccupancyGrid& grid,
                                       const DistanceFieldOptions& options) {
  DistanceField field(grid.resolution_m(), options);
  const auto bounds = grid.known_bounds();
  if (!bounds) return field;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
      if (field.is_obstacle(grid.value({x, y}))) field.add_obstacle({x, y});
    }
  }
  return field;
}

void DistanceField::add_obstacle(const Cell& cell) {
  const Kernel& kernel = *kernel_;
  const int r = kernel.radius_cells;
  layer_.reserve({cell.x - r, cell.y - r}, {cell.x + r, cell.y + r});
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const Code code = kernel.at(dx, dy);
      if (code == kFar) continue;
      const Cell target{cell.x + dx, cell.y + dy};
      // Read first: writing a shared tile copies it, so only real changes may write.
      if (code < layer_.value(target)) layer_.mutable_value(target) = code;
    }
  }
}

void DistanceField::update(const InsertionChanges& changes) {
  if (!changes.became_free.empty()) {
    const Kernel& kernel = *kernel_;
    std::vector<Cell> removed;
    for (const Cell& freed : changes.became_free) {
      if (!is_obstacle_cell(freed)) continue;  // fell below the free level, was never an obstacle
      layer_.mutable_value(freed) = kFar;
      removed.push_back(freed);
    }
    // Only cells exactly as far from a removed obstacle as their distance says may have had it as
    // their nearest one (its Voronoi cell, a thin strip for a wall); they search again, outwards
    // from their old distance, so the search usually ends at the next cell of the wall.
    std::vector<std::pair<Cell, Code>> affected;
    for (const Cell& obstacle : removed) {
      for (const Offset& offset : kernel.by_distance) {
        const Cell cell{obstacle.x + offset.dx, obstacle.y + offset.dy};
        if (offset.code != 0 && layer_.value(cell) == offset.code)
          affected.push_back({cell, offset.code});
      }
    }
    std::sort(affected.begin(), affected.end());
    affected.erase(std::unique(affected.begin(), affected.end(),
                               [](const auto& a, const auto& b) { return a.first == b.first; }),
                   affected.end());
    for (const auto& [cell, old_code] : affected) {
      const Code code = nearest_obstacle_code(cell, old_code);
      if (code != layer_.value(cell)) layer_.mutable_value(cell) = code;
    }
    // A removed obstacle's own cell is now as far as its nearest remaining neighbour.
    for (const Cell& cell : removed) {
      const Code code = nearest_obstacle_code(cell, 1);
      if (code != layer_.value(cell)) layer_.mutable_value(cell) = code;
    }
  }
  for (const Cell& cell : changes.became_occupied) {
    if (!is_obstacle_cell(cell)) add_obstacle(cell);
  }
}

DistanceField::Code DistanceField::nearest_obstacle_code(const Cell& cell, Code at_least) const {
  const Kernel& kernel = *kernel_;
  for (std::size_t i = kernel.first_with_code[at_least]; i < kernel.by_distance.size(); ++i) {
    const Offset& offset = kernel.by_distance[i];
    if (layer_.value({cell.x + offset.dx, cell.y + offset.dy}) == 0) return offset.code;
  }
  return kFar;
}

DistanceField::Sample DistanceField::sample(const Eigen::Vector2d& point_m) const {
  using Layer = TiledLayer<Code>;
  const double u = point_m.x() / resolution_m_ - 0.5;
  const double v = point_m.y() / resolution_m_ - 0.5;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int x0 = static_cast<int>(fu);
  const int y0 = static_cast<int>(fv);
  const double ax = u - fu;
  const double ay = v - fv;
  double c00 = 0.0;
  double c10 = 0.0;
  double c01 = 0.0;
  double c11 = 0.0;
  if ((x0 & Layer::kTileMask) != Layer::kTileMask && (y0 & Layer::kTileMask) != Layer::kTileMask) {
    // All four cells in one tile: the common case.
    const Layer::Tile* tile = layer_.tile(x0 >> Layer::kTileBits, y0 >> Layer::kTileBits);
    if (tile == nullptr) return {max_distance_m_, Eigen::Vector2d::Zero()};
    const std::size_t i = Layer::index_in_tile({x0, y0});
    c00 = (*tile)[i];
    c10 = (*tile)[i + 1];
    c01 = (*tile)[i + Layer::kTileSize];
    c11 = (*tile)[i + Layer::kTileSize + 1];
  } else {
    c00 = layer_.value({x0, y0});
    c10 = layer_.value({x0 + 1, y0});
    c01 = layer_.value({x0, y0 + 1});
    c11 = layer_.value({x0 + 1, y0 + 1});
  }
  const double bottom = c00 + ax * (c10 - c00);
  const double top = c01 + ax * (c11 - c01);
  Sample result;
  result.distance_m = (bottom + ay * (top - bottom)) * metres_per_code_;
  const double scale = metres_per_code_ / resolution_m_;
  result.gradient = {((1.0 - ay) * (c10 - c00) + ay * (c11 - c01)) * scale, (top - bottom) * scale};
  return result;
}

}  // namespace laserslam
