#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "laserslam/io/marker_file.h"
#include "laserslam/sim/robot_simulation.h"
#include "laserslam/sim/scenario_options.h"
#include "laserslam/sim/simulation.h"

namespace laserslam {

struct ScenarioInfo {
  std::string name;
  std::string platform;  // walker (helmet), mower (lawn), robot (wheelchair)
  std::string description;
};

// The built-in scenarios (`laserslam scenarios`), in a fixed order.
const std::vector<ScenarioInfo>& scenario_list();
// The scenario's default options; throws ConfigError naming the known scenarios when unknown.
ScenarioOptions scenario_defaults(const std::string& name);

// A scenario ready to run: its world, the simulation (a MeasurementSource), and what the run's
// evaluation needs besides (markers passed by the walker, dimensions for scenario.yaml).
struct ScenarioRun {
  ScenarioInfo info;
  ScenarioOptions options;
  std::shared_ptr<const RayCaster> world;
  std::unique_ptr<Simulation> simulation;
  // Surveyed markers, one entry per pass (the same id may appear on the way out and back),
  // sorted by time; empty for scenarios without markers.
  std::vector<ReferenceMarker> markers;
  YAML::Node dimensions;  // what scenario.yaml lists under "dimensions"
  double path_length_m = 0.0;
};

// Builds the run for options.scenario (validates the options first). Deterministic.
ScenarioRun make_scenario(const ScenarioOptions& options);

// The scenario's world as a ray caster (the built-in one, or options.world_file).
std::shared_ptr<const RayCaster> scenario_world(const ScenarioOptions& options);

// For the wheelchair's closed loop: the platform options of a robot scenario (laser, mount,
// odometry, drive limits, seed), to build a RobotSimulation in scenario_world(options).
RobotSimulationOptions robot_simulation_options(const ScenarioOptions& options);

}  // namespace laserslam
