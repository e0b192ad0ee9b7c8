#include "laserslam/report/report_map.h"

#include <algorithm>

#include "laserslam/io/image_file.h"
#include "laserslam/report/base64.h"

namespace laserslam {
namespace {

// One level of the pyramid: bytes, row 0 at the top.
struct ByteRaster {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> cells;
  std::uint8_t at(int x, int y) const {
    return cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)];
  }
};

// Half the resolution: the most occupied observed cell of each 2×2 block, else unknown.
ByteRaster halved(const ByteRaster& level) {
  ByteRaster half{(level.width + 1) / 2, (level.height + 1) / 2, {}};
  half.cells.assign(static_cast<std::size_t>(half.width) * static_cast<std::size_t>(half.height),
                    ReportMap::kUnknown);
  for (int y = 0; y < half.height; ++y) {
    for (int x = 0; x < half.width; ++x) {
      int most = -1;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = 2 * x + dx;
          const int sy = 2 * y + dy;
          if (sx >= level.width || sy >= level.height) continue;
          const std::uint8_t byte = level.at(sx, sy);
          if (byte != ReportMap::kUnknown) most = std::max(most, static_cast<int>(byte));
        }
      }
      if (most >= 0) {
        half.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(half.width) +
                   static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(most);
      }
    }
  }
  return half;
}

std::string tile_png(const ByteRaster& level, int x0, int y0, int width, int height) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.set(x, y, report_cell_color(level.at(x0 + x, y0 + y)));
  }
  return base64_encode(encode_png(image));
}

nlohmann::json level_json(const ByteRaster& level, int factor, int tile_cells) {
  nlohmann::json tiles = nlohmann::json::array();
  for (int y0 = 0; y0 < level.height; y0 += tile_cells) {
    for (int x0 = 0; x0 < level.width; x0 += tile_cells) {
      const int w = std::min(tile_cells, level.width - x0);
      const int h = std::min(tile_cells, level.height - y0);
      tiles.push_back(
          {{"x", x0}, {"y", y0}, {"w", w}, {"h", h}, {"png", tile_png(level, x0, y0, w, h)}});
    }
  }
  return {{"factor", factor}, {"width", level.width}, {"height", level.height}, {"tiles", tiles}};
}

}  // namespace

ReportMap report_map(const OccupancyGrid& grid, const MapRaster& raster,
                     const MapExportOptions& options) {
  ReportMap map;
  map.width_cells = raster.width;
  map.height_cells = raster.height;
  map.resolution_m = raster.resolution_m;
  map.origin_m = raster.origin_m();
  map.occupied_probability = options.occupied_probability;
  map.free_probability = options.free_probability;
  map.cells.assign(static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height),
                   ReportMap::kUnknown);
  std::size_t index = 0;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x, ++index) {
      const CellValue value = grid.value(raster.cell_at_pixel(x, y));
      if (value == kUnknownCell) continue;
      map.cells[index] = report_cell_byte(probability_of(value), options.occupied_probability,
                                          options.free_probability);
    }
  }
  return map;
}

Rgb report_cell_color(std::uint8_t byte) {
  if (byte == ReportMap::kUnknown) return kReportUnknownColor;
  const auto gray = static_cast<std::uint8_t>(254 - byte);
  return {gray, gray, gray};
}

nlohmann::json report_map_json(const ReportMap& map, int tile_cells) {
  nlohmann::json levels = nlohmann::json::array();
  ByteRaster level{map.width_cells, map.height_cells, map.cells};
  int factor = 1;
  while (true) {
    levels.push_back(level_json(level, factor, tile_cells));
    if (level.width <= tile_cells && level.height <= tile_cells) break;
    level = halved(level);
    factor *= 2;
  }
  return {{"width", map.width_cells},
          {"height", map.height_cells},
          {"resolution_m", map.resolution_m},
          {"origin_m", {map.origin_m.x(), map.origin_m.y()}},
          {"occupied_probability", map.occupied_probability},
          {"free_probability", map.free_probability},
          {"levels", levels}};
}

nlohmann::json grid_tile_json(const OccupancyGrid& grid, int tile_x, int tile_y,
                              const MapExportOptions& options) {
  constexpr int kSize = OccupancyGrid::kTileSize;
  RgbImage image(kSize, kSize);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Cell cell{tile_x * kSize + x, tile_y * kSize + (kSize - 1 - y)};
      const CellValue value = grid.value(cell);
      const std::uint8_t byte =
          value == kUnknownCell
              ? ReportMap::kUnknown
              : report_cell_byte(probability_of(value), options.occupied_probability,
                                 options.free_probability);
      image.set(x, y, report_cell_color(byte));
    }
  }
  return {{"x", tile_x}, {"y", tile_y}, {"png", base64_encode(encode_png(image))}};
}

}  // namespace laserslam
