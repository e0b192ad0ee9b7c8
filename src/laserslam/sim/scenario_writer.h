#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/io/metrics.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {

// File names of a simulated run (docs/sim.md "Output files").
struct ScenarioFiles {
  static constexpr const char* kLaserLog =
      "laser.log";                                    // CARMEN: ROBOTLASER1, TRUEPOS, ODOM, GIMBAL
  static constexpr const char* kImuLog = "imu.log";   // CARMEN IMU lines
  static constexpr const char* kGpsLog = "gps.log";   // CARMEN NMEAGGA lines
  static constexpr const char* kTruth = "truth.tum";  // planar base pose per scan
  static constexpr const char* kLaserTruth = "truth_laser.tum";  // 6-DoF laser pose per scan
  static constexpr const char* kMarkers = "markers.txt";
  static constexpr const char* kScenario = "scenario.yaml";
  static constexpr const char* kWorld = "world.yaml";
  static constexpr const char* kWorldMap = "world_map.yaml";  // + world_map.pgm
  static constexpr const char* kWorldImage = "world_map.pgm";
};

struct ScenarioOutput {
  Metrics metrics;
  std::vector<std::string> files;  // names written, sorted
};

// Runs the scenario to its end and writes every output into `directory` (which must exist and
// be writable). Every file is written atomically after the simulation finished, so a failed
// run leaves no partial output. Everything but metrics.json (it holds wall times) is
// byte-identical for the same options and seed.
ScenarioOutput write_scenario(ScenarioRun& run, const std::filesystem::path& directory,
                              const ProgressCallback& progress = {});

// The human-readable scenario.yaml text (also a --config file: its `options` section).
std::string scenario_yaml(const ScenarioRun& run, const std::vector<std::string>& files);

// A TUM trajectory of full 3D poses, "t x y z qx qy qz qw" (atomic write).
void write_tum_3d(const std::filesystem::path& path, const std::vector<double>& timestamps_s,
                  const std::vector<Eigen::Isometry3d>& poses);

}  // namespace laserslam
