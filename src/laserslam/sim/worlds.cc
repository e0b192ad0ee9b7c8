#include "laserslam/sim/worlds.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

using Eigen::Vector2d;

constexpr double kWall = 0.15;  // wall thickness

struct Builder {
  World world;

  void prism(const std::string& name, std::vector<Vector2d> footprint, double base, double top) {
    world.prisms.push_back({name, std::move(footprint), base, top});
  }
  void box(const std::string& name, const Vector2d& center, double w, double d, double yaw_rad,
           double base, double top) {
    prism(name, box_footprint(center, w, d, yaw_rad), base, top);
  }
  void rect(const std::string& name, const Vector2d& lo, const Vector2d& hi, double base,
            double top) {
    prism(name, rectangle_footprint(lo, hi), base, top);
  }
  void cylinder(const std::string& name, const Vector2d& c, double r, double base, double top) {
    world.cylinders.push_back({name, c, r, base, top});
  }
  // A wall centred on a-b (extended by half a thickness at both ends so corners close), with
  // door openings of `door_width` centred at the given distances along it: lintels above the
  // openings, and closed door panels (recessed 5.5 cm from both faces) when doors are shut.
  void wall(const std::string& name, const Vector2d& a, const Vector2d& b, double top,
            const std::vector<double>& doors = {}, double door_width = 1.0,
            double door_height = 2.1, bool doors_open = true) {
    const Vector2d u = (b - a).normalized();
    const double length = (b - a).norm();
    double from = -0.5 * kWall;
    int piece = 0;
    std::vector<double> sorted = doors;
    std::sort(sorted.begin(), sorted.end());
    for (const double d : sorted) {
      const double lo = d - 0.5 * door_width;
      const double hi = d + 0.5 * door_width;
      if (lo > from)
        prism(name + "_" + std::to_string(piece++), wall_footprint(a + from * u, a + lo * u, kWall),
              0.0, top);
      const std::string door =
          name + "_door_" + std::to_string(static_cast<int>(std::lround(d * 10)));
      prism(door + "_lintel", wall_footprint(a + lo * u, a + hi * u, kWall), door_height, top);
      if (!doors_open)
        prism(door + "_panel", wall_footprint(a + lo * u, a + hi * u, 0.04), 0.0, door_height);
      from = hi;
    }
    prism(name + "_" + std::to_string(piece),
          wall_footprint(a + from * u, a + (length + 0.5 * kWall) * u, kWall), 0.0, top);
  }
  // A partition panel on feet (1.2 m wide, 1.8 m tall).
  void movable_wall(const std::string& name, const Vector2d& center, double yaw_rad) {
    box(name, center, 1.2, 0.05, yaw_rad, 0.0, 1.8);
  }
  // A flip chart: a 0.7 m board from 0.9 to 1.9 m on three thin legs; `facing` points from
  // the board to the side the legs splay to.
  void flip_chart(const std::string& name, const Vector2d& center, double yaw_rad) {
    box(name + "_board", center, 0.7, 0.03, yaw_rad, 0.9, 1.9);
    const Vector2d u(std::cos(yaw_rad), std::sin(yaw_rad));
    const Vector2d n(-u.y(), u.x());
    cylinder(name + "_leg_0", center + 0.3 * u + 0.04 * n, 0.012, 0.0, 1.9);
    cylinder(name + "_leg_1", center - 0.3 * u + 0.04 * n, 0.012, 0.0, 1.9);
    cylinder(name + "_leg_2", center - 0.2 * n, 0.012, 0.0, 1.9);
  }
};

}  // namespace

std::vector<OfficeRoom> corridor_offices() {
  std::vector<OfficeRoom> rooms;
  for (int k = 0; k < 8; ++k) {
    const double x = 5.0 * k + 2.5;
    rooms.push_back({"S" + std::to_string(k + 1), {x, 6.0}, {x, 5.0}, {x, 2.5}});
  }
  for (int k = 0; k < 5; ++k) {
    const double x = 15.5 + 5.0 * k;
    rooms.push_back({"N" + std::to_string(k + 1), {x, 6.0}, {x, 7.0}, {x, 9.5}});
  }
  rooms.push_back({"W1", {39.0, 14.5}, {38.0, 14.5}, {35.5, 14.5}});
  return rooms;
}

World corridor_world(const CorridorWorldOptions& o) {
  Builder b;
  b.world.name = "corridor";
  b.world.ceiling_height_m = o.ceiling_height_m;
  const double top = o.ceiling_height_m;
  const double dh = o.door_height_m;
  const bool open = o.doors_open;
  // Exterior.
  b.wall("wall_south", {0, 0}, {40, 0}, top);
  b.wall("wall_east", {40, 0}, {40, 17}, top);
  b.wall("wall_north_end", {33, 17}, {40, 17}, top);
  b.wall("wall_w1_west", {33, 12}, {33, 17}, top);
  b.wall("wall_north_row", {13, 12}, {38, 12}, top);
  b.wall("wall_north_row_west", {13, 7}, {13, 12}, top);
  b.wall("wall_west", {0, 0}, {0, 7}, top);
  // Corridor walls with the office doors.
  std::vector<double> south_doors;
  for (int k = 0; k < 8; ++k) south_doors.push_back(5.0 * k + 2.5);
  b.wall("wall_corridor_south", {0, 5}, {40, 5}, top, south_doors, 1.0, dh, open);
  std::vector<double> north_doors;
  for (int k = 0; k < 5; ++k) north_doors.push_back(15.5 + 5.0 * k);
  b.wall("wall_corridor_north", {0, 7}, {38, 7}, top, north_doors, 1.0, dh, open);
  b.wall("wall_corridor_v_west", {38, 7}, {38, 17}, top, {7.5}, 1.0, dh, open);
  // Office partitions and furniture (a 2 m cabinet each; desks below the laser).
  for (int k = 1; k < 8; ++k) b.wall("wall_s" + std::to_string(k), {5.0 * k, 0}, {5.0 * k, 5}, top);
  for (int k = 0; k < 4; ++k)
    b.wall("wall_n" + std::to_string(k + 1), {18.0 + 5 * k, 7}, {18.0 + 5 * k, 12}, top);
  for (int k = 0; k < 8; ++k) {
    const double x0 = 5.0 * k;
    const std::string room = "S" + std::to_string(k + 1);
    b.box(room + "_cabinet", {x0 + 1.0, 0.35}, 0.8, 0.4, 0.0, 0.0, 2.0);
    b.box(room + "_desk", {x0 + 3.5, 1.0}, 1.4, 0.7, 0.0, 0.0, 0.75);
  }
  for (int k = 0; k < 5; ++k) {
    const double x0 = 13.0 + 5.0 * k;
    const std::string room = "N" + std::to_string(k + 1);
    b.box(room + "_cabinet", {x0 + 4.0, 11.65}, 0.8, 0.4, 0.0, 0.0, 2.0);
    b.box(room + "_desk", {x0 + 1.5, 11.0}, 1.4, 0.7, 0.0, 0.0, 0.75);
  }
  b.box("W1_cabinet", {33.35, 15.5}, 0.4, 0.8, 0.0, 0.0, 2.0);
  b.box("W1_desk", {34.5, 13.0}, 1.4, 0.7, 0.0, 0.0, 0.75);
  if (o.obstacles) {
    // Along the corridor sides between doors, at most 0.55 m from a wall face, so the 2 m
    // corridor keeps a free lane of at least 0.9 m around its centre line.
    const double south = 5.0 + 0.5 * kWall;
    const double north = 7.0 - 0.5 * kWall;
    const double tilt = deg_to_rad(10.0);
    b.movable_wall("movable_wall_1", {5.0, south + 0.4}, tilt);
    b.flip_chart("flip_chart_1", {10.0, north - 0.3}, std::numbers::pi);
    b.flip_chart("flip_chart_2", {19.0, south + 0.3}, 0.0);
    b.movable_wall("movable_wall_2", {23.0, north - 0.4}, -tilt);
    b.movable_wall("movable_wall_3", {30.0, south + 0.4}, -tilt);
    b.flip_chart("flip_chart_3", {33.0, north - 0.3}, std::numbers::pi);
    b.flip_chart("flip_chart_4", {38.0 + 0.5 * kWall + 0.3, 9.5}, 0.5 * std::numbers::pi);
    b.movable_wall("movable_wall_4", {40.0 - 0.5 * kWall - 0.4, 12.5},
                   0.5 * std::numbers::pi + tilt);
  }
  return b.world;
}

World room_world(double ceiling_height_m) {
  Builder b;
  b.world.name = "room";
  b.world.ceiling_height_m = ceiling_height_m;
  const double top = ceiling_height_m;
  const double h = 0.5 * kWall;  // interior faces exactly at x = 0, 7 and y = 0, 8
  b.wall("wall_south", {-h, -h}, {7 + h, -h}, top, {0.75 + h}, 0.9, 2.1, false);
  b.wall("wall_east", {7 + h, -h}, {7 + h, 8 + h}, top);
  b.wall("wall_north", {7 + h, 8 + h}, {-h, 8 + h}, top);
  b.wall("wall_west", {-h, 8 + h}, {-h, -h}, top);
  b.box("cabinet", {5.4, 7.8}, 1.2, 0.4, 0.0, 0.0, 2.0);
  b.movable_wall("movable_wall_1", {3.5, 5.6}, 0.0);
  b.movable_wall("movable_wall_2", {5.0, 2.8}, 0.5 * std::numbers::pi);
  b.flip_chart("flip_chart_1", {1.9, 5.5}, 0.5 * std::numbers::pi);
  b.flip_chart("flip_chart_2", {4.8, 6.2}, 0.0);
  return b.world;
}

World lawn_world(const LawnWorldOptions& o) {
  Builder b;
  b.world.name = "lawn";
  b.rect("house", {0, 12}, {16, 15}, 0.0, 3.0);
  b.rect("hedge", {0, 0}, {0.8, 12}, 0.0, 1.5);
  for (int k = 0; k < 8; ++k)
    b.cylinder("fence_post_s" + std::to_string(k), {1.0 + 2.0 * k, 0.2}, 0.05, 0.0, 1.2);
  for (int k = 0; k < 6; ++k)
    b.cylinder("fence_post_e" + std::to_string(k), {16.2, 1.0 + 2.0 * k}, 0.05, 0.0, 1.2);
  b.rect("shed", {14.0, 9.5}, {16.0, 11.5}, 0.0, 2.2);
  b.cylinder("tree_1", {3.0, 2.5}, 0.15, 0.0, 4.0);
  b.cylinder("tree_2", {12.5, 10.5}, 0.2, 0.0, 5.0);
  // The table: a 1050 × 350 mm top on four 40 mm legs set in 50 mm from the ends.
  const double yaw = deg_to_rad(o.table_yaw_deg);
  const double under = o.table_height_m - o.table_top_thickness_m;
  b.box("table_top", o.table_center_m, 1.05, 0.35, yaw, under, o.table_height_m);
  const Vector2d u(std::cos(yaw), std::sin(yaw));
  const Vector2d v(-u.y(), u.x());
  int leg = 0;
  for (const double su : {-1.0, 1.0}) {
    for (const double sv : {-1.0, 1.0}) {
      b.cylinder("table_leg_" + std::to_string(leg++),
                 o.table_center_m + su * 0.47 * u + sv * 0.13 * v, 0.02, 0.0, under);
    }
  }
  b.box("flower_bed", o.flower_bed_center_m, 2.28, 1.03, deg_to_rad(o.flower_bed_yaw_deg), 0.0,
        o.flower_bed_height_m);
  return b.world;
}

std::vector<Eigen::Vector2d> urban_loop() {
  return {{7.5, 7.5}, {52.5, 7.5}, {52.5, 37.5}, {7.5, 37.5}, {7.5, 7.5}};
}

World urban_world() {
  Builder b;
  b.world.name = "urban";
  // The block inside the loop, with 2 m alleys between its buildings.
  b.rect("building_b1", {10, 10}, {24, 35}, 0.0, 12.0);
  b.rect("building_b2", {26, 10}, {38, 21.5}, 0.0, 9.0);
  b.rect("building_b3", {26, 23.5}, {38, 35}, 0.0, 15.0);
  b.rect("building_b4", {40, 10}, {50, 35}, 0.0, 10.0);
  // Across the streets.
  b.rect("building_s1", {-5, -12}, {14, -2}, 0.0, 10.0);
  b.rect("building_s2", {17, -12}, {33, -2}, 0.0, 14.0);
  b.rect("building_s3", {36, -12}, {60, -2}, 0.0, 8.0);
  b.rect("building_n1", {-5, 48}, {18, 58}, 0.0, 12.0);
  b.rect("building_n2", {42, 48}, {60, 58}, 0.0, 12.0);
  b.rect("building_w1", {-12, 0}, {-2, 20}, 0.0, 9.0);
  b.rect("building_w2", {-12, 24}, {-2, 45}, 0.0, 11.0);
  b.rect("building_e1", {62, -5}, {72, 18}, 0.0, 10.0);
  b.rect("building_e2", {62, 21}, {72, 50}, 0.0, 13.0);
  // Poles 1.2 m and trees 2.5 m beyond the path, on the street side.
  int pole = 0;
  for (const double x : {10.0, 22.0, 34.0, 46.0})
    b.cylinder("pole_" + std::to_string(pole++), {x, 6.3}, 0.06, 0.0, 4.5);
  for (const double x : {12.0, 24.0, 36.0, 48.0})
    b.cylinder("pole_" + std::to_string(pole++), {x, 38.7}, 0.06, 0.0, 4.5);
  for (const double y : {14.0, 26.0})
    b.cylinder("pole_" + std::to_string(pole++), {6.3, y}, 0.06, 0.0, 4.5);
  for (const double y : {12.0, 24.0, 34.0})
    b.cylinder("pole_" + std::to_string(pole++), {53.7, y}, 0.06, 0.0, 4.5);
  int tree = 0;
  for (const double x : {16.0, 28.0, 40.0})
    b.cylinder("tree_" + std::to_string(tree++), {x, 5.0}, 0.2, 0.0, 6.0);
  for (const double x : {16.0, 44.0})
    b.cylinder("tree_" + std::to_string(tree++), {x, 40.0}, 0.25, 0.0, 6.0);
  for (const double y : {20.0, 32.0})
    b.cylinder("tree_" + std::to_string(tree++), {5.0, y}, 0.18, 0.0, 6.0);
  for (const double y : {18.0, 30.0})
    b.cylinder("tree_" + std::to_string(tree++), {55.0, y}, 0.22, 0.0, 6.0);
  // The trap: a U of 1 m walls, 3 × 3 m, open towards the path (south).
  b.wall("trap_back", {28.5, 45.0}, {31.5, 45.0}, 1.0);
  b.wall("trap_west", {28.5, 42.0}, {28.5, 45.0}, 1.0);
  b.wall("trap_east", {31.5, 42.0}, {31.5, 45.0}, 1.0);
  return b.world;
}

}  // namespace laserslam
