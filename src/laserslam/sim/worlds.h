#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/sim/world.h"

namespace laserslam {

// The built-in worlds of the seed scenarios (dimensions in docs/sim.md).

// The helmet paper's office floor: 40 × 17 m, an L-shaped corridor 2 m wide (40 m along x at
// y 5..7, then 10 m along y at x 38..40) with 14 offices off it (8 south, 5 north, 1 west of the
// second leg), each with a 1 m door; walls up to the ceiling, lintels above the doors.
struct CorridorWorldOptions {
  bool doors_open = true;
  bool obstacles = false;  // movable walls and flip charts along the corridor sides
  double ceiling_height_m = 2.6;
  double door_height_m = 2.1;
};
World corridor_world(const CorridorWorldOptions& options);

// Office rooms of the corridor world by name (S1..S8 south, N1..N5 north, W1 west of the second
// leg): the door centre, the point in front of it on the corridor centre line and the room centre.
struct OfficeRoom {
  std::string name;
  Eigen::Vector2d corridor_point;
  Eigen::Vector2d door;
  Eigen::Vector2d center;
};
std::vector<OfficeRoom> corridor_offices();

// The helmet paper's 7 × 8 m room (interior x 0..7, y 0..8), door closed, with four obstacles at
// head level (two movable walls, two flip charts) and a tall cabinet.
World room_world(double ceiling_height_m);

// The lawn: a 16 × 12 m garden (house to the north, hedge to the west, fence posts south and
// east, a shed, two trees) with a table (top 1050 × 350 mm) and a flower bed
// (2280 × 1030 × 300 mm).
struct LawnWorldOptions {
  Eigen::Vector2d table_center_m = {5.0, 9.0};
  double table_yaw_deg = 0.0;
  double table_height_m = 0.75;
  double table_top_thickness_m = 0.05;
  Eigen::Vector2d flower_bed_center_m = {10.5, 5.0};
  double flower_bed_yaw_deg = 0.0;
  double flower_bed_height_m = 0.3;
};
World lawn_world(const LawnWorldOptions& options);

// An urban block for the wheelchair: a 150 m sidewalk loop (corners (7.5, 7.5) and
// (52.5, 37.5)) around four buildings with alleys between them, buildings across the streets,
// poles and trees along the kerbs, and a U-shaped trap (3 × 3 m, open to the south) in the
// plaza north of the block.
World urban_world();
std::vector<Eigen::Vector2d> urban_loop();

}  // namespace laserslam
