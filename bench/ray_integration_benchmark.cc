// Cells updated per second when integrating scans into the occupancy grid.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/random.h"
#include "laserslam/grid/ray_traversal.h"
#include "laserslam/grid/scan_inserter.h"

namespace laserslam {
namespace {

// A 180-beam scan in a 20 × 10 m room seen from near its centre (Intel-like geometry).
LaserScan room_scan(Rng& rng) {
  LaserScan scan;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / 180;
  scan.range_max_m = 40.0;
  for (int i = 0; i < 180; ++i) {
    const double a = scan.angle(static_cast<std::size_t>(i));
    const double tx = std::abs(10.0 / std::cos(a));
    const double ty = std::abs(5.0 / std::sin(a));
    scan.ranges_m.push_back(static_cast<float>(std::min(tx, ty) + 0.01 * standard_normal(rng)));
  }
  return scan;
}

void BM_InsertScan(benchmark::State& state) {
  Rng rng = make_rng(1, 0);
  const LaserScan scan = room_scan(rng);
  GridOptions options;
  options.resolution_m = 0.05;
  OccupancyGrid grid(options);
  const ScanInserter inserter;
  const RangeDataOptions range_options;
  std::size_t cells = 0;
  int k = 0;
  for (auto _ : state) {
    const Pose2 pose(0.01 * (k % 50), 0.01 * (k % 30), 0.001 * (k % 100));
    ++k;
    cells += inserter.insert(make_range_data(scan, pose, range_options), grid);
  }
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
  state.counters["beams_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * 180),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_InsertScan);

void BM_RayTraversal(benchmark::State& state) {
  const double length_m = static_cast<double>(state.range(0));
  std::size_t cells = 0;
  double angle = 0.0;
  for (auto _ : state) {
    angle += 0.01;
    const Eigen::Vector2d end(length_m * std::cos(angle), length_m * std::sin(angle));
    traverse_ray({0.013, 0.027}, end, 0.05, [&cells](const Cell&) { ++cells; });
  }
  benchmark::DoNotOptimize(cells);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayTraversal)->Arg(5)->Arg(30);

}  // namespace
}  // namespace laserslam

BENCHMARK_MAIN();
