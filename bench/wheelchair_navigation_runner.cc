// The wheelchair's closed loop (FastSLAM localization, VFH+ steering, A* navigation with
// replanning) on wheelchair-outdoor over seeded start/goal pairs: goal reached, collisions, driven
// length over the shortest collision-free path, localization error.
// Usage: wheelchair_navigation_runner [pairs (default 20)] [first seed (default 1)]
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"

using namespace laserslam;

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 20;
  const int first = argc > 2 ? std::atoi(argv[2]) : 1;
  NavigationRunOptions options;
  ScenarioOptions scenario = scenario_defaults("wheelchair-outdoor");
  const NavigationSite site = make_navigation_site(scenario, options);
  std::printf("%5s %-28s %9s %9s %7s %5s %6s %9s %9s %8s\n", "seed", "state", "short_m", "driven_m",
              "ratio", "coll", "plans", "loc_rmse", "loc_max", "odom_rmse");
  int reached = 0;
  std::size_t collisions = 0;
  double ratio_sum = 0.0;
  double ratio_max = 0.0;
  double driven_sum = 0.0;
  double shortest_sum = 0.0;
  double localization_sum = 0.0;
  double wall_s = 0.0;
  double sim_s = 0.0;
  for (int seed = first; seed < first + pairs; ++seed) {
    const auto task = random_task(site, options, static_cast<std::uint64_t>(seed));
    if (!task) {
      std::printf("%5d no task found\n", seed);
      continue;
    }
    scenario.seed = static_cast<std::uint64_t>(seed);
    options.fastslam.seed = static_cast<std::uint64_t>(seed);
    const NavigationRunResult r = run_navigation(scenario, site, *task, options);
    const Metrics& m = r.metrics;
    const double ratio = r.driven_length_m / r.shortest_length_m;
    std::printf("%5d %-28s %9.2f %9.2f %7.3f %5zu %6zu %9.3f %9.3f %8.3f\n", seed,
                std::string(describe(r.state)).c_str(), r.shortest_length_m, r.driven_length_m,
                ratio, r.collisions, r.plans, m.number("localization_rmse_m"),
                m.number("localization_max_error_m"), m.number("odometry_rmse_m"));
    std::fflush(stdout);
    reached += r.reached ? 1 : 0;
    collisions += r.collisions;
    ratio_sum += ratio;
    ratio_max = std::max(ratio_max, ratio);
    driven_sum += r.driven_length_m;
    shortest_sum += r.shortest_length_m;
    localization_sum += m.number("localization_rmse_m");
    wall_s += m.number("wall_time_s");
    sim_s += r.time_s;
  }
  std::printf(
      "\n%d/%d reached, %zu collisions, path length ratio mean %.3f (total %.3f), max %.3f, "
      "localization RMSE mean %.3f m, %.1f s simulated in %.1f s wall\n",
      reached, pairs, collisions, ratio_sum / pairs, driven_sum / shortest_sum, ratio_max,
      localization_sum / pairs, sim_s, wall_s);
  return reached == pairs && collisions == 0 ? 0 : 1;
}
