#include "laserslam/report/report_map.h"

#include <gtest/gtest.h>

#include "laserslam/report/base64.h"

namespace laserslam {
namespace {

// The page classifies a byte as occupied when byte / 254 > the occupied threshold and free when
// below the free one (report.js); that must be cell_state()'s class, which map.pgm shows.
TEST(ReportCellByte, KeepsTheClassOfMapPgmForEveryProbability) {
  const MapExportOptions options;
  OccupancyGrid grid;
  for (int i = 0; i <= 10000; ++i) {
    const double p = 0.01 + 0.98 * i / 10000.0;
    grid.set_probability({0, 0}, p);
    const CellState expected = cell_state(grid, {0, 0}, options);
    const std::uint8_t byte = report_cell_byte(
        grid.probability({0, 0}), options.occupied_probability, options.free_probability);
    const double shown = byte / 254.0;
    const CellState page = shown > options.occupied_probability ? CellState::kOccupied
                           : shown < options.free_probability   ? CellState::kFree
                                                                : CellState::kUnknown;
    ASSERT_EQ(page, expected) << "p = " << grid.probability({0, 0});
    ASSERT_NEAR(shown, grid.probability({0, 0}), 1.5 / 254.0);
  }
}

TEST(ReportMap, HoldsTheCellsOfTheRasterRowZeroAtTheTop) {
  OccupancyGrid grid;
  grid.set_probability({0, 0}, 0.9);  // lower left
  grid.set_probability({3, 2}, 0.1);  // upper right
  MapRaster raster;
  raster.min_cell = {0, 0};
  raster.width = 4;
  raster.height = 3;
  raster.resolution_m = grid.resolution_m();
  const ReportMap map = report_map(grid, raster, MapExportOptions{});
  ASSERT_EQ(map.cells.size(), 12U);
  EXPECT_GT(map.cells[2 * 4 + 0] / 254.0, 0.65);  // bottom row, first column
  EXPECT_LT(map.cells[0 * 4 + 3] / 254.0, 0.45);  // top row, last column
  EXPECT_EQ(map.cells[0], ReportMap::kUnknown);
}

TEST(ReportMap, PyramidEndsWithOneTileAndKeepsThinWalls) {
  ReportMap map;
  map.width_cells = 1000;
  map.height_cells = 300;
  map.cells.assign(1000 * 300, 0);                                // free
  for (int y = 0; y < 300; ++y) map.cells[y * 1000 + 501] = 254;  // a one-cell wall
  const nlohmann::json json = report_map_json(map, 256);
  const auto& levels = json.at("levels");
  ASSERT_EQ(levels.size(), 3U);  // 1000 → 500 → 250 cells wide
  EXPECT_EQ(levels[0].at("tiles").size(), 4U * 2U);
  EXPECT_EQ(levels[2].at("tiles").size(), 1U);
  EXPECT_EQ(levels[2].at("factor"), 4);
  EXPECT_EQ(report_cell_color(254)[0], 0);  // the wall is black at every level (most occupied)
}

TEST(ReportCellColor, UnknownIsNeverGrey) {
  const Rgb unknown = report_cell_color(ReportMap::kUnknown);
  EXPECT_NE(unknown[0], unknown[2]);
  for (int byte = 0; byte <= 254; ++byte) {
    const Rgb c = report_cell_color(static_cast<std::uint8_t>(byte));
    EXPECT_EQ(c[0], c[2]);
    EXPECT_EQ(254 - c[0], byte);
  }
}

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace laserslam
