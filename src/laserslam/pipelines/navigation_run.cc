#include "laserslam/pipelines/navigation_run.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/pipelines/landmark_truth.h"
#include "laserslam/pipelines/live_frames.h"
#include "laserslam/sim/robot_simulation.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {

NavigationRunOptions::NavigationRunOptions() {
  fastslam.particles = 30;
  mapper.grid.resolution_m = 0.1;
  // The obstacle map needs the near field only; far beams are what localization errors smear.
  mapper.range_data.max_usable_range_m = 10.0;
  mapper.range_data.no_return_clear_distance_m = 6.0;
  planning.safety_margin_m = navigator.vfh.safety_distance_m;
}

void NavigationRunOptions::validate() const {
  validate_nested(landmarks, "landmarks");
  validate_nested(fastslam, "fastslam");
  validate_nested(navigator, "navigator");
  validate_nested(planning, "planning");
  validate_nested(mapper, "mapper");
  require_positive(grid_update_period_s, "grid_update_period_s");
  require_positive(max_time_s, "max_time_s");
  require_positive(min_task_distance_m, "min_task_distance_m");
  require(max_task_distance_m >= min_task_distance_m, "max_task_distance_m",
          "must be >= min_task_distance_m");
  require_non_negative(task_clearance_m, "task_clearance_m");
}

namespace {

World without_prefix(World world, const std::string& prefix) {
  if (prefix.empty()) return world;
  const auto unmapped = [&](const std::string& name) { return name.rfind(prefix, 0) == 0; };
  std::erase_if(world.prisms, [&](const Prism& p) { return unmapped(p.name); });
  std::erase_if(world.cylinders, [&](const Cylinder& c) { return unmapped(c.name); });
  return world;
}

PlanningGridOptions footprint_only(const ScenarioOptions& scenario) {
  PlanningGridOptions options;
  options.robot_radius_m = scenario.drive.radius_m;
  options.safety_margin_m = 0.0;
  options.comfort_distance_m = options.robot_radius_m;
  options.wall_cost_weight = 0.0;
  return options;
}

PlanningGrid grid_of(const WorldRaster& raster, const PlanningGridOptions& options) {
  return PlanningGrid::from_image(raster.image, raster.resolution_m, raster.origin_m, options);
}

}  // namespace

NavigationSite make_navigation_site(const ScenarioOptions& scenario,
                                    const NavigationRunOptions& options) {
  const auto caster = scenario_world(scenario);  // owns the world
  const World& world = caster->world();
  NavigationSite site;
  WorldRasterOptions raster;
  raster.min_height_m = scenario.drive.ground_clearance_m;
  raster.max_height_m = scenario.drive.body_height_m;
  raster.margin_m = 1.0;
  raster.resolution_m = options.mapper.grid.resolution_m;
  site.truth = rasterize_world(world, raster);
  site.prior = rasterize_world(without_prefix(world, options.unmapped_prefix), raster);
  site.landmarks = landmark_truth(world, scenario.laser_mount.z_m);
  site.footprint = grid_of(site.truth, footprint_only(scenario));
  PlanningGridOptions clearance = footprint_only(scenario);
  clearance.safety_margin_m = options.task_clearance_m;
  clearance.comfort_distance_m = clearance.robot_radius_m + clearance.safety_margin_m;
  site.roomy = grid_of(site.truth, clearance);
  return site;
}

ShortestPath shortest_path(const NavigationSite& site, const Eigen::Vector2d& start,
                           const Eigen::Vector2d& goal) {
  AStarOptions astar;
  astar.snap_distance_m = 0.0;
  const PlannedPath path = plan_path(*site.footprint, start, goal, astar);
  ShortestPath result;
  result.status = path.status;
  result.waypoints = path.waypoints;
  result.length_m = path.length_m;
  return result;
}

std::optional<NavigationTask> random_task(const NavigationSite& site,
                                          const NavigationRunOptions& options, std::uint64_t seed) {
  const PlanningGrid& roomy = *site.roomy;
  Rng rng = make_rng(seed, 0x7A5C);
  // Well inside the raster: tasks lie between the site's objects, not at its open border, where
  // a chair starting with its back to the goal could leave the map while it turns.
  constexpr double kInset = 6.0;
  const Eigen::Vector2d low = site.truth.origin_m + Eigen::Vector2d(kInset, kInset);
  const Eigen::Vector2d size(site.truth.image.width * site.truth.resolution_m - 2.0 * kInset,
                             site.truth.image.height * site.truth.resolution_m - 2.0 * kInset);
  const auto draw = [&]() -> std::optional<Eigen::Vector2d> {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const Eigen::Vector2d p =
          low + Eigen::Vector2d(uniform01(rng) * size.x(), uniform01(rng) * size.y());
      if (roomy.traversable(roomy.cell_of(p))) return p;
    }
    return std::nullopt;
  };
  AStarOptions astar;
  astar.snap_distance_m = 0.0;
  AStarPlanner planner(astar);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const auto start = draw();
    const auto goal = draw();
    if (!start || !goal) return std::nullopt;
    const double straight = (*goal - *start).norm();
    if (straight < options.min_task_distance_m || straight > options.max_task_distance_m) continue;
    const PlannedPath path = planner.plan(*site.footprint, *start, *goal);
    if (!path.found() || path.length_m > options.max_task_distance_m) continue;
    NavigationTask task;
    task.start = Pose2(*start, normalize_angle(2.0 * std::numbers::pi * uniform01(rng)));
    task.goal = *goal;
    return task;
  }
  return std::nullopt;
}

std::string NavigationRunResult::summary() const {
  std::ostringstream text;
  text.precision(3);
  text << describe(state);
  if (state == NavigationState::kNoPath) text << ": " << describe(plan_status);
  if (state == NavigationState::kDriving) text << " (time out)";
  text << " after " << time_s << " s, driven " << driven_length_m << " m";
  if (shortest_length_m > 0.0) text << " (shortest " << shortest_length_m << " m)";
  text << ", " << collisions << " collisions, " << plans << " plans";
  return text.str();
}

NavigationRunResult run_navigation(const ScenarioOptions& scenario, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const ProgressCallback& progress, LiveFeed* live) {
  options.validate();
  const auto wall_start = std::chrono::steady_clock::now();
  NavigationRunResult result;
  result.task = task;
  const auto world = scenario_world(scenario);
  RobotSimulation platform(world, robot_simulation_options(scenario), task.start,
                           scenario.start_time_s);
  const LandmarkExtractor extractor(options.landmarks);
  FastSlam slam(options.fastslam, task.start, platform.time_s());
  KnownPoseMapper mapper(options.mapper);
  const PlanningGrid prior =
      options.use_prior_map
          ? grid_of(site.prior, options.planning)
          : PlanningGrid(
                std::vector<std::uint8_t>(static_cast<std::size_t>(site.prior.image.width) *
                                              static_cast<std::size_t>(site.prior.image.height),
                                          0),
                site.prior.image.width, site.prior.image.height, site.prior.resolution_m,
                site.prior.origin_m, options.planning);
  const ShortestPath shortest = shortest_path(site, task.start.translation(), task.goal);
  result.shortest_length_m = shortest.length_m;
  result.shortest_waypoints = shortest.waypoints;
  Navigator navigator(options.navigator, task.goal);

  RobotStep step = platform.observe();
  Pose2 estimate = task.start;
  Pose2 previous_odometry = step.odometry.pose;
  Pose2 dead_reckoning = task.start;
  const auto record = [&](const RobotStep& s) {
    result.truth.push_back({s.timestamp_s, s.truth.pose});
    result.estimate.push_back({s.timestamp_s, estimate});
    result.odometry.push_back({s.timestamp_s, dead_reckoning});
    result.log.emplace_back(s.odometry);
    result.log.emplace_back(s.truth);
    result.log.emplace_back(s.scan);
  };
  mapper.insert(step.scan, estimate * step.scan.laser_offset);
  record(step);
  PlanningGrid planning = prior;
  planning.reset_obstacles(prior.obstacle_cells(), mapper.grid());
  double last_grid_update = platform.time_s();
  double localization_error_sum = 0.0;
  double localization_error_max = 0.0;
  std::size_t cycles = 0;
  while (true) {
    const NavigationCommand command =
        navigator.update(platform.time_s(), estimate, step.scan, platform.speed_mps(), &planning);
    result.state = command.state;
    result.plan_status = command.plan_status;
    if (command.state != NavigationState::kDriving) break;
    if (platform.time_s() - scenario.start_time_s >= options.max_time_s) break;
    step = platform.step(command.speed_mps, command.turn_rate_radps);
    ++cycles;
    const Pose2 delta = Pose2::between(previous_odometry, step.odometry.pose);
    previous_odometry = step.odometry.pose;
    dead_reckoning = dead_reckoning * delta;
    switch (options.localization) {
      case Localization::kFastSlam: {
        const auto landmarks = extractor.extract(step.scan).landmarks;
        slam.step(step.timestamp_s, delta, to_base_frame(landmarks, step.scan.laser_offset),
                  SensorView::of(step.scan));
        estimate = slam.best_pose();
        break;
      }
      case Localization::kOdometry:
        estimate = dead_reckoning;
        break;
      case Localization::kTruth:
        estimate = step.truth.pose;
        break;
    }
    const double error = (estimate.translation() - step.truth.pose.translation()).norm();
    localization_error_sum += error * error;
    localization_error_max = std::max(localization_error_max, error);
    mapper.insert(step.scan, estimate * step.scan.laser_offset);
    if (platform.time_s() - last_grid_update >= options.grid_update_period_s) {
      planning.reset_obstacles(prior.obstacle_cells(), mapper.grid());
      last_grid_update = platform.time_s();
    }
    record(step);
    if (live != nullptr) {
      publish_fastslam(*live, slam, estimate, step.timestamp_s, navigator.path(), mapper.grid());
    }
    if (progress && cycles % 50 == 0) {
      progress({cycles, 0,
                std::min(1.0, (platform.time_s() - scenario.start_time_s) / options.max_time_s)});
    }
  }
  result.reached = result.state == NavigationState::kReached;
  result.time_s = platform.time_s() - scenario.start_time_s;
  result.driven_length_m = platform.path_length_m();
  result.collisions = platform.collisions();
  result.plans = navigator.plans();
  result.planned_paths = navigator.plan_history();
  if (options.localization == Localization::kFastSlam) result.landmarks = slam.best_landmarks();
  result.laser_map = mapper.grid();

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  Metrics& m = result.metrics;
  m.set("reached", result.reached);
  m.set("state", std::string(describe(result.state)));
  if (result.state == NavigationState::kNoPath)
    m.set("plan_status", std::string(describe(result.plan_status)));
  m.set("start_x_m", task.start.x());
  m.set("start_y_m", task.start.y());
  m.set("start_heading_deg", rad_to_deg(task.start.theta()));
  m.set("goal_x_m", task.goal.x());
  m.set("goal_y_m", task.goal.y());
  m.set("time_s", result.time_s);
  m.set("cycles", cycles);
  m.set("driven_length_m", result.driven_length_m);
  m.set("collisions", result.collisions);
  m.set("plans", result.plans);
  if (shortest.status == PlanStatus::kFound) {
    m.set("shortest_length_m", shortest.length_m);
    if (shortest.length_m > 0.0)
      m.set("path_length_ratio", result.driven_length_m / shortest.length_m);
  }
  const double final_distance = (result.truth.back().pose.translation() - task.goal).norm();
  m.set("final_distance_to_goal_m", final_distance);
  if (cycles > 0) {
    m.set("localization_rmse_m", std::sqrt(localization_error_sum / static_cast<double>(cycles)));
    m.set("localization_max_error_m", localization_error_max);
    m.set("odometry_rmse_m", evaluate_trajectory(result.odometry, result.truth).rmse_m);
  }
  m.set("localization", std::string(options.localization == Localization::kFastSlam   ? "fastslam"
                                    : options.localization == Localization::kOdometry ? "odometry"
                                                                                      : "truth"));
  m.set("landmarks_mapped", result.landmarks.size());
  m.set("wall_time_s", wall_s);
  m.set("realtime_factor", result.time_s / std::max(wall_s, 1e-9));
  return result;
}

}  // namespace laserslam
