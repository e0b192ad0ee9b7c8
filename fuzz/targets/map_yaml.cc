// map_server maps (io/map_yaml, grid/map_export read_map, io/image_file): input = map.yaml,
// separator, the image (written as both map.pgm and map.png, whichever the YAML names).
#include "laserslam/io/map_yaml.h"

#include "fuzz/support/fuzz_support.h"
#include "laserslam/grid/map_export.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  OccupancyGrid grid;
  for (int x = 0; x < 8; ++x) {
    grid.set_probability({x, 0}, 0.9);
    grid.set_probability({x, 1}, 0.1);
  }
  const auto directory = scratch_dir() / "seed_map";
  std::filesystem::create_directories(directory);
  write_map(directory, grid, {}, MapExportOptions{});
  const std::string yaml = read_bytes(directory / "map.yaml");
  seeds.add("map_pgm", join_files({yaml, read_bytes(directory / "map.pgm")}));
  std::string png_yaml = yaml;
  png_yaml.replace(png_yaml.find("map.pgm"), 7, "map.png");
  seeds.add("map_png", join_files({png_yaml, read_bytes(directory / "map.png")}));
  seeds.add("map_handmade",
            "image: map.pgm\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\nnegate: 1\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n" +
                std::string(kFileSeparator) +
                std::string("P5\n# c\n3 2\n255\n\x00\xff\x80\x10\xcd\xfe", 21));
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto parts = fuzz::split_files({reinterpret_cast<const char*>(data), size}, 2);
  const auto yaml = fuzz::write_input("map.yaml", parts[0]);
  const std::string_view image = parts.size() > 1 ? parts[1] : std::string_view();
  fuzz::write_input("map.pgm", image);
  fuzz::write_input("map.png", image);
  fuzz::parse_or_reject([&] { (void)read_map_yaml(yaml); });
  fuzz::parse_or_reject([&] { (void)read_map(yaml); });
  return 0;
}
