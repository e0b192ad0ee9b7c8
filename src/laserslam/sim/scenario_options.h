#pragma once

#include <cstdint>
#include <string>

#include "laserslam/sim/differential_drive.h"
#include "laserslam/sim/gps_model.h"
#include "laserslam/sim/imu_model.h"
#include "laserslam/sim/laser_model.h"
#include "laserslam/sim/mount.h"
#include "laserslam/sim/mower.h"
#include "laserslam/sim/odometry_model.h"
#include "laserslam/sim/ray_caster.h"
#include "laserslam/sim/simulation.h"
#include "laserslam/sim/walker.h"
#include "laserslam/sim/world_raster.h"

namespace laserslam {

enum class Platform { kWalker, kMower, kRobot };

// Where the lawn's objects stand (the lawn experiments move the flower bed between passes).
// The defaults put every face of both in sight of some scan point of the route
// (lawn_scan_points): a level scan looks along the mower's path, a tilted one down ahead of it,
// so the table stands along the path (its long faces seen from the west and the east stations)
// and the bed turned 45° between the southern and eastern legs.
struct LawnOptions {
  double table_x_m = 6.0;
  double table_y_m = 7.0;
  double table_yaw_deg = 90.0;
  double table_height_m = 0.75;
  double flower_bed_x_m = 11.0;
  double flower_bed_y_m = 5.0;
  double flower_bed_yaw_deg = 45.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("table_x_m", table_x_m);
    v("table_y_m", table_y_m);
    v("table_yaw_deg", table_yaw_deg);
    v("table_height_m", table_height_m);
    v("flower_bed_x_m", flower_bed_x_m);
    v("flower_bed_y_m", flower_bed_y_m);
    v("flower_bed_yaw_deg", flower_bed_yaw_deg);
  }
  void validate() const;
};

// Every knob of a scenario run. scenario_defaults() fills in the scenario's values; a YAML file
// (--config) and --set key=value override them. Only the groups that apply to the scenario's
// platform are options at all (walker: walker, imu; mower: mower, lawn, imu, gps; robot:
// drive, odometry), so setting a mower option on a helmet walk is an "unknown option" error.
struct ScenarioOptions {
  std::string scenario;                   // set by scenario_defaults(), not an option
  Platform platform = Platform::kWalker;  // likewise

  std::uint64_t seed = 1;
  double start_time_s = 0.0;
  SimLogPose log_pose = SimLogPose::kNone;
  // A world file (docs/sim.md) replacing the scenario's built-in world; the route is kept.
  std::string world_file;
  double ceiling_height_m = 2.6;  // indoor worlds (walker scenarios)
  WorldRasterOptions map;         // world.pgm written beside the logs
  RayCasterOptions ray_caster;
  LaserModelOptions laser;
  Mount laser_mount;
  ImuModelOptions imu;
  Mount imu_mount;
  GpsModelOptions gps;
  Mount gps_mount;
  OdometryModelOptions odometry;
  WalkerOptions walker;
  MowerOptions mower;
  LawnOptions lawn;
  DriveOptions drive;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("seed", seed);
    v("start_time_s", start_time_s);
    v("log_pose", log_pose);
    v("world_file", world_file);
    if (platform == Platform::kWalker) v("ceiling_height_m", ceiling_height_m);
    v("map", map);
    v("ray_caster", ray_caster);
    v("laser", laser);
    v("laser_mount", laser_mount);
    if (platform != Platform::kRobot) {
      v("imu", imu);
      v("imu_mount", imu_mount);
    }
    if (platform == Platform::kMower) {
      v("gps", gps);
      v("gps_mount", gps_mount);
    }
    if (platform == Platform::kRobot) v("odometry", odometry);
    if (platform == Platform::kWalker) v("walker", walker);
    if (platform == Platform::kMower) {
      v("mower", mower);
      v("lawn", lawn);
    }
    if (platform == Platform::kRobot) v("drive", drive);
  }
  void validate() const;
};

}  // namespace laserslam
