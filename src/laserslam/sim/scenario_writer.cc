#include "laserslam/sim/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <chrono>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/marker_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/sim/world_file.h"
#include "laserslam/sim/world_raster.h"

namespace laserslam {
namespace {

YAML::Node flow(std::initializer_list<double> values) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (const double v : values) node.push_back(v);
  return node;
}

// yaml-cpp writes doubles with 17 digits (2.1000000000000001); a person reads 2.1. Scalars
// that are numbers are rewritten in their shortest exact form.
void tidy_numbers(YAML::Node node) {
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc() && end == text.data() + text.size() &&
        text.find_first_of(".eE") != std::string::npos) {
      const std::string shortest = format_number(value);
      if (shortest.size() < text.size()) node = shortest;
    }
  } else if (node.IsMap()) {
    for (auto entry : node) tidy_numbers(entry.second);
  } else if (node.IsSequence()) {
    for (auto item : node) tidy_numbers(item);
  }
}

YAML::Node mount_node(const Mount& m) {
  return flow({m.x_m, m.y_m, m.z_m, m.roll_deg, m.pitch_deg, m.yaw_deg});
}

YAML::Node sensors_node(const ScenarioRun& run) {
  const ScenarioOptions& o = run.options;
  const SimulationSetup& s = run.simulation->setup();
  YAML::Node sensors;
  YAML::Node laser;
  laser["model"] = o.laser.model;
  laser["beams"] = o.laser.beams;
  laser["fov_deg"] = o.laser.fov_deg();
  laser["angle_increment_deg"] = o.laser.angle_increment_deg;
  laser["range_m"] = flow({o.laser.range_min_m, o.laser.range_max_m});
  laser["range_noise_m"] = o.laser.range_noise_m;
  laser["range_noise_per_m"] = o.laser.range_noise_per_m;
  laser["scan_rate_hz"] = o.laser.scan_rate_hz;
  laser["mount_xyz_m_rpy_deg"] = mount_node(o.laser_mount);
  if (s.has_gimbal) {
    YAML::Node tilts(YAML::NodeType::Sequence);
    tilts.SetStyle(YAML::EmitterStyle::Flow);
    tilts.push_back(0.0);
    for (const double t : o.mower.tilt_steps_deg) tilts.push_back(t);
    laser["gimbal_tilts_deg"] = tilts;
  }
  sensors["laser"] = laser;
  if (s.imu.enabled) {
    YAML::Node imu;
    imu["rate_hz"] = o.imu.rate_hz;
    imu["accel_noise_mps2"] = o.imu.accel_noise_mps2;
    imu["gyro_noise_radps"] = o.imu.gyro_noise_radps;
    imu["orientation_noise_deg"] = o.imu.orientation_noise_deg;
    imu["yaw_drift_deg_per_min"] = o.imu.yaw_drift_deg_per_min;
    imu["mount_xyz_m_rpy_deg"] = mount_node(o.imu_mount);
    sensors["imu"] = imu;
  }
  if (s.gps.enabled) {
    YAML::Node gps;
    gps["rate_hz"] = o.gps.rate_hz;
    gps["horizontal_noise_m"] = o.gps.horizontal_noise_m;
    gps["outlier_probability"] = o.gps.outlier_probability;
    gps["origin_lat_lon_alt"] =
        flow({o.gps.origin_latitude_deg, o.gps.origin_longitude_deg, o.gps.origin_altitude_m});
    gps["antenna_xyz_m"] = flow({o.gps_mount.x_m, o.gps_mount.y_m, o.gps_mount.z_m});
    sensors["gps"] = gps;
  }
  if (s.odometry.enabled) {
    YAML::Node odometry;
    odometry["rate_hz"] = o.odometry.rate_hz;
    odometry["translation_noise_m_per_sqrt_m"] = o.odometry.translation_noise_m_per_sqrt_m;
    odometry["rotation_noise_rad_per_sqrt_m"] = o.odometry.rotation_noise_rad_per_sqrt_m;
    odometry["translation_scale_error"] = o.odometry.translation_scale_error;
    sensors["odometry"] = odometry;
  }
  return sensors;
}

}  // namespace

void write_tum_3d(const std::filesystem::path& path, const std::vector<double>& timestamps,
                  const std::vector<Eigen::Isometry3d>& poses) {
  AtomicFile file(path);
  file.stream() << "# timestamp x y z qx qy qz qw\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d p = poses[i].translation();
    Eigen::Quaterniond q(poses[i].linear());
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one sign, so files compare
    file.stream() << format_number(timestamps[i]) << " " << format_number(p.x()) << " "
                  << format_number(p.y()) << " " << format_number(p.z()) << " "
                  << format_number(q.x()) << " " << format_number(q.y()) << " "
                  << format_number(q.z()) << " " << format_number(q.w()) << "\n";
  }
  file.commit();
}

void write_landmarks(const std::filesystem::path& path,
                     const std::vector<WorldLandmark>& landmarks) {
  AtomicFile file(path);
  file.stream() << "# id kind x_m y_m radius_m\n";
  for (const auto& l : landmarks) {
    file.stream() << l.id << " " << landmark_kind_name(l.kind) << " "
                  << format_number(l.position.x()) << " " << format_number(l.position.y()) << " "
                  << format_number(l.radius_m) << "\n";
  }
  file.commit();
}

std::string scenario_yaml(const ScenarioRun& run, const std::vector<std::string>& files) {
  YAML::Node root;
  root["scenario"] = run.info.name;
  root["description"] = run.info.description;
  root["platform"] = run.info.platform;
  root["seed"] = run.options.seed;
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const auto& f : files) list.push_back(f);
  root["files"] = list;
  root["dimensions"] = run.dimensions;
  root["sensors"] = sensors_node(run);
  root["options"] = YAML::Load(options_to_yaml(run.options));
  tidy_numbers(root);
  YAML::Emitter out;
  out << root;
  return "# laserslam simulated scenario '" + run.info.name +
         "' (docs/sim.md)\n"
         "# " +
         run.info.description +
         "\n"
         "# Same run again: laserslam sim --scenario " +
         run.info.name + " --config scenario.yaml --out DIR\n" + out.c_str() + "\n";
}

namespace {

// The logs a scenario writes while it runs: the laser log (scans, odometry, truth) always, the
// IMU and GPS logs when the platform carries them. Committed only once all data is generated.
class ScenarioLogs {
 public:
  ScenarioLogs(const ScenarioRun& run, const std::filesystem::path& dir,
               std::vector<std::string>& files)
      : laser_(dir / ScenarioFiles::kLaserLog) {
    laser_.write_comment("simulated scenario " + run.info.name + ", seed " +
                         std::to_string(run.options.seed));
    laser_.write_comment(
        "scans carry " +
        std::string(run.options.log_pose == SimLogPose::kNone       ? "zero poses (no odometry)"
                    : run.options.log_pose == SimLogPose::kOdometry ? "wheel odometry"
                                                                    : "true poses") +
        "; TRUEPOS lines carry the ground truth");
    laser_.write_param("laserslam_scenario", run.info.name);
    const SimulationSetup& setup = run.simulation->setup();
    if (setup.imu.enabled) {
      imu_.emplace(dir / ScenarioFiles::kImuLog);
      imu_->write_comment(
          "IMU accX accY accZ qw qx qy qz magX magY magZ gyroX gyroY gyroZ t host t");
      files.emplace_back(ScenarioFiles::kImuLog);
    }
    if (setup.gps.enabled) {
      gps_.emplace(dir / ScenarioFiles::kGpsLog);
      gps_->write_comment("origin (east 0, north 0) at lat " +
                          format_number(setup.gps.origin_latitude_deg) + " lon " +
                          format_number(setup.gps.origin_longitude_deg) + " alt " +
                          format_number(setup.gps.origin_altitude_m));
      files.emplace_back(ScenarioFiles::kGpsLog);
    }
  }

  // Every measurement of the simulation into its log; progress counts scans.
  void record(Simulation& sim, const ProgressCallback& progress) {
    std::size_t scans = 0;
    while (auto measurement = sim.next()) {
      if (std::holds_alternative<ImuSample>(*measurement)) {
        imu_->write(*measurement);
      } else if (std::holds_alternative<GpsFix>(*measurement)) {
        gps_->write(*measurement);
      } else {
        laser_.write(*measurement);
        if (std::holds_alternative<LaserScan>(*measurement) && progress && ++scans % 16 == 0) {
          progress({scans, sim.setup().scan_times_s.size(), sim.fraction_consumed()});
        }
      }
    }
  }

  void commit() {
    laser_.commit();
    if (imu_) imu_->commit();
    if (gps_) gps_->commit();
  }

 private:
  CarmenWriter laser_;
  std::optional<CarmenWriter> imu_;
  std::optional<CarmenWriter> gps_;
};

// truth.tum (base, planar), laser_truth.tum (the laser in 3D), markers and landmarks.
void write_truth_files(const ScenarioRun& run, const std::filesystem::path& dir) {
  Trajectory truth;
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> laser_poses;
  for (const auto& t : run.simulation->scan_truth()) {
    truth.push_back({t.timestamp_s, t.base});
    times.push_back(t.timestamp_s);
    laser_poses.push_back(t.laser_pose);
  }
  write_tum(dir / ScenarioFiles::kTruth, truth);
  write_tum_3d(dir / ScenarioFiles::kLaserTruth, times, laser_poses);
  if (!run.markers.empty()) write_markers(dir / ScenarioFiles::kMarkers, run.markers);
  if (run.options.platform == Platform::kRobot) {
    // What the level laser can see: objects reaching its height.
    const double z = run.options.laser_mount.z_m;
    write_landmarks(dir / ScenarioFiles::kLandmarks, world_landmarks(run.world->world(), z, z));
  }
}

Metrics scenario_metrics(const ScenarioRun& run, double wall_s) {
  const Simulation& sim = *run.simulation;
  const SimulationStatistics& stats = sim.statistics();
  Metrics m;
  m.set("scenario", run.info.name);
  m.set("seed", static_cast<std::int64_t>(run.options.seed));
  m.set("scans", stats.scans);
  m.set("beams", stats.beams);
  m.set("hit_fraction",
        stats.beams > 0 ? static_cast<double>(stats.hits) / static_cast<double>(stats.beams) : 0.0);
  m.set("imu_samples", stats.imu_samples);
  m.set("gps_fixes", stats.gps_fixes);
  m.set("odometry_readings", stats.odometry_readings);
  m.set("marker_passes", run.markers.size());
  m.set("duration_s", sim.end_time_s() - sim.start_time_s());
  m.set("path_length_m", run.path_length_m);
  m.set("ray_casting_s", stats.ray_casting_s);
  m.set("beams_per_second",
        stats.ray_casting_s > 0.0 ? static_cast<double>(stats.beams) / stats.ray_casting_s : 0.0);
  m.set("wall_time_s", wall_s);
  return m;
}

}  // namespace

ScenarioOutput write_scenario(ScenarioRun& run, const std::filesystem::path& dir,
                              const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> files = {ScenarioFiles::kLaserLog,   ScenarioFiles::kTruth,
                                    ScenarioFiles::kLaserTruth, ScenarioFiles::kScenario,
                                    ScenarioFiles::kWorld,      ScenarioFiles::kWorldMap,
                                    ScenarioFiles::kWorldImage, "metrics.json"};
  ScenarioLogs logs(run, dir, files);
  logs.record(*run.simulation, progress);
  // All data generated. What could still fail for a reason other than the disk (the raster of
  // a huge world) is prepared before the first file appears.
  if (!run.markers.empty()) files.emplace_back(ScenarioFiles::kMarkers);
  if (run.options.platform == Platform::kRobot) files.emplace_back(ScenarioFiles::kLandmarks);
  std::sort(files.begin(), files.end());
  const WorldRaster raster = rasterize_world(run.world->world(), run.options.map);
  const std::string description = scenario_yaml(run, files);
  logs.commit();
  write_truth_files(run, dir);
  write_world_file(dir / ScenarioFiles::kWorld, run.world->world());
  write_pgm(dir / ScenarioFiles::kWorldImage, raster.image);
  write_map_yaml(dir / ScenarioFiles::kWorldMap, raster.map_yaml(ScenarioFiles::kWorldImage));
  write_file_atomically(dir / ScenarioFiles::kScenario, description);
  ScenarioOutput output;
  output.metrics = scenario_metrics(
      run, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  output.metrics.write(dir);
  output.files = files;
  return output;
}

}  // namespace laserslam
