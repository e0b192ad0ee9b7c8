#pragma once

#include <filesystem>

#include "laserslam/sim/world.h"

namespace laserslam {

// World files (YAML, docs/sim.md "World files"):
//
//   name: garden
//   floor: true                 # the plane z = 0 (default true)
//   ceiling_height_m: 2.6       # optional ceiling plane
//   occupancy_map:              # optional: occupied pixels of a map_server map become boxes
//     yaml: map.yaml            #   relative to this file
//     wall_height_m: 2.0
//   objects:
//     - {name: wall, type: prism, footprint: [[0, 0], [4, 0], [4, 0.2]], base_m: 0, top_m: 2.6}
//     - {name: table, type: box, center: [2, 3], size: [1.05, 0.35], yaw_deg: 0,
//        base_m: 0.70, top_m: 0.75}
//     - {name: tree, type: cylinder, center: [5, 6], radius_m: 0.2, base_m: 0, top_m: 4}
//
// Errors (unknown key, missing or malformed value, negative height, top below base,
// self-intersecting footprint, missing file) throw InputError "file:line: key: message", e.g.
//   garden.yaml:7: objects[1].base_m: must be >= 0, got -0.5
World load_world_file(const std::filesystem::path& path);
// Writes every object as a prism or cylinder (atomic write); load_world_file reads it back.
void write_world_file(const std::filesystem::path& path, const World& world);

// A map_server occupancy map (PGM + YAML): every occupied pixel becomes part of a box from
// base_m to top_m (runs of pixels are merged into rectangles). Throws InputError.
World world_from_occupancy_map(const std::filesystem::path& map_yaml, double top_m,
                               double base_m = 0.0);

}  // namespace laserslam
