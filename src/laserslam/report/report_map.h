#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "laserslam/grid/map_export.h"
#include "laserslam/grid/occupancy_grid.h"
#include "laserslam/io/image.h"
#include "laserslam/report/report_data.h"

namespace laserslam {

// The cells of `raster` (as map.pgm shows them), classified by `options`' thresholds.
ReportMap report_map(const OccupancyGrid& grid, const MapRaster& raster,
                     const MapExportOptions& options);

// The colour the page shows a cell byte in: grey 254 - byte for observed cells (white free,
// black occupied), a bluish grey for unknown ones (never grey, so the two cannot be confused).
Rgb report_cell_color(std::uint8_t byte);
inline constexpr Rgb kReportUnknownColor{200, 204, 214};

// The map as the page loads it: square PNG tiles of `tile_cells` cells and an image pyramid
// above them (each level halves the resolution; a cell of a level is the most occupied of the
// four below, so thin walls stay visible when zoomed out) until one tile holds the whole map.
nlohmann::json report_map_json(const ReportMap& map, int tile_cells = 512);

// One OccupancyGrid tile (kTileSize² cells, in the grid's own tile coordinates) as the live page
// takes it: {"x": tile_x, "y": tile_y, "png": base64}, row 0 at the top.
nlohmann::json grid_tile_json(const OccupancyGrid& grid, int tile_x, int tile_y,
                              const MapExportOptions& options);

}  // namespace laserslam
