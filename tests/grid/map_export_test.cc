#include "laserslam/grid/map_export.h"

#include <gtest/gtest.h>

#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

TEST(MapExport, WritesMapServerFilesThatReadBack) {
  testing::TemporaryDirectory dir;
  GridOptions options;
  options.resolution_m = 0.1;
  OccupancyGrid grid(options);
  grid.set_probability({-3, 2}, 0.95);  // occupied
  grid.set_probability({4, -1}, 0.05);  // free
  grid.set_probability({0, 0}, 0.55);   // observed but undecided: unknown
  MapExportOptions export_options;
  export_options.margin_cells = 2;
  const Trajectory path{{0, Pose2(-0.25, 0.25, 0)}, {1, Pose2(0.45, -0.05, 0)}};
  write_map(dir.path(), grid, {{&path, {255, 0, 0}, 1}}, export_options);

  const MapYaml yaml = read_map_yaml(dir / "map.yaml");
  EXPECT_EQ(yaml.image, "map.pgm");
  EXPECT_DOUBLE_EQ(yaml.resolution_m, 0.1);
  EXPECT_NEAR(yaml.origin_x_m, -0.5, 1e-12);  // cell -3 minus 2 margin cells
  EXPECT_NEAR(yaml.origin_y_m, -0.3, 1e-12);  // cell -1 minus 2
  const GrayImage pgm = read_pgm(dir / "map.pgm");
  EXPECT_EQ(pgm.width, 4 + 3 + 1 + 4);
  EXPECT_EQ(pgm.height, 2 + 1 + 1 + 4);
  // Pixel of cell (x, y): column x - min_x, row (height - 1) - (y - min_y).
  EXPECT_EQ(pgm.at(-3 + 5, pgm.height - 1 - (2 + 3)), 0);
  EXPECT_EQ(pgm.at(4 + 5, pgm.height - 1 - (-1 + 3)), 254);
  EXPECT_EQ(pgm.at(0 + 5, pgm.height - 1 - (0 + 3)), 205);
  EXPECT_EQ(read_png_rgb(dir / "map.png").width, pgm.width);

  const OccupancyGrid back = read_map(dir / "map.yaml");
  EXPECT_GT(back.probability({-3, 2}), 0.9);
  EXPECT_LT(back.probability({4, -1}), 0.1);
  EXPECT_FALSE(back.is_known({0, 0}));
  EXPECT_DOUBLE_EQ(back.resolution_m(), 0.1);
}

}  // namespace
}  // namespace laserslam
