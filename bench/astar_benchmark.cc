// A* planning time on a 1000 x 1000 grid (0.1 m cells: a 100 x 100 m site) with random box
// obstacles, corner to corner, and the planning grid's construction (distance transform, costs).
#include <benchmark/benchmark.h>

#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/navigation/astar.h"

namespace laserslam {
namespace {

std::vector<std::uint8_t> random_boxes(int size, double fill, std::uint64_t seed) {
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(size) * static_cast<std::size_t>(size),
                                    0);
  Rng rng = make_rng(seed, 0);
  std::size_t covered = 0;
  const auto target = static_cast<std::size_t>(fill * static_cast<double>(blocked.size()));
  while (covered < target) {
    const int w = 5 + static_cast<int>(uniform01(rng) * 30);
    const int h = 5 + static_cast<int>(uniform01(rng) * 30);
    const int x0 = static_cast<int>(uniform01(rng) * (size - w));
    const int y0 = static_cast<int>(uniform01(rng) * (size - h));
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) {
        auto& cell = blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                             static_cast<std::size_t>(x)];
        covered += cell == 0 ? 1 : 0;
        cell = 1;
      }
    }
  }
  // Keep the corners free for start and goal.
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 30; ++x) {
      blocked[static_cast<std::size_t>(y * size + x)] = 0;
      blocked[static_cast<std::size_t>((size - 1 - y) * size + (size - 1 - x))] = 0;
    }
  }
  return blocked;
}

void BM_PlanningGrid1000(benchmark::State& state) {
  const auto blocked = random_boxes(1000, static_cast<double>(state.range(0)) / 100.0, 1);
  for (auto _ : state) {
    PlanningGrid grid(blocked, 1000, 1000, 0.1, Eigen::Vector2d::Zero(), PlanningGridOptions{});
    benchmark::DoNotOptimize(grid.cost_factor({500, 500}));
  }
}
BENCHMARK(BM_PlanningGrid1000)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_AStar1000(benchmark::State& state) {
  const auto blocked = random_boxes(1000, static_cast<double>(state.range(0)) / 100.0, 1);
  const PlanningGrid grid(blocked, 1000, 1000, 0.1, Eigen::Vector2d::Zero(), PlanningGridOptions{});
  AStarOptions options;
  options.smooth = state.range(1) != 0;
  std::size_t expansions = 0;
  double length = 0.0;
  for (auto _ : state) {
    const PlannedPath path = plan_path(grid, {1.0, 1.0}, {99.0, 99.0}, options);
    if (!path.found()) state.SkipWithError("no path");
    expansions = path.expansions;
    length = path.length_m;
    benchmark::DoNotOptimize(path.cost);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["path_length_m"] = length;
}
BENCHMARK(BM_AStar1000)
    ->Args({0, 1})
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({20, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace laserslam

BENCHMARK_MAIN();
