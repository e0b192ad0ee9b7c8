#include "laserslam/grid/map_export.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/image_file.h"

namespace laserslam {
namespace {

constexpr std::uint8_t kOccupiedPixel = 0;
constexpr std::uint8_t kFreePixel = 254;
constexpr std::uint8_t kUnknownPixel = 205;

}  // namespace

void MapExportOptions::validate() const {
  require_in_range(occupied_probability, 0.5, 1.0, "occupied_probability");
  require_in_range(free_probability, 0.0, 0.5, "free_probability");
  require_non_negative(margin_cells, "margin_cells");
}

CellState cell_state(const OccupancyGrid& grid, const Cell& cell, const MapExportOptions& options) {
  const CellValue value = grid.value(cell);
  if (value == kUnknownCell) return CellState::kUnknown;
  const double p = probability_of(value);
  if (p > options.occupied_probability) return CellState::kOccupied;
  if (p < options.free_probability) return CellState::kFree;
  return CellState::kUnknown;
}

Eigen::Vector2d MapRaster::origin_m() const {
  return {min_cell.x * resolution_m, min_cell.y * resolution_m};
}

Eigen::Vector2d MapRaster::to_pixel(const Eigen::Vector2d& point_m) const {
  const Eigen::Vector2d local = (point_m - origin_m()) / resolution_m;
  return {local.x(), height - local.y()};
}

Cell MapRaster::cell_at_pixel(int x, int y) const {
  return {min_cell.x + x, min_cell.y + (height - 1 - y)};
}

MapRaster raster_for(const OccupancyGrid& grid, const MapExportOptions& options) {
  MapRaster raster;
  raster.resolution_m = grid.resolution_m();
  const auto bounds = grid.known_bounds();
  if (!bounds) {
    raster.width = raster.height = 1;
    return raster;
  }
  const int margin = options.margin_cells;
  raster.min_cell = {bounds->first.x - margin, bounds->first.y - margin};
  raster.width = bounds->second.x - bounds->first.x + 1 + 2 * margin;
  raster.height = bounds->second.y - bounds->first.y + 1 + 2 * margin;
  return raster;
}

GrayImage trinary_image(const OccupancyGrid& grid, const MapRaster& raster,
                        const MapExportOptions& options) {
  GrayImage image(raster.width, raster.height, kUnknownPixel);
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      switch (cell_state(grid, raster.cell_at_pixel(x, y), options)) {
        case CellState::kOccupied:
          image.at(x, y) = kOccupiedPixel;
          break;
        case CellState::kFree:
          image.at(x, y) = kFreePixel;
          break;
        case CellState::kUnknown:
          break;
      }
    }
  }
  return image;
}

GrayImage probability_image(const OccupancyGrid& grid, const MapRaster& raster) {
  GrayImage image(raster.width, raster.height, kUnknownPixel);
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const CellValue value = grid.value(raster.cell_at_pixel(x, y));
      if (value == kUnknownCell) continue;
      image.at(x, y) =
          static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - probability_of(value))));
    }
  }
  return image;
}

MapYaml map_yaml_for(const MapRaster& raster, const std::string& image_name) {
  MapYaml yaml;
  yaml.image = image_name;
  yaml.resolution_m = raster.resolution_m;
  yaml.origin_x_m = raster.origin_m().x();
  yaml.origin_y_m = raster.origin_m().y();
  return yaml;
}

void write_map(const std::filesystem::path& directory, const OccupancyGrid& grid,
               const std::vector<TrajectoryOverlay>& overlays, const MapExportOptions& options,
               const std::string& basename) {
  options.validate();
  const MapRaster raster = raster_for(grid, options);
  const GrayImage trinary = trinary_image(grid, raster, options);
  write_pgm(directory / (basename + ".pgm"), trinary);
  write_map_yaml(directory / (basename + ".yaml"), map_yaml_for(raster, basename + ".pgm"));
  RgbImage picture = RgbImage::from_gray(probability_image(grid, raster));
  for (const auto& overlay : overlays) {
    if (overlay.trajectory == nullptr) continue;
    for (std::size_t i = 1; i < overlay.trajectory->size(); ++i) {
      const Eigen::Vector2d a = raster.to_pixel((*overlay.trajectory)[i - 1].pose.translation());
      const Eigen::Vector2d b = raster.to_pixel((*overlay.trajectory)[i].pose.translation());
      picture.draw_line(a.x(), a.y(), b.x(), b.y(), overlay.color, overlay.thickness_px);
    }
  }
  write_png(directory / (basename + ".png"), picture);
}

OccupancyGrid read_map(const std::filesystem::path& yaml_path) {
  const MapYaml yaml = read_map_yaml(yaml_path);
  const std::filesystem::path image_path = yaml_path.parent_path() / yaml.image;
  const std::string extension = image_path.extension().string();
  const GrayImage image = (extension == ".png") ? read_png_gray(image_path) : read_pgm(image_path);
  if (yaml.origin_yaw_rad != 0.0) {
    throw InputError(yaml_path.string(), 0, "origin", "rotated map origins are not supported");
  }
  // The file's values, not an option: a bad one names the file (GridOptions::validate would
  // throw a ConfigError). Cells are int: an origin or resolution that puts the map's cells beyond
  // +-2^30 is refused rather than converted.
  if (!(yaml.resolution_m <= 10.0)) {
    throw InputError(yaml_path.string(), 0, "resolution", "must be at most 10 m per cell");
  }
  constexpr double kMaxCells = 1 << 30;
  const double x_cells = std::abs(yaml.origin_x_m / yaml.resolution_m) + image.width;
  const double y_cells = std::abs(yaml.origin_y_m / yaml.resolution_m) + image.height;
  if (!(x_cells < kMaxCells && y_cells < kMaxCells)) {
    throw InputError(yaml_path.string(), 0, "origin",
                     "the map lies beyond the grid's reach at this resolution");
  }
  GridOptions options;
  options.resolution_m = yaml.resolution_m;
  OccupancyGrid grid(options);
  const Cell origin = grid.cell_of(
      {yaml.origin_x_m + 0.5 * yaml.resolution_m, yaml.origin_y_m + 0.5 * yaml.resolution_m});
  grid.reserve(origin, {origin.x + image.width - 1, origin.y + image.height - 1});
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double pixel = image.at(x, y) / 255.0;
      const double occupancy = yaml.negate != 0 ? pixel : 1.0 - pixel;
      const Cell cell{origin.x + x, origin.y + (image.height - 1 - y)};
      if (occupancy > yaml.occupied_thresh) {
        grid.set_probability(cell, 0.95);
      } else if (occupancy < yaml.free_thresh) {
        grid.set_probability(cell, 0.05);
      }
    }
  }
  return grid;
}

}  // namespace laserslam
