// Maps found by fuzz/map_yaml: an origin or resolution that puts the cells beyond int (undefined
// behaviour converting to int) or a resolution the grid refuses (a ConfigError naming no file)
// is a one-line InputError naming the map file.
#include <gtest/gtest.h>

#include <string>

#include "laserslam/common/error.h"
#include "laserslam/grid/map_export.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;

std::string read_error(const std::string& resolution, const std::string& origin) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "map.yaml", "image: map.pgm\nresolution: " + resolution +
                                                 "\norigin: " + origin +
                                                 "\nnegate: 0\noccupied_thresh: 0.65\n"
                                                 "free_thresh: 0.2\n");
  testing::write_text_file(dir / "map.pgm", std::string("P5\n1 1\n255\n\0", 12));
  try {
    read_map(dir / "map.yaml");
  } catch (const InputError& error) {
    const std::string text = error.what();
    return text.substr(text.find("map.yaml"));
  }
  return "no error";
}

TEST(ReadMap, CellsBeyondIntAreRefused) {
  const std::string refused =
      "map.yaml: origin: the map lies beyond the grid's reach at this resolution";
  EXPECT_EQ(read_error("0.05", "[1e300, 0, 0]"), refused);
  EXPECT_EQ(read_error("1e-300", "[1, 0, 0]"), refused);
  EXPECT_EQ(read_error("0.05", "[0, -.inf, 0]"), refused);
  EXPECT_EQ(read_error(".inf", "[0, 0, 0]"), "map.yaml: resolution: must be at most 10 m per cell");
  EXPECT_EQ(read_error("20", "[0, 0, 0]"), "map.yaml: resolution: must be at most 10 m per cell");
  EXPECT_EQ(read_error("0.05", "[-1000, 2000, 0]"), "no error");  // 20 km away is fine
}

}  // namespace
}  // namespace laserslam
