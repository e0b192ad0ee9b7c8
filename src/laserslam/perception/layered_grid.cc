#include "laserslam/perception/layered_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laserslam/common/validate.h"
#include "laserslam/grid/ray_traversal.h"

namespace laserslam {
namespace {

enum ScanFlag : std::uint8_t {
  kObstacleHit = 1,
  kLowHit = 2,
  kGroundHit = 4,
  kCrossing = 8,
};

void increment(std::uint16_t& count) {
  if (count < std::numeric_limits<std::uint16_t>::max()) ++count;
}

// Brings a part of the cell to `pass`; false when the cell already holds a later pass.
bool enter_pass(std::int32_t& cell_pass, int pass, std::uint16_t& first, std::uint16_t& second) {
  if (cell_pass > pass) return false;
  if (cell_pass < pass) {
    cell_pass = pass;
    first = 0;
    second = 0;
  }
  return true;
}

// Marks `flag` for the scan `serial`; true the first time the scan does so in the cell.
bool mark(LayeredCell& value, std::uint32_t serial, std::uint8_t flag) {
  if (value.scan_serial != serial) {
    value.scan_serial = serial;
    value.scan_flags = 0;
  }
  if ((value.scan_flags & flag) != 0) return false;
  value.scan_flags |= flag;
  return true;
}

}  // namespace

const char* lawn_layer_name(LawnLayer layer) {
  switch (layer) {
    case LawnLayer::kUnknown:
      return "unknown";
    case LawnLayer::kFree:
      return "free";
    case LawnLayer::kLowObject:
      return "low_object";
    case LawnLayer::kObstacle:
      return "obstacle";
  }
  return "?";
}

void LayeredGridOptions::validate() const {
  require_in_range(resolution_m, 0.005, 2.0, "resolution_m");
  require_in_range(level_tilt_rad, 0.0, 0.5, "level_tilt_rad");
  require_in_range(min_obstacle_hits, 1, 10000, "min_obstacle_hits");
  require_in_range(min_low_object_hits, 1, 10000, "min_low_object_hits");
  require_in_range(obstacle_ratio, 0.0, 1.0, "obstacle_ratio");
  require_in_range(low_object_ratio, 0.0, 1.0, "low_object_ratio");
  require_in_range(refute_margin_m, 0.0, 1.0, "refute_margin_m");
}

LayeredGrid::LayeredGrid(LayeredGridOptions options) : options_((options.validate(), options)) {}

std::uint64_t LayeredGrid::tile_key(int tile_x, int tile_y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(tile_x)) << 32) |
         static_cast<std::uint32_t>(tile_y);
}

LayeredCell& LayeredGrid::touch(const Cell& cell) {
  auto& tile = tiles_[tile_key(cell.x >> kTileBits, cell.y >> kTileBits)];
  if (!tile) tile = std::make_unique<Tile>();
  if (!bounds_) {
    bounds_ = {cell, cell};
  } else {
    bounds_->first = {std::min(bounds_->first.x, cell.x), std::min(bounds_->first.y, cell.y)};
    bounds_->second = {std::max(bounds_->second.x, cell.x), std::max(bounds_->second.y, cell.y)};
  }
  const auto index = static_cast<std::size_t>(((cell.y & (kTileSize - 1)) << kTileBits) |
                                              (cell.x & (kTileSize - 1)));
  return (*tile)[index];
}

const LayeredCell* LayeredGrid::find(const Cell& cell) const {
  const auto it = tiles_.find(tile_key(cell.x >> kTileBits, cell.y >> kTileBits));
  if (it == tiles_.end()) return nullptr;
  const auto index = static_cast<std::size_t>(((cell.y & (kTileSize - 1)) << kTileBits) |
                                              (cell.x & (kTileSize - 1)));
  const LayeredCell& value = (*it->second)[index];
  return (value.obstacle_pass < 0 && value.surface_pass < 0) ? nullptr : &value;
}

LawnLayer LayeredGrid::layer(const Cell& cell) const {
  const LayeredCell* value = find(cell);
  if (value == nullptr) return LawnLayer::kUnknown;
  const double obstacle = value->obstacle_hits;
  if (value->obstacle_hits >= options_.min_obstacle_hits &&
      obstacle >= options_.obstacle_ratio * (obstacle + value->crossings)) {
    return LawnLayer::kObstacle;
  }
  const double low = value->low_hits;
  if (value->low_hits >= options_.min_low_object_hits &&
      low >= options_.low_object_ratio * (low + value->ground_hits)) {
    return LawnLayer::kLowObject;
  }
  if (value->crossings > 0 || value->ground_hits > 0 || value->obstacle_hits > 0 ||
      value->low_hits > 0) {
    return LawnLayer::kFree;
  }
  return LawnLayer::kUnknown;
}

std::optional<std::pair<Cell, Cell>> LayeredGrid::bounds() const { return bounds_; }

bool LayeredGrid::is_current(const StoredPoint& point) const {
  const LayeredCell* value = find(point.cell);
  if (value == nullptr) return false;
  return point.height_class == HeightClass::kObstacle ? value->obstacle_pass == point.pass
                                                      : value->surface_pass == point.pass;
}

void LayeredGrid::insert(const ProjectedGimbalScan& scan, int pass) {
  ++serial_;
  // End points first, so that a ray crossing a cell where this scan also ended a beam does not
  // count against it (hits win, as in the occupancy grid's inserter).
  insert_end_points(scan, pass);
  refute_older_low_objects(scan, pass);
  // A level ray crossing a cell shows that no tall obstacle stands there (see the options for
  // tilted ones), where it runs near the laser's height (the platform may pitch).
  if (std::abs(scan.tilt_rad) > options_.level_tilt_rad) return;
  const auto time = static_cast<float>(scan.timestamp_s);
  for (const auto& point : scan.points) insert_crossings(scan, point.point_m, true, pass, time);
  for (const auto& end : scan.free_ends_m) insert_crossings(scan, end, false, pass, time);
}

void LayeredGrid::insert_end_points(const ProjectedGimbalScan& scan, int pass) {
  const auto time = static_cast<float>(scan.timestamp_s);
  for (const auto& point : scan.points) {
    const Cell cell = cell_of(point.point_m.head<2>());
    LayeredCell& value = touch(cell);
    bool accepted = false;
    switch (point.height_class) {
      case HeightClass::kObstacle:
        accepted = enter_pass(value.obstacle_pass, pass, value.obstacle_hits, value.crossings);
        if (accepted && mark(value, serial_, kObstacleHit)) increment(value.obstacle_hits);
        break;
      case HeightClass::kLowObject:
        accepted = enter_pass(value.surface_pass, pass, value.low_hits, value.ground_hits);
        if (accepted && value.low_hits == 0) value.low_top_m = 0.0F;
        if (accepted && mark(value, serial_, kLowHit)) increment(value.low_hits);
        if (accepted) {
          value.low_top_m = std::max(value.low_top_m, static_cast<float>(point.height_m));
        }
        break;
      case HeightClass::kGround:
        accepted = enter_pass(value.surface_pass, pass, value.low_hits, value.ground_hits);
        if (accepted && mark(value, serial_, kGroundHit)) increment(value.ground_hits);
        break;
    }
    if (!accepted) continue;
    value.last_seen_s = std::max(value.last_seen_s, time);
    points_.push_back({point.point_m.cast<float>(), cell, static_cast<float>(point.height_m), time,
                       static_cast<float>(scan.tilt_rad), pass, point.height_class});
  }
}

void LayeredGrid::insert_crossings(const ProjectedGimbalScan& scan, const Eigen::Vector3d& end,
                                   bool ends_in_hit, int pass, float time) {
  const Eigen::Vector3d& origin = scan.origin_m;
  const double threshold_z = scan.ground_z_m + scan.crossing_height_m;
  Eigen::Vector3d stop = end;
  bool reaches_end = true;
  if (end.z() < threshold_z) {
    if (origin.z() <= threshold_z) return;
    stop = origin + (origin.z() - threshold_z) / (origin.z() - end.z()) * (end - origin);
    reaches_end = false;
  }
  const Cell end_cell = cell_of(end.head<2>());
  traverse_ray(origin.head<2>(), stop.head<2>(), options_.resolution_m, [&](const Cell& cell) {
    if (ends_in_hit && reaches_end && cell == end_cell) return;
    LayeredCell& value = touch(cell);
    if (value.scan_serial == serial_ &&
        (value.scan_flags & (kObstacleHit | kLowHit | kGroundHit)) != 0) {
      return;
    }
    if (!mark(value, serial_, kCrossing)) return;
    if (!enter_pass(value.obstacle_pass, pass, value.obstacle_hits, value.crossings)) return;
    increment(value.crossings);
    value.last_seen_s = std::max(value.last_seen_s, time);
  });
}

void LayeredGrid::refute_older_low_objects(const ProjectedGimbalScan& scan, int pass) {
  if (tiles_.empty()) return;
  const Eigen::Vector3d& origin = scan.origin_m;
  const Eigen::Vector2d origin_xy = origin.head<2>();
  const auto time = static_cast<float>(scan.timestamp_s);
  const auto low_ray = [&](const Eigen::Vector3d& end, bool ends_in_hit) {
    const Eigen::Vector2d end_xy = end.head<2>();
    const Eigen::Vector2d along = end_xy - origin_xy;
    const double length2 = along.squaredNorm();
    if (length2 <= 0.0) return;
    const Cell end_cell = cell_of(end_xy);
    traverse_ray(origin_xy, end_xy, options_.resolution_m, [&](const Cell& cell) {
      if (ends_in_hit && cell == end_cell) return;
      const LayeredCell* seen = find(cell);
      if (seen == nullptr || seen->surface_pass < 0 || seen->surface_pass >= pass ||
          seen->low_hits == 0) {
        return;
      }
      // The ray's height above the ground over the cell's centre.
      const Eigen::Vector2d center((cell.x + 0.5) * options_.resolution_m,
                                   (cell.y + 0.5) * options_.resolution_m);
      const double t = std::clamp((center - origin_xy).dot(along) / length2, 0.0, 1.0);
      const double height = origin.z() + t * (end.z() - origin.z()) - scan.ground_z_m;
      if (height > seen->low_top_m - options_.refute_margin_m) return;
      LayeredCell& value = touch(cell);
      enter_pass(value.surface_pass, pass, value.low_hits, value.ground_hits);
      value.low_top_m = 0.0F;
      increment(value.ground_hits);
      value.last_seen_s = std::max(value.last_seen_s, time);
    });
  };
  for (const auto& point : scan.points) low_ray(point.point_m, true);
  for (const auto& end : scan.free_ends_m) low_ray(end, false);
}

}  // namespace laserslam
