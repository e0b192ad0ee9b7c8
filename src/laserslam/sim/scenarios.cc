#include "laserslam/sim/scenarios.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/sim/collision.h"
#include "laserslam/sim/mower.h"
#include "laserslam/sim/routes.h"
#include "laserslam/sim/walker.h"
#include "laserslam/sim/world_file.h"
#include "laserslam/sim/worlds.h"

namespace laserslam {
namespace {

using Eigen::Vector2d;

constexpr double kMarkerPassRadiusM = 0.3;

bool is_corridor(const std::string& name) { return name.rfind("corridor-", 0) == 0; }
bool is_office_loop(const std::string& name) { return name.rfind("office-loop-", 0) == 0; }
int office_loop_size(const std::string& name) {
  return std::stoi(name.substr(std::string("office-loop-").size()));
}

YAML::Node pair(double a, double b) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.SetStyle(YAML::EmitterStyle::Flow);
  node.push_back(a);
  node.push_back(b);
  return node;
}

ScenarioOptions walker_defaults() {
  ScenarioOptions o;
  o.platform = Platform::kWalker;
  o.laser = hokuyo_urg_04lx();
  o.gps.enabled = false;
  o.odometry.enabled = false;
  o.log_pose = SimLogPose::kNone;
  return o;
}

}  // namespace

const std::vector<ScenarioInfo>& scenario_list() {
  static const std::vector<ScenarioInfo> list = {
      {"corridor-open", "walker",
       "helmet walk along the L-shaped corridor (40 m + 10 m) of a 40 x 17 m office floor, "
       "14 offices with open doors, 16 markers, view kept along the walking direction"},
      {"corridor-closed", "walker", "corridor-open with all 14 office doors shut"},
      {"corridor-obstacles", "walker",
       "corridor-open plus movable walls and flip charts along the corridor sides (path kept "
       "free)"},
      {"corridor-head-motion", "walker",
       "corridor-obstacles walked with strong head motion about all three axes"},
      {"room", "walker",
       "7 x 8 m room with four head-level obstacles; ~25 m walk through 8 markers back to the "
       "start"},
      {"office-loop-6", "walker",
       "corridor walk entering 6 offices (3 s pauses), then back visiting them in reverse order"},
      {"office-loop-7", "walker", "office-loop-6 with 7 offices"},
      {"office-loop-8", "walker", "office-loop-6 with 8 offices"},
      {"lawn", "mower",
       "16 x 12 m garden: table (1050 x 350 mm top) and flower bed (2280 x 1030 x 300 mm); 18 "
       "scan points, each a level scan and gimbal tilts 5..30 deg; GPS + IMU"},
      {"wheelchair-outdoor", "robot",
       "150 m sidewalk loop around an urban block: building corners, poles, trees, a U-shaped "
       "trap; SICK LMS100 and wheel odometry"},
  };
  return list;
}

ScenarioOptions scenario_defaults(const std::string& name) {
  const auto& list = scenario_list();
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const ScenarioInfo& s) { return s.name == name; });
  if (it == list.end()) {
    std::string known;
    for (const auto& s : list) known += (known.empty() ? "" : ", ") + s.name;
    throw ConfigError("--scenario", "unknown scenario '" + name + "' (known: " + known + ")");
  }
  ScenarioOptions o;
  if (it->platform == "walker") {
    o = walker_defaults();
    if (name == "corridor-head-motion") {
      o.walker.head_yaw_deg = 30.0;
      o.walker.head_pitch_deg = 20.0;
      o.walker.head_roll_deg = 15.0;
      o.walker.head_motion_frequency_hz = 0.4;
    }
  } else if (it->platform == "mower") {
    o.platform = Platform::kMower;
    o.laser = sick_lms200();
    o.laser_mount.x_m = 0.3;
    o.laser_mount.z_m = 0.72;
    o.imu_mount.z_m = 0.3;
    o.gps_mount.z_m = 1.2;
    // Outdoors the magnetometer holds the heading: no yaw drift.
    o.imu.orientation_noise_deg = 0.05;
    o.imu.yaw_drift_deg_per_min = 0.0;
    o.imu.yaw_random_walk_deg_per_sqrt_s = 0.002;
    o.odometry.enabled = false;
    o.log_pose = SimLogPose::kNone;
  } else {
    o.platform = Platform::kRobot;
    o.laser = sick_lms100();
    o.laser.scan_rate_hz = 10.0;  // logged at the control-cycle rate
    o.laser_mount.x_m = 0.35;
    o.laser_mount.z_m = 0.45;
    o.imu.enabled = false;
    o.gps.enabled = false;
    o.log_pose = SimLogPose::kOdometry;
    o.map.max_height_m = o.drive.body_height_m;
  }
  o.scenario = name;
  return o;
}

std::shared_ptr<const RayCaster> scenario_world(const ScenarioOptions& o) {
  World world;
  if (!o.world_file.empty()) {
    world = load_world_file(o.world_file);
  } else if (is_corridor(o.scenario) || is_office_loop(o.scenario)) {
    CorridorWorldOptions corridor;
    corridor.doors_open = o.scenario != "corridor-closed";
    corridor.obstacles = o.scenario == "corridor-obstacles" || o.scenario == "corridor-head-motion";
    corridor.ceiling_height_m = o.ceiling_height_m;
    corridor.door_height_m = std::min(2.1, o.ceiling_height_m);
    world = corridor_world(corridor);
  } else if (o.scenario == "room") {
    world = room_world(o.ceiling_height_m);
  } else if (o.scenario == "lawn") {
    LawnWorldOptions lawn;
    lawn.table_center_m = {o.lawn.table_x_m, o.lawn.table_y_m};
    lawn.table_yaw_deg = o.lawn.table_yaw_deg;
    lawn.table_height_m = o.lawn.table_height_m;
    lawn.flower_bed_center_m = {o.lawn.flower_bed_x_m, o.lawn.flower_bed_y_m};
    lawn.flower_bed_yaw_deg = o.lawn.flower_bed_yaw_deg;
    world = lawn_world(lawn);
  } else if (o.scenario == "wheelchair-outdoor") {
    world = urban_world();
  } else {
    scenario_defaults(o.scenario);  // throws for unknown names
  }
  return std::make_shared<const RayCaster>(std::move(world), o.ray_caster);
}

RobotSimulationOptions robot_simulation_options(const ScenarioOptions& o) {
  RobotSimulationOptions robot;
  robot.laser = o.laser;
  robot.laser_mount = o.laser_mount;
  robot.odometry = o.odometry;
  robot.drive = o.drive;
  robot.seed = o.seed;
  return robot;
}

namespace {

// The walker scenarios: helmet walks with markers.
std::shared_ptr<const Motion> build_walk(ScenarioRun& run) {
  const ScenarioOptions& o = run.options;
  YAML::Node& dims = run.dimensions;
  std::vector<WalkWaypoint> route;
  std::vector<SurveyMarker> markers;
  if (o.scenario == "room") {
    route = room_walk();
    markers = room_markers();
    dims["room_size_m"] = pair(7.0, 8.0);
    dims["head_level_obstacles"] = 4;
  } else {
    if (is_office_loop(o.scenario)) {
      const auto rooms = office_loop_rooms(office_loop_size(o.scenario));
      route = office_loop_walk(rooms, o.walker.pause_s);
      YAML::Node list(YAML::NodeType::Sequence);
      list.SetStyle(YAML::EmitterStyle::Flow);
      for (const auto& r : rooms) list.push_back(r);
      dims["rooms_visited"] = list;
      dims["pause_in_room_s"] = o.walker.pause_s;
    } else {
      route = corridor_walk();
    }
    markers = corridor_markers();
    const bool obstacles =
        o.scenario == "corridor-obstacles" || o.scenario == "corridor-head-motion";
    dims["floor_size_m"] = pair(40.0, 17.0);
    dims["corridor_width_m"] = 2.0;
    dims["corridor_legs_m"] = pair(40.0, 10.0);
    dims["offices"] = 14;
    dims["doors"] = o.scenario == "corridor-closed" ? "closed" : "open";
    dims["door_size_m"] = pair(1.0, std::min(2.1, o.ceiling_height_m));
    dims["corridor_obstacles"] = obstacles ? 8 : 0;
  }
  dims["ceiling_height_m"] = o.ceiling_height_m;
  dims["laser_height_m"] = o.walker.head_height_m + o.laser_mount.z_m;
  const auto motion = std::make_shared<WalkerMotion>(
      route, o.walker, make_rng(o.seed, kMotionStream), o.start_time_s);
  for (const auto& marker : markers) {
    for (const double t : motion->pass_times(marker.position, kMarkerPassRadiusM)) {
      run.markers.push_back({marker.id, marker.position, t});
    }
  }
  std::stable_sort(run.markers.begin(), run.markers.end(),
                   [](const ReferenceMarker& a, const ReferenceMarker& b) {
                     return a.timestamp_s < b.timestamp_s;
                   });
  dims["markers"] = static_cast<int>(markers.size());
  dims["marker_passes"] = static_cast<int>(run.markers.size());
  run.path_length_m = motion->path_length_m();
  return motion;
}

// The lawn: a mower stopping at scan points to scan level and tilted.
std::shared_ptr<const MowerMotion> build_mower(ScenarioRun& run) {
  const ScenarioOptions& o = run.options;
  YAML::Node& dims = run.dimensions;
  const auto points = lawn_scan_points();
  const auto motion =
      std::make_shared<MowerMotion>(points, o.mower, 1.0 / o.laser.scan_rate_hz, o.start_time_s);
  run.path_length_m = motion->path_length_m();
  dims["garden_size_m"] = pair(16.0, 12.0);
  YAML::Node table;
  table["top_size_m"] = pair(1.05, 0.35);
  table["height_m"] = o.lawn.table_height_m;
  table["center_m"] = pair(o.lawn.table_x_m, o.lawn.table_y_m);
  table["yaw_deg"] = o.lawn.table_yaw_deg;
  dims["table"] = table;
  YAML::Node bed;
  bed["size_m"] = pair(2.28, 1.03);
  bed["height_m"] = 0.3;
  bed["center_m"] = pair(o.lawn.flower_bed_x_m, o.lawn.flower_bed_y_m);
  bed["yaw_deg"] = o.lawn.flower_bed_yaw_deg;
  dims["flower_bed"] = bed;
  dims["scan_points"] = static_cast<int>(points.size());
  YAML::Node tilts(YAML::NodeType::Sequence);
  tilts.SetStyle(YAML::EmitterStyle::Flow);
  for (const double tilt : o.mower.tilt_steps_deg) tilts.push_back(tilt);
  dims["tilt_steps_deg"] = tilts;
  dims["laser_height_m"] = o.laser_mount.z_m;
  return motion;
}

// The wheelchair's scripted loop, checked against the world.
std::shared_ptr<const Motion> build_drive(ScenarioRun& run) {
  const ScenarioOptions& o = run.options;
  YAML::Node& dims = run.dimensions;
  const Trajectory samples = drive_route(urban_loop(), o.drive, o.start_time_s);
  const FootprintCollision collision(run.world->world(), o.drive.ground_clearance_m,
                                     o.drive.body_height_m);
  for (std::size_t i = 0; i < samples.size(); i += 10) {
    if (const auto object = collision.collides(samples[i].pose.translation(), o.drive.radius_m)) {
      throw ConfigError("world_file",
                        "the scripted route hits '" + run.world->world().object_name(*object) +
                            "' at t = " + std::to_string(samples[i].timestamp_s) + " s");
    }
  }
  run.path_length_m = path_length_m(samples);
  dims["loop_m"] = pair(45.0, 30.0);
  dims["loop_length_m"] = 150.0;
  int poles = 0;
  int trees = 0;
  for (const auto& c : run.world->world().cylinders) {
    poles += c.name.rfind("pole_", 0) == 0 ? 1 : 0;
    trees += c.name.rfind("tree_", 0) == 0 ? 1 : 0;
  }
  dims["poles"] = poles;
  dims["trees"] = trees;
  YAML::Node trap;
  trap["center_m"] = pair(30.0, 43.5);
  trap["size_m"] = pair(3.0, 3.0);
  trap["opening"] = "south";
  trap["wall_height_m"] = 1.0;
  dims["u_trap"] = trap;
  dims["laser_height_m"] = o.laser_mount.z_m;
  return std::make_shared<SampledMotion>(samples);
}

}  // namespace

ScenarioRun make_scenario(const ScenarioOptions& options) {
  options.validate();
  const auto& list = scenario_list();
  const auto info = std::find_if(list.begin(), list.end(),
                                 [&](const ScenarioInfo& s) { return s.name == options.scenario; });
  if (info == list.end()) scenario_defaults(options.scenario);  // throws
  ScenarioRun run;
  run.info = *info;
  run.options = options;
  run.world = scenario_world(options);
  run.dimensions = YAML::Node(YAML::NodeType::Map);
  const ScenarioOptions& o = run.options;

  SimulationSetup setup;
  setup.name = "sim:" + o.scenario;
  setup.world = run.world;
  setup.laser = o.laser;
  setup.laser_mount = o.laser_mount;
  setup.imu = o.imu;
  setup.imu_mount = o.imu_mount;
  setup.gps = o.gps;
  setup.gps_mount = o.gps_mount;
  setup.odometry = o.odometry;
  setup.log_pose = o.log_pose;
  setup.seed = o.seed;
  // Each platform has its own sensors: the helmet laser + IMU, the mower laser + IMU + GPS,
  // the wheelchair laser + wheel odometry.
  setup.gps.enabled = o.platform == Platform::kMower && o.gps.enabled;
  setup.odometry.enabled = o.platform == Platform::kRobot && o.odometry.enabled;
  setup.imu.enabled = o.platform != Platform::kRobot && o.imu.enabled;
  if (o.platform == Platform::kMower) {
    const auto mower = build_mower(run);
    if (o.mower.scan_continuously) {
      setup.scan_times_s =
          regular_times(mower->start_time_s(), mower->end_time_s(), o.laser.scan_rate_hz);
    } else {
      for (const auto& scan : mower->scans()) setup.scan_times_s.push_back(scan.timestamp_s);
    }
    setup.has_gimbal = true;
    setup.motion = mower;
  } else {
    setup.motion = o.platform == Platform::kWalker ? build_walk(run) : build_drive(run);
    setup.scan_times_s = regular_times(setup.motion->start_time_s(), setup.motion->end_time_s(),
                                       o.laser.scan_rate_hz);
  }
  YAML::Node& dims = run.dimensions;
  if (const auto bounds = run.world->world().bounds()) {
    dims["world_bounds_m"] = pair(std::round(bounds->size().x() * 1000.0) / 1000.0,
                                  std::round(bounds->size().y() * 1000.0) / 1000.0);
  }
  dims["path_length_m"] = std::round(run.path_length_m * 100.0) / 100.0;
  dims["duration_s"] =
      std::round((setup.motion->end_time_s() - setup.motion->start_time_s()) * 100.0) / 100.0;
  run.simulation = std::make_unique<Simulation>(std::move(setup));
  return run;
}

}  // namespace laserslam
