#include "laserslam/pipelines/lawn/lawn_job.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/perception/lawn_map_output.h"
#include "laserslam/pipelines/lawn/lawn_job_report.h"
#include "laserslam/pipelines/lawn/station_refinement.h"
#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

[[noreturn]] void fail_scan(const LawnScan& s, const std::string& message) {
  throw InputError(s.file, s.line, s.scan.sensor,
                   "scan at t=" + format_fixed(s.scan.timestamp_s, 3) + " " + message);
}

bool is_level(const LawnScan& scan, const StationOptions& options) {
  return std::abs(*scan.tilt_rad) <= options.level_tilt_rad;
}

// Gimbal angle present and within the rig's range for every scan.
void check_tilts(const LawnInput& input, const LaserRigOptions& rig) {
  for (const auto& scan : input.scans) {
    if (!scan.tilt_rad) fail_scan(scan, "has no gimbal angle (no GIMBAL line before it)");
    const double tilt = *scan.tilt_rad;
    if (tilt < rig.min_tilt_rad || tilt > rig.max_tilt_rad) {
      fail_scan(scan, "has gimbal tilt " + format_fixed(tilt, 4) + " rad (" +
                          format_fixed(rad_to_deg(tilt), 1) +
                          "°) outside [rig.min_tilt_rad, rig.max_tilt_rad] = [" +
                          format_fixed(rig.min_tilt_rad, 4) + ", " +
                          format_fixed(rig.max_tilt_rad, 4) + "] rad");
    }
  }
}

std::vector<LawnStation> group_stations(const LawnInput& input, const StationOptions& options) {
  std::vector<LawnStation> stations;
  int pass = 0;
  for (std::size_t i = 0; i < input.scans.size(); ++i) {
    const LawnScan& scan = input.scans[i];
    bool start = i == 0;
    if (i > 0) {
      const LawnScan& previous = input.scans[i - 1];
      const double gap = scan.scan.timestamp_s - previous.scan.timestamp_s;
      if (gap > options.new_pass_gap_s) ++pass;
      start =
          gap > options.max_scan_gap_s || (is_level(scan, options) && !is_level(previous, options));
    }
    if (start) {
      LawnStation station;
      station.first_scan = i;
      station.pass = pass;
      stations.push_back(station);
    }
    stations.back().end_scan = i + 1;
  }
  return stations;
}

Eigen::Isometry3d planar_correction(const Pose2& correction, const Eigen::Vector2d& about) {
  // p' = R (p - c) + c + d on the plane; heights unchanged.
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() =
      Eigen::AngleAxisd(correction.theta(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector2d shift = about + correction.translation() - correction.rotation() * about;
  transform.translation() = Eigen::Vector3d(shift.x(), shift.y(), 0.0);
  return transform;
}

Pose2 planar_pose(const Eigen::Isometry3d& transform) {
  const Eigen::Vector3d x_axis = transform.linear().col(0);
  return {transform.translation().x(), transform.translation().y(),
          std::atan2(x_axis.y(), x_axis.x())};
}

struct Context {
  const LawnInput& input;
  const LawnJobOptions& options;
  std::vector<Eigen::Isometry3d> scan_poses;  // map ← body per scan

  ProjectedGimbalScan project(std::size_t i) const {
    const LawnScan& scan = input.scans[i];
    const double tilt = *scan.tilt_rad;
    const Eigen::Isometry3d laser = map_from_laser(scan_poses[i], options.rig, tilt);
    return project_scan(scan.scan, tilt, laser, scan_poses[i].translation().z(),
                        options.projection);
  }

  // What a station's scans show of vertical structure, on the plane, with the laser position
  // of each point: its level-scan hits at obstacle height and, when the tilted scans are used,
  // their hits where the station saw one place at several heights (a wall's or a flower bed's
  // face, a post) rather than at one (a top face, the ground), which would not line up between
  // stations.
  SensedPoints match_points(const LawnStation& station) const {
    SensedPoints points;
    struct Candidate {
      Eigen::Vector2d point;
      Eigen::Vector2d sensor;
      Cell cell;
    };
    std::vector<Candidate> tilted;
    std::unordered_map<std::uint64_t, std::pair<double, double>> extent;  // cell: min, max z
    const double cell_size = options.refine_vertical_cell_m;
    const auto key = [](const Cell& c) {
      return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
             static_cast<std::uint32_t>(c.y);
    };
    for (std::size_t i = station.first_scan; i < station.end_scan; ++i) {
      const bool level = is_level(input.scans[i], options.stations);
      if (!level && !options.use_tilted_scans && !options.refine_with_tilted_scans) continue;
      const ProjectedGimbalScan projected = project(i);
      for (const auto& p : projected.points) {
        if (p.height_class == HeightClass::kGround) continue;
        const Eigen::Vector2d xy = p.point_m.head<2>();
        const Eigen::Vector2d sensor = projected.origin_m.head<2>();
        if (level && p.height_class == HeightClass::kObstacle) {
          points.points.push_back(xy);
          points.sensors.push_back(sensor);
        }
        const Cell cell = cell_of(xy, cell_size);
        auto [it, inserted] = extent.try_emplace(key(cell), p.height_m, p.height_m);
        if (!inserted) {
          it->second.first = std::min(it->second.first, p.height_m);
          it->second.second = std::max(it->second.second, p.height_m);
        }
        if (!level) tilted.push_back({xy, sensor, cell});
      }
    }
    for (const auto& c : tilted) {
      const auto& [low, high] = extent.at(key(c.cell));
      if (high - low < options.refine_vertical_extent_m) continue;
      points.points.push_back(c.point);
      points.sensors.push_back(c.sensor);
    }
    return points;
  }
};

// Corrects the stations' poses by matching their level scans (station_refinement.h); the prior
// of each is the standard error of its averaged GPS pose (times √2: the other station of a pair
// is as uncertain), or the matcher's when poses are not averaged.
void refine_station_poses(Context& context, std::vector<LawnStation>& stations) {
  const auto& o = context.options;
  std::vector<StationPoints> points(stations.size());
  for (std::size_t s = 0; s < stations.size(); ++s) {
    points[s].points = context.match_points(stations[s]);
    points[s].center = stations[s].map_from_body.translation().head<2>();
    points[s].sigma_m = o.matcher.prior_sigma_m;
    points[s].sigma_rad = o.matcher.prior_sigma_rad;
    if (o.stations.average_pose) {
      points[s].sigma_m = std::max(o.refine_min_prior_sigma_m, stations[s].position_sigma_m);
      points[s].sigma_rad = std::max(o.refine_min_prior_sigma_rad, stations[s].yaw_sigma_rad);
    }
  }
  const StationRefinement refinement =
      refine_stations(points, ScanMatcher(o.matcher), o.refinement);
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const Eigen::Isometry3d correction =
        planar_correction(refinement.corrections[s], points[s].center);
    for (std::size_t i = stations[s].first_scan; i < stations[s].end_scan; ++i) {
      context.scan_poses[i] = correction * context.scan_poses[i];
    }
    stations[s].map_from_body = correction * stations[s].map_from_body;
    stations[s].refined = refinement.matched_pairs[s] > 0;
  }
}

RangeData level_range_data(const ProjectedGimbalScan& scan) {
  RangeData data;
  data.origin = scan.origin_m.head<2>();
  for (const auto& p : scan.points) {
    // A level beam that reaches the ground (platform pitched) is free space, not an obstacle.
    if (p.height_class == HeightClass::kGround) {
      data.misses.push_back(p.point_m.head<2>());
    } else {
      data.hits.push_back(p.point_m.head<2>());
    }
  }
  for (const auto& end : scan.free_ends_m) data.misses.push_back(end.head<2>());
  return data;
}

// Map ← body at every scan's time from the GPS+IMU poses; a scan without one is an error.
std::vector<Eigen::Isometry3d> scan_poses(const LawnInput& input, const GpsImuTrajectory& poses) {
  std::vector<Eigen::Isometry3d> out(input.scans.size());
  for (std::size_t i = 0; i < input.scans.size(); ++i) {
    const BodyPoseQuery query = poses.body_pose_at(input.scans[i].scan.timestamp_s);
    if (!query.map_from_body) fail_scan(input.scans[i], "has no pose: " + query.problem);
    out[i] = *query.map_from_body;
  }
  return out;
}

// Each station's pose: its first scan's or, with average_pose, the mean of the fixes and IMU
// orientations while the mower stood there (then every scan of the station takes it).
void place_stations(Context& context, const GpsImuTrajectory& poses,
                    std::vector<LawnStation>& stations) {
  const LawnInput& input = context.input;
  for (auto& station : stations) {
    const LawnScan& first = input.scans[station.first_scan];
    if (context.options.stations.average_pose) {
      const BodyPoseQuery mean = poses.mean_body_pose(
          first.scan.timestamp_s, input.scans[station.end_scan - 1].scan.timestamp_s);
      if (!mean.map_from_body) fail_scan(first, "has no pose: " + mean.problem);
      station.position_sigma_m = mean.position_sigma_m;
      station.yaw_sigma_rad = mean.yaw_sigma_rad;
      for (std::size_t i = station.first_scan; i < station.end_scan; ++i) {
        context.scan_poses[i] = *mean.map_from_body;
      }
    }
    station.map_from_body = context.scan_poses[station.first_scan];
  }
}

// refine_station_poses, with each station's planar correction recorded.
void refine_and_record(Context& context, std::vector<LawnStation>& stations) {
  std::vector<Pose2> before;
  for (const auto& station : stations) before.push_back(planar_pose(station.map_from_body));
  refine_station_poses(context, stations);
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const Pose2 after = planar_pose(stations[s].map_from_body);
    stations[s].correction = Pose2(after.translation() - before[s].translation(),
                                   normalize_angle(after.theta() - before[s].theta()));
  }
}

struct InsertedScans {
  std::size_t level = 0;
  std::size_t tilted = 0;
  std::size_t points = 0;
};

// Every station's scans into the layers (the tilted ones only with use_tilted_scans) and its
// level scans into the level map; one trajectory pose per station.
InsertedScans insert_scans(const Context& context, LawnJobResult& result,
                           const ProgressCallback& progress) {
  const LawnInput& input = context.input;
  const LawnJobOptions& options = context.options;
  InsertedScans counts;
  for (const auto& station : result.stations) {
    for (std::size_t i = station.first_scan; i < station.end_scan; ++i) {
      const bool level = is_level(input.scans[i], options.stations);
      if (!level && !options.use_tilted_scans) continue;
      const ProjectedGimbalScan projected = context.project(i);
      result.layers.insert(projected, station.pass);
      counts.points += projected.points.size();
      if (level) {
        ++counts.level;
        result.level_map.insert(level_range_data(projected),
                                {projected.timestamp_s, planar_pose(context.scan_poses[i])});
      } else {
        ++counts.tilted;
      }
      if (progress && (i % 8 == 0)) progress({i + 1, input.scans.size(), -1.0});
    }
    result.trajectory.push_back(
        {input.scans[station.first_scan].scan.timestamp_s, planar_pose(station.map_from_body)});
  }
  return counts;
}

void set_refinement_metrics(Metrics& m, const std::vector<LawnStation>& stations) {
  std::size_t refined = 0;
  double correction_sum = 0.0;
  double correction_max = 0.0;
  for (const auto& station : stations) {
    if (!station.refined) continue;
    ++refined;
    correction_sum += station.correction.translation().norm();
    correction_max = std::max(correction_max, station.correction.translation().norm());
  }
  m.set("refined_stations", refined);
  m.set("mean_refinement_m", refined > 0 ? correction_sum / static_cast<double>(refined) : 0.0);
  m.set("max_refinement_m", correction_max);
}

void set_map_metrics(Metrics& m, const LawnJobResult& result) {
  std::size_t low_objects = 0;
  for (const auto& object : result.objects)
    low_objects += object.layer == LawnLayer::kLowObject ? 1 : 0;
  m.set("objects", result.objects.size());
  m.set("low_objects", low_objects);
  m.set("obstacle_objects", result.objects.size() - low_objects);
  std::array<std::size_t, 4> cells{};
  if (const auto bounds = result.layers.bounds()) {
    for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
      for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
        ++cells[static_cast<std::size_t>(result.layers.layer({x, y}))];
      }
    }
  }
  m.set("free_cells", cells[static_cast<std::size_t>(LawnLayer::kFree)]);
  m.set("low_object_cells", cells[static_cast<std::size_t>(LawnLayer::kLowObject)]);
  m.set("obstacle_cells", cells[static_cast<std::size_t>(LawnLayer::kObstacle)]);
}

}  // namespace

LawnJobOptions::LawnJobOptions() {
  // The lawn mower as simulated (`laserslam sim --scenario lawn`): LMS200 (8 m) on a gimbal
  // 0.3 m ahead of the body origin and 0.72 m up, GPS antenna 1.2 m up.
  rig.gimbal_position_m = {0.3, 0.0, 0.72};
  poses.gps_antenna_m = {0.0, 0.0, 1.2};
  level_map.range_data.max_usable_range_m = 8.0;
  level_map.range_data.no_return_clear_distance_m = 5.0;
  // A garden's level scans overlap little: a station that sees a table face and two posts that
  // its neighbour also saw is a good match with few points. 10 points and 5 % of the scan
  // (instead of 30 and 20 %) let those pairs in; at 50 cm GPS they took the table's worst
  // error over 30 seeds from 54 to 22 mm (docs/lawn.md).
  matcher.min_points = 10;
  matcher.point_to_line.min_matched_fraction = 0.05;
}

void StationOptions::validate() const {
  require_in_range(level_tilt_rad, 0.0, 0.5, "level_tilt_rad");
  require_positive(max_scan_gap_s, "max_scan_gap_s");
  require_positive(new_pass_gap_s, "new_pass_gap_s");
}

void LawnJobOptions::validate() const {
  validate_nested(rig, "rig");
  validate_nested(poses, "poses");
  validate_nested(stations, "stations");
  validate_nested(refinement, "refinement");
  require_positive(refine_min_prior_sigma_m, "refine_min_prior_sigma_m");
  require_positive(refine_min_prior_sigma_rad, "refine_min_prior_sigma_rad");
  require_in_range(refine_vertical_cell_m, 0.005, 1.0, "refine_vertical_cell_m");
  require_positive(refine_vertical_extent_m, "refine_vertical_extent_m");
  validate_nested(matcher, "matcher");
  validate_nested(projection, "projection");
  validate_nested(layers, "layers");
  validate_nested(objects, "objects");
  validate_nested(level_map, "level_map");
  validate_nested(map_export, "map_export");
}

LawnJobResult run_lawn_job(const LawnInput& input, const LawnJobOptions& options,
                           const ProgressCallback& progress) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  if (input.scans.empty()) throw InputError(input.scans_name, 0, "", "log holds no laser scans");
  check_tilts(input, options.rig);
  const GpsImuTrajectory poses(input.fixes, input.imu, options.poses);
  Context context{input, options, scan_poses(input, poses)};
  LawnJobResult result{LayeredGrid(options.layers),
                       KnownPoseMapper(options.level_map),
                       {},
                       {},
                       {},
                       poses.plane().origin(),
                       {}};
  result.stations = group_stations(input, options.stations);
  place_stations(context, poses, result.stations);
  if (options.refine_with_level_scans) refine_and_record(context, result.stations);
  const InsertedScans inserted = insert_scans(context, result, progress);
  result.objects = extract_objects(result.layers, options.objects);

  Metrics& m = result.metrics;
  m.set("scans", input.scans.size());
  m.set("level_scans", inserted.level);
  m.set("tilted_scans", inserted.tilted);
  m.set("points", inserted.points);
  m.set("stations", result.stations.size());
  m.set("passes", result.stations.empty() ? 0 : result.stations.back().pass + 1);
  m.set("gps_fixes", poses.fix_count());
  m.set("imu_orientations", poses.orientation_count());
  set_refinement_metrics(m, result.stations);
  set_map_metrics(m, result);
  m.set("resolution_m", options.layers.resolution_m);
  m.set("origin_latitude_deg", result.origin.latitude_deg);
  m.set("origin_longitude_deg", result.origin.longitude_deg);
  m.set("origin_altitude_m", result.origin.altitude_m);
  m.set("wall_time_s",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

void write_lawn_outputs(const std::filesystem::path& directory, const LawnJobResult& result,
                        const LawnJobOptions& options) {
  write_map(directory, result.level_map.grid(), {{&result.trajectory, {220, 30, 30}, 1}},
            options.map_export);
  std::vector<Eigen::Vector2d> stations;
  for (const auto& pose : result.trajectory) stations.push_back(pose.pose.translation());
  write_png(directory / "layers.png",
            render_lawn_map(result.layers, result.objects, stations).image);
  write_objects_json(directory / "objects.json", result.objects, options.layers.resolution_m);
  write_tum(directory / "stations.tum", result.trajectory);
  write_report_html(directory, lawn_run_report(result, options));
  result.metrics.write(directory);
}

}  // namespace laserslam
