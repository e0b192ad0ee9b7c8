#include "laserslam/pipelines/wheelchair/navigation_run.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "laserslam/common/validate.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/wheelchair/landmark_truth.h"
#include "laserslam/pipelines/wheelchair/navigation_platform.h"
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
  if (state == NavigationState::kDriving) {
    text << (stopped_by.empty() ? " (time out)" : " (stopped: " + stopped_by + ")");
  }
  text << " after " << time_s << " s, driven " << driven_length_m << " m";
  if (shortest_length_m > 0.0) text << " (shortest " << shortest_length_m << " m)";
  text << ", " << collisions << " collisions, " << plans << " plans";
  return text.str();
}

namespace {

// The planning grid the chair starts with: the site's prior map, or an empty one of its size.
PlanningGrid prior_planning_grid(const NavigationSite& site, const NavigationRunOptions& options) {
  if (options.use_prior_map) return grid_of(site.prior, options.planning);
  const std::size_t cells = static_cast<std::size_t>(site.prior.image.width) *
                            static_cast<std::size_t>(site.prior.image.height);
  return PlanningGrid(std::vector<std::uint8_t>(cells, 0), site.prior.image.width,
                      site.prior.image.height, site.prior.resolution_m, site.prior.origin_m,
                      options.planning);
}

std::string localization_name(Localization localization) {
  for (const auto& [value, name] : enum_names(localization)) {
    if (value == localization) return std::string(name);
  }
  return "";
}

// Where the control cycle takes the pose from: FastSLAM on the scan's landmarks, dead
// reckoning, or the simulator's truth; the dead-reckoned pose is kept in every case.
class Localizer {
 public:
  Localizer(const NavigationRunOptions& options, const Pose2& start, double time_s,
            const Pose2& first_odometry)
      : kind_(options.localization),
        extractor_(options.landmarks),
        slam_(options.fastslam, start, time_s),
        previous_odometry_(first_odometry),
        dead_reckoning_(start) {}

  Pose2 update(const RobotStep& step) {
    const Pose2 delta = Pose2::between(previous_odometry_, step.odometry.pose);
    previous_odometry_ = step.odometry.pose;
    dead_reckoning_ = dead_reckoning_ * delta;
    switch (kind_) {
      case Localization::kFastSlam: {
        const auto landmarks = extractor_.extract(step.scan).landmarks;
        slam_.step(step.timestamp_s, delta, to_base_frame(landmarks, step.scan.laser_offset),
                   SensorView::of(step.scan));
        return slam_.best_pose();
      }
      case Localization::kOdometry:
        return dead_reckoning_;
      case Localization::kTruth:
        return step.truth.pose;
    }
    return dead_reckoning_;
  }
  const Pose2& dead_reckoning() const { return dead_reckoning_; }
  const FastSlam& fastslam() const { return slam_; }  // the live page's particles (--serve)
  std::vector<LandmarkEstimate> landmarks() const {
    return kind_ == Localization::kFastSlam ? slam_.best_landmarks()
                                            : std::vector<LandmarkEstimate>{};
  }

 private:
  Localization kind_;
  LandmarkExtractor extractor_;
  FastSlam slam_;
  Pose2 previous_odometry_;
  Pose2 dead_reckoning_;
};

// Root-mean-square and worst of the localization errors over the control cycles.
struct LocalizationErrors {
  double squares = 0.0;
  double max_m = 0.0;
  std::size_t cycles = 0;
  void add(const Pose2& estimate, const Pose2& truth) {
    const double error = (estimate.translation() - truth.translation()).norm();
    squares += error * error;
    max_m = std::max(max_m, error);
    ++cycles;
  }
};

// The closed loop of one task: each cycle navigation and steering on the current estimate, the
// platform's move, localization, then the laser map and (now and then) the planning grid.
class ClosedLoop {
 public:
  ClosedLoop(NavigationPlatform& platform, RobotStep first, const NavigationSite& site,
             const NavigationTask& task, const NavigationRunOptions& options)
      : options_(options),
        platform_(platform),
        start_time_s_(first.timestamp_s),
        mapper_(options.mapper),
        prior_(prior_planning_grid(site, options)),
        planning_(prior_),
        navigator_(options.navigator, task.goal),
        step_(std::move(first)),
        localizer_(options, task.start, step_.timestamp_s, step_.odometry.pose),
        estimate_(task.start) {
    result_.task = task;
    mapper_.insert(step_.scan, estimate_ * step_.scan.laser_offset);
    record();
    planning_.reset_obstacles(prior_.obstacle_cells(), mapper_.grid());
    last_grid_update_s_ = platform_.time_s();
  }

  NavigationRunResult run(const ProgressCallback& progress, LiveFeed* live) {
    while (cycle()) {
      if (live != nullptr) {
        publish_fastslam(*live, localizer_.fastslam(), estimate_, step_.timestamp_s,
                         navigator_.path(), mapper_.grid());
      }
      if (progress && cycles_ % 50 == 0) {
        const double elapsed_s = platform_.time_s() - start_time_s_;
        progress({cycles_, 0, std::min(1.0, elapsed_s / options_.max_time_s)});
      }
    }
    return finish();
  }
  const LocalizationErrors& errors() const { return errors_; }
  std::size_t cycles() const { return cycles_; }

 private:
  // One control cycle; false when the navigation has ended (reached, stuck, no path, time out)
  // or the platform has stopped.
  bool cycle() {
    const NavigationCommand command = navigator_.update(platform_.time_s(), estimate_, step_.scan,
                                                        platform_.speed_mps(), &planning_);
    result_.state = command.state;
    result_.plan_status = command.plan_status;
    if (command.state != NavigationState::kDriving) return false;
    if (platform_.time_s() - start_time_s_ >= options_.max_time_s) return false;
    std::optional<RobotStep> next = platform_.step(command.speed_mps, command.turn_rate_radps);
    if (!next) {
      result_.stopped_by = platform_.end_reason();
      return false;
    }
    ++cycles_;
    take(std::move(*next));
    // Real time: the readings that came while this cycle ran (a plan, a grid rebuild) are
    // localized and mapped on too; the next command is computed on the newest of them.
    while (std::optional<RobotStep> waiting = platform_.arrived()) take(std::move(*waiting));
    if (platform_.time_s() - last_grid_update_s_ >= options_.grid_update_period_s) {
      planning_.reset_obstacles(prior_.obstacle_cells(), mapper_.grid());
      last_grid_update_s_ = platform_.time_s();
    }
    return true;
  }

  // Localization and the laser map on one reading.
  void take(RobotStep reading) {
    step_ = std::move(reading);
    estimate_ = localizer_.update(step_);
    platform_.localized(estimate_);
    if (platform_.has_truth()) errors_.add(estimate_, step_.truth.pose);
    mapper_.insert(step_.scan, estimate_ * step_.scan.laser_offset);
    record();
  }

  void record() {
    if (platform_.has_truth()) result_.truth.push_back({step_.timestamp_s, step_.truth.pose});
    result_.estimate.push_back({step_.timestamp_s, estimate_});
    result_.odometry.push_back({step_.timestamp_s, localizer_.dead_reckoning()});
    result_.log.emplace_back(step_.odometry);
    if (platform_.has_truth()) result_.log.emplace_back(step_.truth);
    result_.log.emplace_back(step_.scan);
  }

  NavigationRunResult finish() {
    result_.reached = result_.state == NavigationState::kReached;
    result_.time_s = platform_.time_s() - start_time_s_;
    result_.driven_length_m = platform_.path_length_m();
    result_.collisions = platform_.collisions();
    result_.plans = navigator_.plans();
    result_.planned_paths = navigator_.plan_history();
    result_.landmarks = localizer_.landmarks();
    result_.laser_map = mapper_.grid();
    return std::move(result_);
  }

  const NavigationRunOptions& options_;
  NavigationPlatform& platform_;
  double start_time_s_;
  KnownPoseMapper mapper_;
  const PlanningGrid prior_;
  PlanningGrid planning_;
  Navigator navigator_;
  RobotStep step_;
  Localizer localizer_;
  Pose2 estimate_;
  double last_grid_update_s_ = 0.0;
  std::size_t cycles_ = 0;
  LocalizationErrors errors_;
  NavigationRunResult result_;
};

void set_run_metrics(NavigationRunResult& result, const ShortestPath& shortest,
                     const ClosedLoop& loop, const NavigationRunOptions& options, double wall_s) {
  const LocalizationErrors& errors = loop.errors();
  const NavigationTask& task = result.task;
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
  m.set("cycles", loop.cycles());
  if (!result.stopped_by.empty()) m.set("stopped_by", result.stopped_by);
  m.set("driven_length_m", result.driven_length_m);
  m.set("collisions", result.collisions);
  m.set("plans", result.plans);
  if (shortest.status == PlanStatus::kFound) {
    m.set("shortest_length_m", shortest.length_m);
    if (shortest.length_m > 0.0)
      m.set("path_length_ratio", result.driven_length_m / shortest.length_m);
  }
  // Without the platform's truth the estimate is all there is.
  const Trajectory& driven = result.truth.empty() ? result.estimate : result.truth;
  m.set("final_distance_to_goal_m", (driven.back().pose.translation() - task.goal).norm());
  if (errors.cycles > 0) {
    m.set("localization_rmse_m", std::sqrt(errors.squares / static_cast<double>(errors.cycles)));
    m.set("localization_max_error_m", errors.max_m);
    m.set("odometry_rmse_m", evaluate_trajectory(result.odometry, result.truth).rmse_m);
  }
  m.set("localization", localization_name(options.localization));
  m.set("landmarks_mapped", result.landmarks.size());
  m.set("wall_time_s", wall_s);
  m.set("realtime_factor", result.time_s / std::max(wall_s, 1e-9));
}

}  // namespace

NavigationRunResult run_navigation(const ScenarioOptions& scenario, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const ProgressCallback& progress, LiveFeed* live) {
  SimulatedPlatform platform(std::make_unique<RobotSimulation>(scenario_world(scenario),
                                                               robot_simulation_options(scenario),
                                                               task.start, scenario.start_time_s));
  return run_navigation(platform, site, task, options, progress, live);
}

NavigationRunResult run_navigation(NavigationPlatform& platform, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const ProgressCallback& progress, LiveFeed* live) {
  options.validate();
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<RobotStep> first = platform.observe();
  if (!first) throw DeviceError("no first reading from the platform: " + platform.end_reason());
  ClosedLoop loop(platform, std::move(*first), site, task, options);
  NavigationRunResult result = loop.run(progress, live);
  const ShortestPath shortest = shortest_path(site, task.start.translation(), task.goal);
  result.shortest_length_m = shortest.length_m;
  result.shortest_waypoints = shortest.waypoints;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  set_run_metrics(result, shortest, loop, options, wall_s);
  return result;
}

}  // namespace laserslam
