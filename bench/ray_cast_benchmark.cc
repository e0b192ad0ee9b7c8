// Beams per second of the simulator's 3D ray casting (issue 4 target: >= 2 million beams/s on
// one core in the corridor world). Each benchmark casts whole scans from the poses a scenario's
// walk or drive actually visits, so the mix of short and long beams is the real one.
//   build/release/bench/ray_cast_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <vector>

#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

struct Poses {
  std::shared_ptr<const RayCaster> world;
  LaserModelOptions laser;
  std::vector<Eigen::Isometry3d> laser_poses;
};

Poses scenario_poses(const std::string& name) {
  ScenarioRun run = make_scenario(scenario_defaults(name));
  Poses poses{run.world, run.options.laser, {}};
  for (const double t : run.simulation->setup().scan_times_s)
    poses.laser_poses.push_back(run.simulation->laser_pose(t));
  return poses;
}

// Exact scans (no noise): ray casting only.
void cast_scans(benchmark::State& state, const std::string& scenario) {
  const Poses poses = scenario_poses(scenario);
  const LaserSimulator laser(poses.laser);
  std::size_t beams = 0;
  std::size_t hits = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const LaserScan scan = laser.scan(*poses.world, poses.laser_poses[i], 0.0, nullptr);
    benchmark::DoNotOptimize(scan.ranges_m.data());
    beams += scan.size();
    hits += scan.hit_count();
    i = (i + 1) % poses.laser_poses.size();
  }
  state.counters["beams_per_second"] =
      benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
  state.counters["hit_fraction"] =
      beams > 0 ? static_cast<double>(hits) / static_cast<double>(beams) : 0.0;
  state.counters["faces_indexed"] = static_cast<double>(poses.world->indexed_faces());
}

// A whole simulated scan as `laserslam sim` makes it: ray casting plus noise.
void noisy_scans(benchmark::State& state, const std::string& scenario) {
  const Poses poses = scenario_poses(scenario);
  const LaserSimulator laser(poses.laser);
  Rng rng = make_rng(1, kLaserStream);
  std::size_t beams = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const LaserScan scan = laser.scan(*poses.world, poses.laser_poses[i], 0.0, &rng);
    benchmark::DoNotOptimize(scan.ranges_m.data());
    beams += scan.size();
    i = (i + 1) % poses.laser_poses.size();
  }
  state.counters["beams_per_second"] =
      benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
}

void BM_CorridorOpen(benchmark::State& state) { cast_scans(state, "corridor-open"); }
void BM_CorridorClosed(benchmark::State& state) { cast_scans(state, "corridor-closed"); }
void BM_CorridorHeadMotion(benchmark::State& state) { cast_scans(state, "corridor-head-motion"); }
void BM_CorridorOpenWithNoise(benchmark::State& state) { noisy_scans(state, "corridor-open"); }
void BM_OfficeLoop8(benchmark::State& state) { cast_scans(state, "office-loop-8"); }
void BM_LawnTiltedScans(benchmark::State& state) { cast_scans(state, "lawn"); }
void BM_WheelchairLms100(benchmark::State& state) { cast_scans(state, "wheelchair-outdoor"); }

BENCHMARK(BM_CorridorOpen);
BENCHMARK(BM_CorridorClosed);
BENCHMARK(BM_CorridorHeadMotion);
BENCHMARK(BM_CorridorOpenWithNoise);
BENCHMARK(BM_OfficeLoop8);
BENCHMARK(BM_LawnTiltedScans);
BENCHMARK(BM_WheelchairLms100);

// Cell sizes: the spatial index's trade-off (faces per cell vs cells per beam).
void cell_size(benchmark::State& state, const std::string& scenario) {
  ScenarioOptions options = scenario_defaults(scenario);
  options.ray_caster.cell_size_m = static_cast<double>(state.range(0)) / 100.0;
  ScenarioRun run = make_scenario(options);
  const LaserSimulator laser(options.laser);
  std::vector<Eigen::Isometry3d> poses;
  for (const double t : run.simulation->setup().scan_times_s)
    poses.push_back(run.simulation->laser_pose(t));
  std::size_t beams = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const LaserScan scan = laser.scan(*run.world, poses[i], 0.0, nullptr);
    benchmark::DoNotOptimize(scan.ranges_m.data());
    beams += scan.size();
    i = (i + 1) % poses.size();
  }
  state.counters["beams_per_second"] =
      benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
}
void BM_CorridorCellSize(benchmark::State& state) { cell_size(state, "corridor-open"); }
void BM_WheelchairCellSize(benchmark::State& state) { cell_size(state, "wheelchair-outdoor"); }
BENCHMARK(BM_CorridorCellSize)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(10000);
BENCHMARK(BM_WheelchairCellSize)->Arg(50)->Arg(100)->Arg(200)->Arg(400);

}  // namespace
}  // namespace laserslam

BENCHMARK_MAIN();
