#include "laserslam/perception/lawn_objects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

#include "laserslam/common/validate.h"

namespace laserslam {
namespace {

// The grid's observed box as a dense raster of layers.
struct LayerRaster {
  Cell min;
  int width = 0;
  int height = 0;
  std::vector<LawnLayer> layers;
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};

LayerRaster rasterise(const LayeredGrid& grid) {
  LayerRaster raster;
  const auto bounds = grid.bounds();
  if (!bounds) return raster;
  raster.min = bounds->first;
  raster.width = bounds->second.x - bounds->first.x + 1;
  raster.height = bounds->second.y - bounds->first.y + 1;
  raster.layers.resize(static_cast<std::size_t>(raster.width) *
                       static_cast<std::size_t>(raster.height));
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      raster.layers[raster.index(x, y)] = grid.layer({raster.min.x + x, raster.min.y + y});
    }
  }
  return raster;
}

// The cells of `mask` dilated by a square of `radius` cells.
std::vector<char> dilate(const LayerRaster& raster, const std::vector<char>& mask, int radius) {
  std::vector<char> dilated(mask.size(), 0);
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      if (mask[raster.index(x, y)] == 0) continue;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < raster.width && ny < raster.height) {
            dilated[raster.index(nx, ny)] = 1;
          }
        }
      }
    }
  }
  return dilated;
}

// Fills the holes of `mask` (4-connected regions of empty cells that do not reach the border)
// of at most `max_cells` cells: the unseen top of a flower bed between the curves that the
// tilted scans drew on it, the inside of a table's outline.
std::vector<char> with_holes_filled(const LayerRaster& raster, std::vector<char> mask,
                                    std::size_t max_cells) {
  std::vector<int> visited(mask.size(), 0);
  std::vector<std::size_t> region;
  std::deque<std::pair<int, int>> queue;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const std::size_t start = raster.index(x, y);
      if (mask[start] != 0 || visited[start] != 0) continue;
      region.clear();
      bool border = false;
      visited[start] = 1;
      queue.emplace_back(x, y);
      while (!queue.empty()) {
        const auto [cx, cy] = queue.front();
        queue.pop_front();
        region.push_back(raster.index(cx, cy));
        if (cx == 0 || cy == 0 || cx == raster.width - 1 || cy == raster.height - 1) border = true;
        const std::array<std::pair<int, int>, 4> steps = {{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
        for (const auto& [dx, dy] : steps) {
          const int nx = cx + dx;
          const int ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= raster.width || ny >= raster.height) continue;
          const std::size_t n = raster.index(nx, ny);
          if (mask[n] != 0 || visited[n] != 0) continue;
          visited[n] = 1;
          queue.emplace_back(nx, ny);
        }
      }
      if (!border && region.size() <= max_cells) {
        for (const std::size_t i : region) mask[i] = 1;
      }
    }
  }
  return mask;
}

// Labels (1..count) of the components of `cells` dilated by `radius` cells with small holes
// filled; 0 elsewhere.
struct Regions {
  std::vector<int> labels;
  int count = 0;
};

Regions label_regions(const LayerRaster& raster, const std::vector<char>& cells, int radius,
                      std::size_t max_hole_cells) {
  const std::size_t size = raster.layers.size();
  const std::vector<char> dilated =
      with_holes_filled(raster, dilate(raster, cells, radius), max_hole_cells);
  Regions regions{std::vector<int>(size, 0), 0};
  std::vector<int>& labels = regions.labels;
  int& count = regions.count;
  std::deque<std::pair<int, int>> queue;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      if (dilated[raster.index(x, y)] == 0 || labels[raster.index(x, y)] != 0) continue;
      ++count;
      labels[raster.index(x, y)] = count;
      queue.emplace_back(x, y);
      while (!queue.empty()) {
        const auto [cx, cy] = queue.front();
        queue.pop_front();
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx;
            const int ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= raster.width || ny >= raster.height) continue;
            const std::size_t n = raster.index(nx, ny);
            if (dilated[n] == 0 || labels[n] != 0) continue;
            labels[n] = count;
            queue.emplace_back(nx, ny);
          }
        }
      }
    }
  }
  return regions;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto k =
      static_cast<std::size_t>(std::clamp(fraction * static_cast<double>(values.size() - 1), 0.0,
                                          static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

struct Gathered {
  std::vector<Cell> region;
  std::vector<Eigen::Vector2d> points;
  std::vector<double> heights;
  std::vector<char> level;  // from a level scan
  std::size_t cells = 0;
  double last_seen_s = 0.0;
};

LawnObject make_object(const Gathered& gathered, LawnLayer layer,
                       const ObjectExtractionOptions& options) {
  LawnObject object;
  object.layer = layer;
  object.cells = gathered.cells;
  object.region = gathered.region;
  object.points = gathered.points.size();
  object.last_seen_s = gathered.last_seen_s;
  object.height_m = percentile(gathered.heights, 0.95);
  object.outline = convex_hull(gathered.points);
  object.min_area_rectangle = min_area_rectangle(object.outline);
  // A tall obstacle's outline is where the level scans meet it (the classic 2D outline at the
  // laser's height; tilted scans may reach under an overhang, e.g. to a table's legs). A low
  // object's outline is traced by the points on its vertical faces; those on its top face lie
  // inside and would pull the fitted sides inwards. An object seen at one height only is all
  // outline.
  const double low = percentile(gathered.heights, 0.05);
  std::vector<Eigen::Vector2d> outline_points;
  std::vector<Eigen::Vector2d> level_points;
  for (std::size_t i = 0; i < gathered.points.size(); ++i) {
    if (gathered.level[i] != 0) level_points.push_back(gathered.points[i]);
  }
  if (layer == LawnLayer::kObstacle && level_points.size() >= options.min_points) {
    outline_points = std::move(level_points);
  } else if (object.height_m - low < 2.0 * options.top_margin_m) {
    outline_points = gathered.points;
  } else {
    for (std::size_t i = 0; i < gathered.points.size(); ++i) {
      if (gathered.heights[i] <= object.height_m - options.top_margin_m) {
        outline_points.push_back(gathered.points[i]);
      }
    }
  }
  object.outline_points = outline_points.size();
  object.fitted = fit_rectangle(outline_points, object.min_area_rectangle, options.fit);
  return object;
}

}  // namespace

void ObjectExtractionOptions::validate() const {
  require_in_range(link_distance_m, 0.0, 10.0, "link_distance_m");
  require_in_range(max_hole_area_m2, 0.0, 1e4, "max_hole_area_m2");
  require_in_range(obstacle_clearance_m, 0.0, 10.0, "obstacle_clearance_m");
  require_non_negative(top_margin_m, "top_margin_m");
  require_in_range(level_tilt_rad, 0.0, 0.5, "level_tilt_rad");
  require_positive(fit.initial_gate_m, "fit_initial_gate_m");
  require_positive(fit.min_gate_m, "fit_min_gate_m");
  require_positive(fit.min_side_points, "fit_min_side_points");
  require_in_range(fit.start_band_fraction, 0.0, 0.5, "fit_start_band_fraction");
}

namespace {

// Per raster cell: whether it is an obstacle by the layer rules, and whether it has any
// obstacle-height hit at all.
struct ObstacleMasks {
  std::vector<char> cells;
  std::vector<char> evidence;
};

ObstacleMasks obstacle_masks(const LayeredGrid& grid, const LayerRaster& raster) {
  const std::size_t size = raster.layers.size();
  ObstacleMasks masks{std::vector<char>(size, 0), std::vector<char>(size, 0)};
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const std::size_t i = raster.index(x, y);
      masks.cells[i] = raster.layers[i] == LawnLayer::kObstacle;
      const LayeredCell* cell = grid.find({raster.min.x + x, raster.min.y + y});
      masks.evidence[i] = cell != nullptr && cell->obstacle_hits > 0;
    }
  }
  return masks;
}

// Each region's cells of the layer and its current points of the layer's height class.
std::vector<Gathered> gather(const LayeredGrid& grid, const LayerRaster& raster,
                             const Regions& regions, LawnLayer layer,
                             const ObjectExtractionOptions& options) {
  const std::vector<int>& labels = regions.labels;
  std::vector<Gathered> gathered(static_cast<std::size_t>(regions.count));
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const std::size_t i = raster.index(x, y);
      if (labels[i] > 0 && raster.layers[i] == layer)
        ++gathered[static_cast<std::size_t>(labels[i] - 1)].cells;
    }
  }
  const HeightClass wanted =
      layer == LawnLayer::kObstacle ? HeightClass::kObstacle : HeightClass::kLowObject;
  for (const auto& point : grid.points()) {
    if (point.height_class != wanted || !grid.is_current(point)) continue;
    const int x = point.cell.x - raster.min.x;
    const int y = point.cell.y - raster.min.y;
    if (x < 0 || y < 0 || x >= raster.width || y >= raster.height) continue;
    const std::size_t i = raster.index(x, y);
    // A low point in an obstacle cell is the foot of a tall obstacle, not a low object.
    if (labels[i] == 0 ||
        (layer == LawnLayer::kLowObject && raster.layers[i] == LawnLayer::kObstacle)) {
      continue;
    }
    Gathered& g = gathered[static_cast<std::size_t>(labels[i] - 1)];
    g.points.emplace_back(point.point_m.x(), point.point_m.y());
    g.heights.push_back(point.height_m);
    g.level.push_back(std::abs(point.tilt_rad) <= options.level_tilt_rad ? 1 : 0);
    g.last_seen_s = std::max(g.last_seen_s, static_cast<double>(point.timestamp_s));
  }
  return gathered;
}

// The objects of one layer, most points first.
std::vector<LawnObject> objects_of(const LayeredGrid& grid, const LayerRaster& raster,
                                   const std::vector<char>& cells, LawnLayer layer,
                                   const ObjectExtractionOptions& options) {
  const int radius =
      static_cast<int>(std::ceil(0.5 * options.link_distance_m / grid.resolution_m() - 1e-9));
  const auto max_hole_cells = static_cast<std::size_t>(options.max_hole_area_m2 /
                                                       (grid.resolution_m() * grid.resolution_m()));
  const Regions regions = label_regions(raster, cells, radius, max_hole_cells);
  std::vector<LawnObject> found;
  for (const auto& g : gather(grid, raster, regions, layer, options)) {
    if (g.points.size() < options.min_points || g.cells == 0) continue;
    found.push_back(make_object(g, layer, options));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const LawnObject& a, const LawnObject& b) { return a.points > b.points; });
  return found;
}

}  // namespace

std::vector<LawnObject> extract_objects(const LayeredGrid& grid,
                                        const ObjectExtractionOptions& options) {
  options.validate();
  const LayerRaster raster = rasterise(grid);
  std::vector<LawnObject> objects;
  if (raster.layers.empty()) return objects;
  const std::size_t size = raster.layers.size();
  const ObstacleMasks obstacles = obstacle_masks(grid, raster);
  // Any obstacle-height hit counts here, not only cells that are obstacles by the layer rules:
  // a wall seen once at level is enough to claim the tilted scans' hits at its foot.
  const std::vector<char> near_obstacle = dilate(
      raster, obstacles.evidence,
      static_cast<int>(std::ceil(options.obstacle_clearance_m / grid.resolution_m() - 1e-9)));
  std::vector<char> low_cells(size, 0);
  for (std::size_t i = 0; i < size; ++i) {
    low_cells[i] =
        static_cast<char>(raster.layers[i] == LawnLayer::kLowObject && near_obstacle[i] == 0);
  }
  objects = objects_of(grid, raster, obstacles.cells, LawnLayer::kObstacle, options);
  const std::vector<LawnObject> low =
      objects_of(grid, raster, low_cells, LawnLayer::kLowObject, options);
  objects.insert(objects.end(), low.begin(), low.end());
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i].id = static_cast<int>(i) + 1;
  return objects;
}

}  // namespace laserslam
