#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/io/metrics.h"
#include "laserslam/landmarks/landmark_extractor.h"
#include "laserslam/navigation/navigator.h"
#include "laserslam/report/live_feed.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/sim/scenario_options.h"
#include "laserslam/sim/world_raster.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/known_pose_mapper.h"

namespace laserslam {

// Where the control cycle takes the chair's pose from.
enum class Localization {
  kFastSlam,  // the system: FastSLAM over CSS corners and poles
  kOdometry,  // dead reckoning (to show what localization buys)
  kTruth,     // the simulator's exact pose (to separate navigation from localization faults)
};

inline constexpr std::array<std::pair<Localization, std::string_view>, 3> enum_names(Localization) {
  return {{{Localization::kFastSlam, "fastslam"},
           {Localization::kOdometry, "odometry"},
           {Localization::kTruth, "truth"}}};
}

struct NavigationRunOptions {
  Localization localization = Localization::kFastSlam;
  // Plan on the site's map (the world's footprint, as a wheelchair would have its campus map)
  // plus the obstacles the laser has seen, or on the laser's map alone (unknown = free).
  bool use_prior_map = true;
  // World objects whose name starts with this are missing from the prior map: the chair learns
  // of them by looking (the U-shaped trap). Empty: the prior map is complete.
  std::string unmapped_prefix = "trap";
  LandmarkExtractorOptions landmarks;
  FastSlamOptions fastslam;
  NavigatorOptions navigator;
  PlanningGridOptions planning;
  KnownPoseMapperOptions mapper;      // the laser's obstacle map, at the estimated poses
  double grid_update_period_s = 0.5;  // the planning grid is rebuilt from it this often
  double max_time_s = 400.0;
  // Random tasks (no goal given): start and goal this far apart along the shortest path, with
  // this much clearance around both.
  double min_task_distance_m = 15.0;
  double max_task_distance_m = 60.0;
  double task_clearance_m = 0.8;

  NavigationRunOptions();
  template <typename Visitor>
  void visit(Visitor& v) {
    v("localization", localization);
    v("use_prior_map", use_prior_map);
    v("unmapped_prefix", unmapped_prefix);
    v("landmarks", landmarks);
    v("fastslam", fastslam);
    v("navigator", navigator);
    v("planning", planning);
    v("mapper", mapper);
    v("grid_update_period_s", grid_update_period_s);
    v("max_time_s", max_time_s);
    v("min_task_distance_m", min_task_distance_m);
    v("max_task_distance_m", max_task_distance_m);
    v("task_clearance_m", task_clearance_m);
  }
  void validate() const;
};

struct NavigationTask {
  Pose2 start;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

// The simulated site as the navigation sees it: the true footprint (collision-free shortest
// paths, random tasks) and the prior map (without the unmapped objects).
struct NavigationSite {
  WorldRaster truth;  // every object in the chair's height band, at the planning resolution
  WorldRaster prior;  // the chair's map (without the unmapped objects)
  std::vector<Landmark> landmarks;  // true corners and poles at the laser's height
  // The truth inflated by the chair's radius only (no margin, no wall cost): shortest
  // collision-free paths; and by radius + task clearance: where random tasks may start and end.
  std::optional<PlanningGrid> footprint;
  std::optional<PlanningGrid> roomy;
};
NavigationSite make_navigation_site(const ScenarioOptions& scenario,
                                    const NavigationRunOptions& options);

// Length of the shortest path for the chair's footprint (inflated by its radius only, no wall
// cost), smoothed; nullopt with the reason when there is none.
struct ShortestPath {
  PlanStatus status = PlanStatus::kUnreachable;
  std::vector<Eigen::Vector2d> waypoints;
  double length_m = 0.0;
};
ShortestPath shortest_path(const NavigationSite& site, const Eigen::Vector2d& start,
                           const Eigen::Vector2d& goal);

// A reachable start (with a random heading) and goal drawn from `seed`; nullopt when no pair is
// found after many draws.
std::optional<NavigationTask> random_task(const NavigationSite& site,
                                          const NavigationRunOptions& options, std::uint64_t seed);

struct NavigationRunResult {
  NavigationState state = NavigationState::kDriving;  // kDriving at the end: time out
  // The platform stopped before the navigation ended: why (interrupted, the link lost).
  std::string stopped_by;
  PlanStatus plan_status = PlanStatus::kFound;
  NavigationTask task;
  bool reached = false;
  double time_s = 0.0;
  double driven_length_m = 0.0;
  double shortest_length_m = 0.0;
  std::size_t collisions = 0;
  std::size_t plans = 0;
  Trajectory truth;
  Trajectory estimate;
  Trajectory odometry;
  std::vector<std::vector<Eigen::Vector2d>> planned_paths;
  std::vector<Eigen::Vector2d> shortest_waypoints;
  std::vector<LandmarkEstimate> landmarks;
  OccupancyGrid laser_map;
  std::vector<Measurement> log;  // scans, odometry and truth, in time order
  Metrics metrics;

  std::string summary() const;
};

// The closed loop on the simulator: each control cycle localization (FastSLAM on the scan's
// landmarks and the odometry), navigation (A* on the prior map + laser map, replanning) and
// steering (VFH+), then the platform moves for one cycle under its speed and turn limits.
// Returns whatever happened (reached, stuck, no path, time out, collisions); only bad options
// or a task starting inside an object throw.
// `live`: a live page's feed (--serve), or nullptr.
NavigationRunResult run_navigation(const ScenarioOptions& scenario, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const ProgressCallback& progress = {}, LiveFeed* live = nullptr);

class NavigationPlatform;
// The same closed loop on any platform: a scanner and a platform channel (device_platform.h)
// instead of the simulator in this process. Without truth from the platform, the truth-based
// metrics are left out and the distance to the goal is the estimate's. Throws DeviceError when
// the platform gives no first reading. `live`: a live page's feed (--serve), or nullptr.
NavigationRunResult run_navigation(NavigationPlatform& platform, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const ProgressCallback& progress = {}, LiveFeed* live = nullptr);

// navigation.png (site, laser map, landmarks, planned, shortest and driven paths), laser.log
// (CARMEN: scans, odometry, truth), trajectory.tum, truth.tum, plans.json, landmarks.json,
// metrics.json.
void write_navigation_outputs(const std::filesystem::path& directory,
                              const NavigationRunResult& result, const NavigationSite& site);

}  // namespace laserslam
