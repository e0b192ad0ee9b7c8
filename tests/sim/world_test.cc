// Worlds: footprint validation, world files (YAML), occupancy-map import, rasterisation.
#include "laserslam/sim/world.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/sim/ray_caster.h"
#include "laserslam/sim/world_file.h"
#include "laserslam/sim/world_raster.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;
using testing::write_text_file;

std::string expect_error(const std::filesystem::path& path) {
  try {
    load_world_file(path);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

TEST(Footprint, SimplePolygonsPassAndBadOnesSayWhy) {
  EXPECT_FALSE(footprint_problem(rectangle_footprint({0, 0}, {2, 1})));
  EXPECT_FALSE(footprint_problem({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));  // concave
  EXPECT_EQ(*footprint_problem({{0, 0}, {1, 0}}), "a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(*footprint_problem({{0, 0}, {1, 1}, {1, 0}, {0, 1}}),
            "self-intersecting: edges 0 and 2 cross");
  EXPECT_EQ(*footprint_problem({{0, 0}, {1, 0}, {2, 0}}), "polygon has zero area");
  EXPECT_EQ(*footprint_problem({{0, 0}, {0, 0}, {1, 1}}), "vertices 0 and 1 coincide");
}

TEST(Footprint, HelpersBuildTheShapesTheySay) {
  const auto box = box_footprint({1, 2}, 1.05, 0.35, 0.0);
  EXPECT_NEAR(polygon_area(box), 1.05 * 0.35, 1e-12);
  EXPECT_TRUE(point_in_polygon(box, {1.5, 2.1}));
  EXPECT_FALSE(point_in_polygon(box, {1.6, 2.1}));
  const auto wall = wall_footprint({0, 0}, {4, 0}, 0.2);
  EXPECT_NEAR(std::abs(polygon_area(wall)), 0.8, 1e-12);
}

TEST(WorldFile, LoadsPrismsBoxesAndCylinders) {
  TemporaryDirectory dir;
  write_text_file(dir / "garden.yaml", R"(name: garden
ceiling_height_m: 3
objects:
  - {name: wall, type: prism, footprint: [[0, 0], [4, 0], [4, 0.2], [0, 0.2]], top_m: 2.6}
  - {name: table, type: box, center: [2, 3], size: [1.05, 0.35], yaw_deg: 90, base_m: 0.7, top_m: 0.75}
  - {name: tree, type: cylinder, center: [5, 6], radius_m: 0.2, top_m: 4}
)");
  const World world = load_world_file(dir / "garden.yaml");
  EXPECT_EQ(world.name, "garden");
  EXPECT_EQ(world.ceiling_height_m, 3.0);
  ASSERT_EQ(world.prisms.size(), 2U);
  ASSERT_EQ(world.cylinders.size(), 1U);
  const Prism* table = world.find_prism("table");
  ASSERT_NE(table, nullptr);
  EXPECT_NEAR(polygon_area(table->footprint), 1.05 * 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(table->base_m, 0.7);
  // Turned 90°: 0.35 wide along x.
  EXPECT_NEAR(RayCaster(world).cast({0, 3, 0.72}, {1, 0, 0}, 10).range_m, 2.0 - 0.175, 1e-9);
  EXPECT_DOUBLE_EQ(world.find_cylinder("tree")->radius_m, 0.2);
}

TEST(WorldFile, WrittenWorldsReadBackIdentically) {
  TemporaryDirectory dir;
  World world;
  world.name = "w";
  world.ceiling_height_m = 2.6;
  world.prisms.push_back({"p", {{0, 0}, {1.1, 0}, {0.5, 0.7}}, 0.1, 0.3});
  world.cylinders.push_back({"c", {3.3, 4.4}, 0.123, 0.0, 5.0});
  write_world_file(dir / "w.yaml", world);
  const World back = load_world_file(dir / "w.yaml");
  ASSERT_EQ(back.prisms.size(), 1U);
  EXPECT_EQ(back.prisms[0].footprint, world.prisms[0].footprint);
  EXPECT_EQ(back.prisms[0].base_m, 0.1);
  EXPECT_EQ(back.cylinders[0].center, world.cylinders[0].center);
  EXPECT_EQ(back.cylinders[0].radius_m, 0.123);
  EXPECT_EQ(back.ceiling_height_m, 2.6);
}

TEST(WorldFile, BadFilesNameFileLineAndKey) {
  TemporaryDirectory dir;
  const auto check = [&](const std::string& text, const std::string& message) {
    write_text_file(dir / "bad.yaml", text);
    EXPECT_EQ(expect_error(dir / "bad.yaml"), (dir / "bad.yaml").string() + message) << text;
  };
  check("objects:\n  - {type: box, center: [0, 0], size: [1, 1], top_m: 1, colour: red}\n",
        ":2: objects[0].colour: unknown key");
  check("objects:\n  - {type: box, center: [0, 0], size: [1, 1], top_m: 1}\nwalls: 3\n",
        ":3: walls: unknown key");
  check(
      "objects:\n  - {type: box, center: [0, 0], size: [1, 1], top_m: 1}\n"
      "  - {type: cylinder, center: [3, 0], radius_m: 0.1,\n     base_m: -0.5, top_m: 1}\n",
      ":4: objects[1].base_m: must be >= 0, got -0.5");
  check("objects:\n  - {type: box, center: [0, 0], size: [1, 1], base_m: 1, top_m: 0.5}\n",
        ":2: objects[0].top_m: must be above base_m (1), got 0.5");
  check(
      "objects:\n  - type: prism\n    footprint: [[0, 0], [1, 1], [1, 0], [0, 1]]\n    top_m: 1\n",
      ":3: objects[0].footprint: self-intersecting: edges 0 and 2 cross");
  check("objects:\n  - {type: cylinder, center: [0, 0], radius_m: 0, top_m: 1}\n",
        ":2: objects[0].radius_m: must be > 0, got 0");
  check("objects:\n  - {type: sphere, center: [0, 0], top_m: 1}\n",
        ":2: objects[0].type: expected prism, box or cylinder, got 'sphere'");
  check("objects:\n  - {type: box, center: [0, zero], size: [1, 1], top_m: 1}\n",
        ":2: objects[0].center: expected a number");
  check("objects:\n  - {type: box, center: [0, 0], size: [1, 1]}\n",
        ":2: objects[0].top_m: missing");
  check("ceiling_height_m: -2\nobjects:\n  - {type: box, center: [0, 0], size: [1, 1], top_m: 1}\n",
        ":1: ceiling_height_m: must be > 0, got -2");
  check("name: empty\n", ": objects: the world has no objects");
  check("objects: [\n", ":2: YAML: end of sequence flow not found");
  EXPECT_EQ(expect_error(dir / "missing.yaml"), (dir / "missing.yaml").string() + ": no such file");
}

TEST(WorldFile, OccupancyMapWallsAreExtruded) {
  TemporaryDirectory dir;
  // 10 × 6 pixels of 0.5 m; a wall along the top row and a 2 × 2 block, everything else free.
  GrayImage image(10, 6, 254);
  for (int x = 0; x < 10; ++x) image.at(x, 0) = 0;
  for (int y = 3; y < 5; ++y) {
    for (int x = 4; x < 6; ++x) image.at(x, y) = 0;
  }
  write_pgm(dir / "map.pgm", image);
  MapYaml yaml;
  yaml.image = "map.pgm";
  yaml.resolution_m = 0.5;
  yaml.origin_x_m = -1.0;
  yaml.origin_y_m = 2.0;
  write_map_yaml(dir / "map.yaml", yaml);
  write_text_file(dir / "world.yaml",
                  "occupancy_map: {yaml: map.yaml, wall_height_m: 2.0}\nceiling_height_m: 2.5\n");
  const World world = load_world_file(dir / "world.yaml");
  ASSERT_EQ(world.prisms.size(), 2U);  // runs merged into rectangles
  const RayCaster caster(world);
  // The top row spans y = 2 + 5·0.5 = 4.5 .. 5.0; the block x = 1.0 .. 2.0, y = 2.5 .. 3.5.
  EXPECT_NEAR(caster.cast({0.0, 3.0, 1.0}, {0, 1, 0}, 10).range_m, 1.5, 1e-12);
  EXPECT_NEAR(caster.cast({-0.5, 3.0, 1.0}, {1, 0, 0}, 10).range_m, 1.5, 1e-12);
  EXPECT_EQ(caster.cast({-0.5, 3.0, 2.2}, {0, 1, 0}, 10).surface,
            Surface::kNone);  // above the 2 m wall
  write_text_file(dir / "w2.yaml", "occupancy_map: {yaml: none.yaml, wall_height_m: 2.0}\n");
  EXPECT_EQ(expect_error(dir / "w2.yaml"), (dir / "none.yaml").string() + ": no such file");
}

TEST(WorldRaster, MarksFootprintsInTheHeightBand) {
  World world;
  world.prisms.push_back(
      {"wall", wall_footprint({0, 0}, {4, 0}, 0.02), 0.0, 2.0});  // thinner than a cell
  world.prisms.push_back({"bed", rectangle_footprint({1, 1}, {2, 2}), 0.0, 0.3});
  world.prisms.push_back({"sign", rectangle_footprint({3, 1}, {3.5, 1.5}), 2.5, 3.0});
  WorldRasterOptions options;
  options.resolution_m = 0.1;
  options.min_height_m = 0.5;
  options.max_height_m = 2.0;
  const WorldRaster raster = rasterize_world(world, options);
  const auto occupied_at = [&](double x, double y) {
    const Eigen::Vector2i p = raster.pixel({x, y});
    return raster.occupied(p.x(), p.y());
  };
  for (double x = 0.05; x < 4.0; x += 0.1) EXPECT_TRUE(occupied_at(x, 0.0)) << x;
  EXPECT_FALSE(occupied_at(1.5, 1.5));    // the low bed is below the band
  EXPECT_FALSE(occupied_at(3.25, 1.25));  // the sign above it
  options.min_height_m = 0.0;
  EXPECT_TRUE([&] {
    const WorldRaster low = rasterize_world(world, options);
    const Eigen::Vector2i p = low.pixel({1.5, 1.5});
    return low.occupied(p.x(), p.y());
  }());
  const MapYaml yaml = raster.map_yaml("w.pgm");
  EXPECT_DOUBLE_EQ(yaml.resolution_m, 0.1);
  EXPECT_TRUE(raster.center(0, raster.image.height - 1)
                  .isApprox(raster.origin_m + Eigen::Vector2d(0.05, 0.05)));
}

TEST(WorldLandmarks, CornersAndCylindersInTheHeightBand) {
  World world;
  // An L-shaped building (5 convex corners, 1 concave), clockwise on purpose.
  world.prisms.push_back({"l", {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}}, 0.0, 5.0});
  world.prisms.push_back({"bed", rectangle_footprint({5, 5}, {6, 6}), 0.0, 0.3});
  world.cylinders.push_back({"pole", {3, 3}, 0.06, 0.0, 4.0});
  const auto landmarks = world_landmarks(world, 0.45, 0.45);
  ASSERT_EQ(landmarks.size(), 7U);  // the low bed is not seen at 0.45 m
  int convex = 0;
  for (const auto& l : landmarks) {
    convex += l.kind == WorldLandmarkKind::kConvexCorner ? 1 : 0;
    if (l.kind == WorldLandmarkKind::kConcaveCorner) {
      EXPECT_TRUE(l.position.isApprox(Eigen::Vector2d(1, 1)));
      EXPECT_EQ(l.id, "l#3");
    }
  }
  EXPECT_EQ(convex, 5);
  EXPECT_EQ(landmarks.back().id, "pole");
  EXPECT_DOUBLE_EQ(landmarks.back().radius_m, 0.06);
  EXPECT_EQ(landmark_kind_name(WorldLandmarkKind::kConcaveCorner), "concave_corner");
}

// Found by fuzz/world_file: YAML of the wrong shape ends in a one-line InputError.
TEST(WorldFile, KeyThatIsNotAWordIsAnError) {
  TemporaryDirectory dir;
  write_text_file(dir / "w.yaml", "name: w\n? [objects]\n: 1\n");
  EXPECT_EQ(expect_error(dir / "w.yaml"),
            (dir / "w.yaml").string() + ":2: (root): a key must be a word");
}

TEST(WorldFile, ControlCharactersOfAValueStayOnTheErrorLine) {
  TemporaryDirectory dir;
  write_text_file(dir / "w.yaml", "objects:\n  - {type: \"a\\nb\", top_m: 1}\n");
  EXPECT_EQ(expect_error(dir / "w.yaml"),
            (dir / "w.yaml").string() +
                ":2: objects[0].type: expected prism, box or cylinder, got 'a\\nb'");
}

}  // namespace
}  // namespace laserslam
