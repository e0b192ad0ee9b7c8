#include "laserslam/matching/distance_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

// Surfaces pack a point in the cell (5 bits per axis, 1/32 cell) and the normal's angle in
// [0, pi) (6 bits) into 16 bits; 0 means none seen.
constexpr int kSurfaceSteps = 32;
constexpr int kNormalSteps = 64;
constexpr double kPi = std::numbers::pi;
// Each new hit moves a surface a quarter of the way towards it (a running mean of about the
// last seven hits, so that a wall seen again and again settles where its hits are).
constexpr double kSurfaceGain = 0.25;
// Within this many cells of a surface the distance is measured to the surface itself.
constexpr double kSurfaceReachCells = 3.0;
// Half the length, in cells, of the piece of wall a surface stands for.
constexpr double kSurfaceHalfLengthCells = 0.6;

std::uint16_t pack_surface(double fx, double fy, double normal_angle) {
  const auto q = [](double value, int steps) {
    return std::clamp(static_cast<int>(std::floor(value * steps)), 0, steps - 1);
  };
  const int packed = q(fx, kSurfaceSteps) | (q(fy, kSurfaceSteps) << 5) |
                     (q(normal_angle / kPi, kNormalSteps) << 10);
  return static_cast<std::uint16_t>(packed == 0 ? 1 : packed);
}

double wrap_half_turn(double angle) {  // to [0, pi)
  double wrapped = std::fmod(angle, kPi);
  if (wrapped < 0.0) wrapped += kPi;
  return wrapped >= kPi ? 0.0 : wrapped;
}

std::uint16_t pack_offset(int dx, int dy) {
  return static_cast<std::uint16_t>((dx + 128) | ((dy + 128) << 8));
}

}  // namespace

void DistanceFieldOptions::validate() const {
  require_positive(max_distance_m, "max_distance_m");
  require(max_distance_m <= 5.0, "max_distance_m", "must be at most 5 m");
  require_in_range(occupied_probability, 0.5, 0.999, "occupied_probability");
  require_in_range(free_probability, 0.001, occupied_probability, "free_probability");
}

DistanceField::DistanceField(double resolution_m, const DistanceFieldOptions& options)
    : layer_(kFar), nearest_(0), surfaces_(0) {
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
  const auto side_cells = static_cast<std::size_t>(side);
  kernel->code_by_offset.resize(side_cells * side_cells);
  for (int dy = 0; dy < side; ++dy) {
    for (int dx = 0; dx < side; ++dx) {
      const double cells = std::hypot(dx, dy);
      const double code = std::round(cells / max_cells * kFar);
      kernel->code_by_offset[static_cast<std::size_t>(dy) * side_cells +
                             static_cast<std::size_t>(dx)] =
          static_cast<Code>(std::min<double>(code, kFar));
    }
  }
  for (int dy = -kernel->radius_cells; dy <= kernel->radius_cells; ++dy) {
    for (int dx = -kernel->radius_cells; dx <= kernel->radius_cells; ++dx) {
      const Code code = kernel->at(dx, dy);
      if (code != kFar) {
        kernel->by_distance.push_back({dx, dy, code, dy * TiledLayer<Code>::kTileSize + dx});
      }
    }
  }
  std::stable_sort(kernel->by_distance.begin(), kernel->by_distance.end(),
                   [](const Offset& a, const Offset& b) { return a.code < b.code; });
  std::size_t next = 0;
  for (int code = 0; code <= 256; ++code) {
    while (next < kernel->by_distance.size() && kernel->by_distance[next].code < code) ++next;
    kernel->first_with_code[static_cast<std::size_t>(code)] = next;
  }
  for (int step = 0; step < kNormalSteps; ++step) {
    const double angle = (step + 0.5) / kNormalSteps * kPi;
    kernel->normals.emplace_back(std::cos(angle), std::sin(angle));
  }
  kernel_ = std::move(kernel);
}

DistanceField DistanceField::from_grid(const OccupancyGrid& grid,
                                       const DistanceFieldOptions& options) {
  DistanceField field(grid.resolution_m(), options);
  const auto bounds = grid.known_bounds();
  if (!bounds) return field;
  std::vector<Cell> obstacles;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
      if (field.is_obstacle(grid.value({x, y}))) {
        field.add_obstacle({x, y});
        obstacles.push_back({x, y});
      }
    }
  }
  // A map read from an image has no hits to learn surfaces from: each obstacle gets the
  // direction of the wall its neighbours form (principal axes of the obstacle cells around it).
  for (const Cell& cell : obstacles) {
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    int count = 0;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        if (!field.is_obstacle_cell({cell.x + dx, cell.y + dy})) continue;
        scatter += Eigen::Vector2d(dx, dy) * Eigen::Vector2d(dx, dy).transpose();
        ++count;
      }
    }
    if (count < 3) continue;
    const double along = 0.5 * std::atan2(2.0 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
    field.surfaces_.reserve(cell, cell);
    field.surfaces_.mutable_value(cell) = pack_surface(0.5, 0.5, wrap_half_turn(along + 0.5 * kPi));
  }
  return field;
}

void DistanceField::set(const Cell& cell, const Offset& to_obstacle) {
  layer_.mutable_value(cell) = to_obstacle.code;
  nearest_.mutable_value(cell) = pack_offset(to_obstacle.dx, to_obstacle.dy);
}

bool DistanceField::disc_in_one_tile(const Cell& cell) const {
  constexpr int kMask = TiledLayer<Code>::kTileMask;
  const int r = kernel_->radius_cells;
  return (cell.x & kMask) >= r && (cell.x & kMask) <= kMask - r && (cell.y & kMask) >= r &&
         (cell.y & kMask) <= kMask - r;
}

void DistanceField::add_obstacle(const Cell& cell) {
  const Kernel& kernel = *kernel_;
  const int r = kernel.radius_cells;
  layer_.reserve({cell.x - r, cell.y - r}, {cell.x + r, cell.y + r});
  nearest_.reserve({cell.x - r, cell.y - r}, {cell.x + r, cell.y + r});
  if (disc_in_one_tile(cell)) {
    using Layer = TiledLayer<Code>;
    const int tile_x = cell.x >> Layer::kTileBits;
    const int tile_y = cell.y >> Layer::kTileBits;
    const auto centre = static_cast<int>(Layer::index_in_tile(cell));
    const Layer::Tile* read = layer_.tile(tile_x, tile_y);
    Layer::Tile* codes = nullptr;
    TiledLayer<std::uint16_t>::Tile* nearest = nullptr;
    for (const Offset& offset : kernel.by_distance) {
      const auto i = static_cast<std::size_t>(centre + offset.in_tile);
      const Code current = codes != nullptr ? (*codes)[i] : (read != nullptr ? (*read)[i] : kFar);
      if (offset.code >= current) continue;
      // Writing a shared tile copies it: only the first real change takes the tiles.
      if (codes == nullptr) {
        codes = &layer_.mutable_tile(tile_x, tile_y);
        nearest = &nearest_.mutable_tile(tile_x, tile_y);
      }
      (*codes)[i] = offset.code;
      (*nearest)[i] = pack_offset(-offset.dx, -offset.dy);
    }
    return;
  }
  for (const Offset& offset : kernel.by_distance) {
    const Cell target{cell.x + offset.dx, cell.y + offset.dy};
    // Read first: writing a shared tile copies it, so only real changes may write.
    if (offset.code < layer_.value(target)) set(target, {-offset.dx, -offset.dy, offset.code});
  }
}

void DistanceField::update(const InsertionChanges& changes,
                           const std::vector<Eigen::Vector2d>& hits,
                           const std::vector<float>& normal_angles_rad) {
  for (std::size_t i = 0; i < hits.size(); ++i) {
    add_surface_hit(hits[i], i < normal_angles_rad.size() ? normal_angles_rad[i] : std::nanf(""));
  }
  if (!changes.became_free.empty()) {
    const Kernel& kernel = *kernel_;
    std::vector<Cell> removed;
    for (const Cell& freed : changes.became_free) {
      if (!is_obstacle_cell(freed)) continue;  // fell below the free level, was never an obstacle
      layer_.mutable_value(freed) = kFar;
      removed.push_back(freed);
    }
    // The cells whose nearest obstacle was removed (its Voronoi cell, a thin strip for a wall)
    // search again, outwards from their old distance.
    std::vector<std::pair<Cell, Code>> affected;
    for (const Cell& obstacle : removed) {
      if (disc_in_one_tile(obstacle)) {
        collect_affected_in_tile(obstacle, affected);
        continue;
      }
      for (const Offset& offset : kernel.by_distance) {
        const Cell cell{obstacle.x + offset.dx, obstacle.y + offset.dy};
        if (offset.code != 0 && layer_.value(cell) == offset.code &&
            nearest_.value(cell) == pack_offset(-offset.dx, -offset.dy)) {
          affected.push_back({cell, offset.code});
        }
      }
    }
    std::sort(affected.begin(), affected.end());
    affected.erase(std::unique(affected.begin(), affected.end(),
                               [](const auto& a, const auto& b) { return a.first == b.first; }),
                   affected.end());
    for (const auto& [cell, old_code] : affected)
      set(cell, nearest_obstacle_offset(cell, old_code));
    for (const Cell& cell : removed) set(cell, nearest_obstacle_offset(cell, 1));
  }
  for (const Cell& cell : changes.became_occupied) {
    if (!is_obstacle_cell(cell)) add_obstacle(cell);
  }
}

void DistanceField::collect_affected_in_tile(const Cell& obstacle,
                                             std::vector<std::pair<Cell, Code>>& affected) const {
  using Layer = TiledLayer<Code>;
  const int tile_x = obstacle.x >> Layer::kTileBits;
  const int tile_y = obstacle.y >> Layer::kTileBits;
  const Layer::Tile* codes = layer_.tile(tile_x, tile_y);
  const TiledLayer<std::uint16_t>::Tile* nearest = nearest_.tile(tile_x, tile_y);
  if (codes == nullptr || nearest == nullptr) return;
  const auto centre = static_cast<int>(Layer::index_in_tile(obstacle));
  for (const Offset& offset : kernel_->by_distance) {
    const auto i = static_cast<std::size_t>(centre + offset.in_tile);
    if (offset.code != 0 && (*codes)[i] == offset.code &&
        (*nearest)[i] == pack_offset(-offset.dx, -offset.dy)) {
      affected.push_back({{obstacle.x + offset.dx, obstacle.y + offset.dy}, offset.code});
    }
  }
}

DistanceField::Offset DistanceField::nearest_obstacle_offset(const Cell& cell,
                                                             Code at_least) const {
  const Kernel& kernel = *kernel_;
  if (disc_in_one_tile(cell)) {
    using Layer = TiledLayer<Code>;
    const Layer::Tile* codes = layer_.tile(cell.x >> Layer::kTileBits, cell.y >> Layer::kTileBits);
    if (codes == nullptr) return {0, 0, kFar};
    const auto centre = static_cast<int>(Layer::index_in_tile(cell));
    for (std::size_t i = kernel.first_with_code[at_least]; i < kernel.by_distance.size(); ++i) {
      const Offset& offset = kernel.by_distance[i];
      if ((*codes)[static_cast<std::size_t>(centre + offset.in_tile)] == 0) return offset;
    }
    return {0, 0, kFar};
  }
  for (std::size_t i = kernel.first_with_code[at_least]; i < kernel.by_distance.size(); ++i) {
    const Offset& offset = kernel.by_distance[i];
    if (layer_.value({cell.x + offset.dx, cell.y + offset.dy}) == 0) return offset;
  }
  return {0, 0, kFar};
}

std::optional<Cell> DistanceField::nearest_obstacle(const Cell& cell) const {
  if (layer_.value(cell) == kFar) return std::nullopt;
  const std::uint16_t packed = nearest_.value(cell);
  return Cell{cell.x + (packed & 0xFF) - 128, cell.y + (packed >> 8) - 128};
}

void DistanceField::add_surface_hit(const Eigen::Vector2d& point_m, float normal_angle_rad) {
  const Eigen::Vector2d in_cells = point_m / resolution_m_;
  const Cell cell{static_cast<int>(std::floor(in_cells.x())),
                  static_cast<int>(std::floor(in_cells.y()))};
  const double fx = in_cells.x() - cell.x;
  const double fy = in_cells.y() - cell.y;
  const bool has_normal = std::isfinite(normal_angle_rad);
  const std::uint16_t old = surfaces_.value(cell);
  std::uint16_t packed = 0;
  if (old == 0) {
    if (!has_normal) return;
    packed = pack_surface(fx, fy, wrap_half_turn(normal_angle_rad));
  } else {
    const double ox = ((old & 31) + 0.5) / kSurfaceSteps;
    const double oy = (((old >> 5) & 31) + 0.5) / kSurfaceSteps;
    const double angle = ((old >> 10) + 0.5) / kNormalSteps * kPi;
    double new_angle = angle;
    if (has_normal) {
      new_angle =
          wrap_half_turn(angle + kSurfaceGain * std::remainder(normal_angle_rad - angle, kPi));
    }
    packed = pack_surface(ox + kSurfaceGain * (fx - ox), oy + kSurfaceGain * (fy - oy), new_angle);
  }
  if (packed == old) return;
  surfaces_.reserve(cell, cell);
  surfaces_.mutable_value(cell) = packed;
}

DistanceField::Surface DistanceField::unpack_surface(const Cell& obstacle,
                                                     std::uint16_t packed) const {
  Surface surface;
  surface.point = {(obstacle.x + ((packed & 31) + 0.5) / kSurfaceSteps) * resolution_m_,
                   (obstacle.y + (((packed >> 5) & 31) + 0.5) / kSurfaceSteps) * resolution_m_};
  surface.normal = kernel_->normals[packed >> 10];
  return surface;
}

std::optional<DistanceField::Surface> DistanceField::surface(const Cell& obstacle) const {
  const std::uint16_t packed = surfaces_.value(obstacle);
  if (packed == 0) return std::nullopt;
  return unpack_surface(obstacle, packed);
}

DistanceField::Sample DistanceField::sample_surface(const Eigen::Vector2d& point_m) const {
  const Cell cell{static_cast<int>(std::floor(point_m.x() / resolution_m_)),
                  static_cast<int>(std::floor(point_m.y() / resolution_m_))};
  const Code code = layer_.value(cell);
  if (distance_of_code(code) > kSurfaceReachCells * resolution_m_) return sample(point_m);
  const std::uint16_t offset = nearest_.value(cell);
  const Cell obstacle{cell.x + (offset & 0xFF) - 128, cell.y + (offset >> 8) - 128};
  const std::uint16_t packed = surfaces_.value(obstacle);
  if (packed == 0) return sample(point_m);
  const Surface s = unpack_surface(obstacle, packed);
  const Eigen::Vector2d v = point_m - s.point;
  const Eigen::Vector2d tangent(-s.normal.y(), s.normal.x());
  const double across = s.normal.dot(v);
  const double along = tangent.dot(v);
  const double beyond = std::abs(along) - kSurfaceHalfLengthCells * resolution_m_;
  Sample result;
  if (beyond <= 0.0) {
    result.distance_m = std::abs(across);
    result.gradient = across >= 0.0 ? s.normal : Eigen::Vector2d(-s.normal);
  } else {
    result.distance_m = std::sqrt(across * across + beyond * beyond);
    result.gradient =
        (across * s.normal + beyond * (along >= 0.0 ? tangent : Eigen::Vector2d(-tangent))) /
        std::max(result.distance_m, 1e-12);
  }
  if (result.distance_m > max_distance_m_) return {max_distance_m_, Eigen::Vector2d::Zero()};
  return result;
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
