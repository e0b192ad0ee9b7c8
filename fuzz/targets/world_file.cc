// World files (sim/world_file): world.yaml, separator, map.yaml, separator, map.pgm (the
// occupancy map a world may name).
#include "laserslam/sim/world_file.h"

#include "fuzz/support/fuzz_support.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  World world;
  world.name = "seed";
  world.ceiling_height_m = 2.6;
  world.prisms.push_back({"wall", {{0, 0}, {4, 0}, {4, 0.2}, {0, 0.2}}, 0.0, 2.6});
  world.cylinders.push_back({"tree", {5, 6}, 0.2, 0.0, 4.0});
  const auto written = scratch_dir() / "seed_world.yaml";
  write_world_file(written, world);
  seeds.add("written.yaml", read_bytes(written));
  seeds.add(
      "handmade.yaml",
      "name: garden\nfloor: true\nceiling_height_m: 2.6\nobjects:\n"
      "  - {name: wall, type: prism, footprint: [[0, 0], [4, 0], [4, 0.2]], base_m: 0, "
      "top_m: 2.6}\n"
      "  - {name: table, type: box, center: [2, 3], size: [1.05, 0.35], yaw_deg: 10,\n"
      "     base_m: 0.70, top_m: 0.75}\n"
      "  - {name: tree, type: cylinder, center: [5, 6], radius_m: 0.2, base_m: 0, top_m: 4}\n");
  MapYaml map;
  map.resolution_m = 0.5;
  const auto map_yaml = scratch_dir() / "seed_map.yaml";
  write_map_yaml(map_yaml, map);
  GrayImage image(4, 3, 254);
  image.at(0, 0) = 0;
  image.at(1, 0) = 0;
  image.at(3, 2) = 0;
  const auto pgm = scratch_dir() / "seed_map.pgm";
  write_pgm(pgm, image);
  seeds.add("occupancy.yaml",
            join_files({"name: office\noccupancy_map:\n  yaml: map.yaml\n  wall_height_m: 2.0\n"
                        "  base_m: 0\n",
                        read_bytes(map_yaml), read_bytes(pgm)}));
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto parts = fuzz::split_files({reinterpret_cast<const char*>(data), size}, 3);
  const auto world = fuzz::write_input("world.yaml", parts[0]);
  fuzz::write_input("map.yaml", parts.size() > 1 ? parts[1] : std::string_view());
  fuzz::write_input("map.pgm", parts.size() > 2 ? parts[2] : std::string_view());
  fuzz::parse_or_reject([&] { (void)load_world_file(world); });
  return 0;
}
