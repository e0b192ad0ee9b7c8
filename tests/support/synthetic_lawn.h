#pragma once

// A small exact lawn simulator for the lawn tests: boxes standing on the ground plane z = 0,
// an LMS200-like laser on a gimbal (base → mount → Ry(tilt), as the simulator module does), a
// mower that stops at scan points and scans level then tilted, GPS fixes (ENU → WGS84) and IMU
// orientations. Ranges come from exact ray-box and ray-plane intersections plus Gaussian noise.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"
#include "laserslam/geometry/local_tangent_plane.h"
#include "laserslam/pipelines/lawn/lawn_input.h"
#include "laserslam/pipelines/lawn/lawn_job.h"

namespace laserslam::testing {

// An upright box: footprint `length` × `width` turned by `yaw_rad` about its centre, from
// z_min to z_max.
struct Box {
  std::string name;
  Eigen::Vector2d center;
  double length = 1.0;
  double width = 1.0;
  double yaw_rad = 0.0;
  double z_min = 0.0;
  double z_max = 1.0;
};

struct LawnWorld {
  std::vector<Box> boxes;  // plus the ground plane z = 0
};

// Distance along the unit ray to the first surface, if any within max_range.
inline std::optional<double> cast_ray(const LawnWorld& world, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double max_range) {
  double best = max_range;
  bool found = false;
  if (direction.z() < -1e-12) {
    const double t = -origin.z() / direction.z();
    if (t >= 0.0 && t < best) {
      best = t;
      found = true;
    }
  }
  for (const auto& box : world.boxes) {
    // Into the box frame: centre at the origin, axes along length/width.
    const double c = std::cos(-box.yaw_rad);
    const double s = std::sin(-box.yaw_rad);
    const Eigen::Vector2d o2 = origin.head<2>() - box.center;
    const Eigen::Vector3d o(c * o2.x() - s * o2.y(), s * o2.x() + c * o2.y(), origin.z());
    const Eigen::Vector3d d(c * direction.x() - s * direction.y(),
                            s * direction.x() + c * direction.y(), direction.z());
    const Eigen::Vector3d low(-0.5 * box.length, -0.5 * box.width, box.z_min);
    const Eigen::Vector3d high(0.5 * box.length, 0.5 * box.width, box.z_max);
    double enter = -std::numeric_limits<double>::infinity();
    double leave = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (o[k] < low[k] || o[k] > high[k]) miss = true;
        continue;
      }
      double t0 = (low[k] - o[k]) / d[k];
      double t1 = (high[k] - o[k]) / d[k];
      if (t0 > t1) std::swap(t0, t1);
      enter = std::max(enter, t0);
      leave = std::min(leave, t1);
    }
    if (miss || enter > leave || enter < 0.0) continue;
    if (enter < best) {
      best = enter;
      found = true;
    }
  }
  if (!found) return std::nullopt;
  return best;
}

struct LawnRig {
  Eigen::Vector3d mount_m{0.3, 0.0, 0.72};  // gimbal pivot = laser origin on the base
  Eigen::Vector3d gps_antenna_m{0.0, 0.0, 1.2};
  int beams = 361;
  double fov_rad = std::numbers::pi;
  double max_range_m = 8.0;
  double range_noise_m = 0.01;
  std::vector<double> tilts_deg = {5, 10, 15, 20, 25, 30};
};

inline LaserScan simulate_scan(const LawnWorld& world, const Eigen::Isometry3d& map_from_laser,
                               const LawnRig& rig, double t, Rng& rng) {
  LaserScan scan;
  scan.timestamp_s = t;
  scan.sensor = "ROBOTLASER1";
  scan.angle_min_rad = -0.5 * rig.fov_rad;
  scan.angle_increment_rad = rig.fov_rad / (rig.beams - 1);
  scan.range_max_m = rig.max_range_m;
  for (int i = 0; i < rig.beams; ++i) {
    const double a = scan.angle(static_cast<std::size_t>(i));
    const Eigen::Vector3d direction =
        map_from_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const auto range = cast_ray(world, map_from_laser.translation(), direction, rig.max_range_m);
    const double noise = rig.range_noise_m * standard_normal(rng);  // drawn for every beam
    scan.ranges_m.push_back(range ? static_cast<float>(*range + noise) : 0.0F);
  }
  return scan;
}

struct Mission {
  std::vector<Eigen::Vector3d> stations;  // x, y, yaw
  double start_time_s = 100.0;
  double scan_spacing_s = 0.8;  // between the scans of one station
  double drive_time_s = 4.0;    // between stations
  double gps_rate_hz = 5.0;
  double gps_noise_m = 0.02;
  double imu_rate_hz = 50.0;
  double imu_noise_rad = 0.0;
  std::uint64_t seed = 1;
  bool tilted = true;
};

inline const GeodeticPoint kLawnOrigin{48.137, 11.575, 520.0};

// Truth and data of a mission: scans with their tilts, GPS and IMU streams, the true body
// poses per station.
struct MissionRun {
  LawnInput input;
  std::vector<Eigen::Isometry3d> true_station_poses;
  double end_time_s = 0.0;
};

inline MissionRun run_mission(const LawnWorld& world, const Mission& mission,
                              const LawnRig& rig = {}) {
  MissionRun run;
  Rng laser_rng = make_rng(mission.seed, 1);
  Rng gps_rng = make_rng(mission.seed, 2);
  Rng imu_rng = make_rng(mission.seed, 3);
  const LocalTangentPlane plane(kLawnOrigin);
  const int scans_per_station = 1 + (mission.tilted ? static_cast<int>(rig.tilts_deg.size()) : 0);
  const double station_duration = mission.scan_spacing_s * scans_per_station;
  // The body pose at time t: standing at a station, or driving (linear in x, y, yaw) between.
  const auto body_at = [&](double t) {
    const double period = station_duration + mission.drive_time_s;
    const double local = t - mission.start_time_s;
    const auto k = static_cast<std::size_t>(std::clamp(
        std::floor(local / period), 0.0, static_cast<double>(mission.stations.size() - 1)));
    const double in_period = local - static_cast<double>(k) * period;
    Eigen::Vector3d pose = mission.stations[k];
    if (in_period > station_duration && k + 1 < mission.stations.size()) {
      const double s = std::min(1.0, (in_period - station_duration) / mission.drive_time_s);
      const Eigen::Vector3d& next = mission.stations[k + 1];
      pose.head<2>() += s * (next.head<2>() - pose.head<2>());
      pose.z() += s * normalize_angle(next.z() - pose.z());
    }
    return make_transform({pose.x(), pose.y(), 0.0}, Attitude{0.0, 0.0, pose.z()});
  };
  double t = mission.start_time_s;
  for (std::size_t k = 0; k < mission.stations.size(); ++k) {
    const double station_start =
        mission.start_time_s + static_cast<double>(k) * (station_duration + mission.drive_time_s);
    const Eigen::Isometry3d body = body_at(station_start);
    run.true_station_poses.push_back(body);
    for (int j = 0; j < scans_per_station; ++j) {
      t = station_start + mission.scan_spacing_s * (j + 0.5);
      const double tilt = j == 0 ? 0.0 : deg_to_rad(rig.tilts_deg[static_cast<std::size_t>(j - 1)]);
      Eigen::Isometry3d laser = body * Eigen::Translation3d(rig.mount_m) *
                                Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY());
      LawnScan scan{simulate_scan(world, laser, rig, t, laser_rng), tilt, "synthetic.log",
                    run.input.scans.size() + 1};
      run.input.scans.push_back(std::move(scan));
    }
  }
  run.end_time_s = mission.start_time_s + static_cast<double>(mission.stations.size()) *
                                              (station_duration + mission.drive_time_s);
  for (double tg = mission.start_time_s - 1.0; tg <= run.end_time_s + 1.0;
       tg += 1.0 / mission.gps_rate_hz) {
    const Eigen::Isometry3d body = body_at(tg);
    Eigen::Vector3d antenna = body * rig.gps_antenna_m;
    antenna.x() += mission.gps_noise_m * standard_normal(gps_rng);
    antenna.y() += mission.gps_noise_m * standard_normal(gps_rng);
    antenna.z() += 2.0 * mission.gps_noise_m * standard_normal(gps_rng);
    const GeodeticPoint p = plane.to_geodetic(antenna);
    GpsFix fix;
    fix.timestamp_s = tg;
    fix.latitude_deg = p.latitude_deg;
    fix.longitude_deg = p.longitude_deg;
    fix.altitude_m = p.altitude_m;
    fix.fix_quality = 4;
    run.input.fixes.push_back(fix);
  }
  for (double ti = mission.start_time_s - 1.0; ti <= run.end_time_s + 1.0;
       ti += 1.0 / mission.imu_rate_hz) {
    Attitude attitude = Attitude::from_matrix(body_at(ti).linear());
    attitude.roll_rad += mission.imu_noise_rad * standard_normal(imu_rng);
    attitude.pitch_rad += mission.imu_noise_rad * standard_normal(imu_rng);
    attitude.yaw_rad += mission.imu_noise_rad * standard_normal(imu_rng);
    ImuSample sample;
    sample.timestamp_s = ti;
    sample.orientation = attitude.quaternion();
    sample.linear_acceleration_mps2 = {0.0, 0.0, 9.81};
    run.input.imu.push_back(sample);
  }
  run.input.scans_name = "synthetic.log";
  return run;
}

// A garden like the simulator's lawn, shrunk: a wall to the north, a hedge to the west, a few
// posts, the table top (1050 × 350 mm, 0.70..0.75 m) and the flower bed (2280 × 1030 × 300 mm).
struct GardenLayout {
  Eigen::Vector2d table{3.0, 5.0};
  double table_yaw_rad = 0.2;
  Eigen::Vector2d bed{7.0, 2.5};
  double bed_yaw_rad = -0.15;
  bool table_legs = true;
};

inline LawnWorld garden(const GardenLayout& layout = {}) {
  LawnWorld world;
  world.boxes.push_back({"wall", {5.0, 9.0}, 12.0, 0.3, 0.0, 0.0, 2.5});
  world.boxes.push_back({"hedge", {-1.5, 4.0}, 0.8, 10.0, 0.0, 0.0, 1.5});
  for (int k = 0; k < 4; ++k) {
    world.boxes.push_back({"post", {1.0 + 3.0 * k, -1.5}, 0.1, 0.1, 0.0, 0.0, 1.2});
  }
  world.boxes.push_back({"table_top", layout.table, 1.05, 0.35, layout.table_yaw_rad, 0.70, 0.75});
  if (layout.table_legs) {
    const Eigen::Vector2d u(std::cos(layout.table_yaw_rad), std::sin(layout.table_yaw_rad));
    const Eigen::Vector2d v(-u.y(), u.x());
    for (const double su : {-1.0, 1.0}) {
      for (const double sv : {-1.0, 1.0}) {
        world.boxes.push_back({"leg", layout.table + su * 0.47 * u + sv * 0.13 * v, 0.04, 0.04,
                               layout.table_yaw_rad, 0.0, 0.70});
      }
    }
  }
  world.boxes.push_back({"flower_bed", layout.bed, 2.28, 1.03, layout.bed_yaw_rad, 0.0, 0.30});
  return world;
}

// Scan points around the table and the bed, facing the objects.
inline std::vector<Eigen::Vector3d> garden_stations(const GardenLayout& layout = {}) {
  std::vector<Eigen::Vector3d> stations;
  const auto facing = [](const Eigen::Vector2d& at, const Eigen::Vector2d& target) {
    const Eigen::Vector2d d = target - at;
    return Eigen::Vector3d(at.x(), at.y(), std::atan2(d.y(), d.x()));
  };
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(2.0, -0.5),
                                        Eigen::Vector2d(0.3, 2.0), Eigen::Vector2d(-2.0, 0.4)}) {
    stations.push_back(facing(layout.table + offset, layout.table));
  }
  for (const Eigen::Vector2d& offset :
       {Eigen::Vector2d(-2.5, -1.8), Eigen::Vector2d(0.5, -2.0), Eigen::Vector2d(3.0, -0.2),
        Eigen::Vector2d(1.0, 2.2), Eigen::Vector2d(-2.0, 1.8), Eigen::Vector2d(-3.0, 0.0)}) {
    stations.push_back(facing(layout.bed + offset, layout.bed));
  }
  return stations;
}

// Lawn job options matching LawnRig.
inline LawnJobOptions lawn_options_for(const LawnRig& rig = {}) {
  LawnJobOptions options;
  options.rig.gimbal_position_m = {rig.mount_m.x(), rig.mount_m.y(), rig.mount_m.z()};
  options.poses.gps_antenna_m = {rig.gps_antenna_m.x(), rig.gps_antenna_m.y(),
                                 rig.gps_antenna_m.z()};
  options.poses.origin_lat_lon_alt = {kLawnOrigin.latitude_deg, kLawnOrigin.longitude_deg,
                                      kLawnOrigin.altitude_m};
  return options;
}

}  // namespace laserslam::testing
