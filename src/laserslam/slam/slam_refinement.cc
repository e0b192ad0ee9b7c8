#include "laserslam/slam/slam_refinement.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/slam/pose_graph.h"

namespace laserslam {
namespace {

struct ScanMatchConstraint {
  bool valid = false;
  Pose2 pose;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

// Calls visit(index, scan) for the scans of this run, in order; fails when the log has changed.
template <typename Visitor>
void for_each_scan(const SourceOpener& open, const RefinementInput& input, Visitor&& visit) {
  auto source = open();
  ScanStream stream(*source, input.laser, input.with_odometry);
  std::size_t index = 0;
  while (auto item = stream.next()) {
    if (index >= input.trajectory.size() ||
        item->scan->timestamp_s != input.trajectory[index].timestamp_s) {
      throw InputError(source->name(), 0, input.laser, "log changed while it was being mapped");
    }
    visit(index++, *item->scan);
  }
  if (index != input.trajectory.size()) {
    throw InputError(source->name(), 0, input.laser, "log changed while it was being mapped");
  }
}

}  // namespace

MatchableMap build_map_at(const SourceOpener& open, const RefinementInput& input,
                          const RbpfOptions& slam) {
  std::vector<bool> in_map(input.trajectory.size(), false);
  for (const std::size_t scan : input.map_scans) {
    if (scan < in_map.size()) in_map[scan] = true;
  }
  const ScanInserter inserter(slam.sensor_model);
  MatchableMap map =
      input.prior_map != nullptr
          ? MatchableMap(*input.prior_map,
                         DistanceField::from_grid(*input.prior_map, slam.distance_field))
          : MatchableMap(slam.grid, slam.distance_field);
  for_each_scan(open, input, [&](std::size_t index, const LaserScan& scan) {
    if (in_map[index]) map.insert(scan, input.trajectory[index].pose, slam.range_data, inserter);
  });
  return map;
}

void RefinementOptions::validate() const {
  require_in_range(passes, 1, 20, "passes");
  require_positive(matching_information_scale, "matching_information_scale");
  require_in_range(min_match_score, 0.0, 1.0, "min_match_score");
  require_non_negative(translation_sigma_per_m, "translation_sigma_per_m");
  require_non_negative(rotation_sigma_per_rad, "rotation_sigma_per_rad");
  require_non_negative(rotation_sigma_per_m, "rotation_sigma_per_m");
  require_positive(translation_sigma_floor_m, "translation_sigma_floor_m");
  require_positive(rotation_sigma_floor_rad, "rotation_sigma_floor_rad");
}

namespace {

// Every scan matched against `field` from its pose, in parallel in batches (the scans are
// re-read from the log, not kept).
std::vector<ScanMatchConstraint> match_scans(const SourceOpener& open, const RefinementInput& input,
                                             const Trajectory& trajectory,
                                             const DistanceField& field, const RbpfOptions& slam,
                                             const RefinementOptions& options,
                                             tbb::task_arena& arena) {
  const ScanMatcher matcher(slam.matcher);
  std::vector<ScanMatchConstraint> constraints(trajectory.size());
  std::vector<LaserScan> batch;
  std::vector<std::size_t> batch_index;
  const auto flush = [&] {
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, batch.size(), [&](std::size_t k) {
        const std::size_t i = batch_index[k];
        const auto points = scan_points(batch[k], slam.points);
        const ScanMatch match = matcher.match(field, points, trajectory[i].pose);
        if (!match.valid || match.score < options.min_match_score) return;
        constraints[i] = {true, match.pose,
                          options.matching_information_scale * match.constrained_information};
      });
    });
    batch.clear();
    batch_index.clear();
  };
  for_each_scan(open, input, [&](std::size_t index, const LaserScan& scan) {
    batch.push_back(scan);
    batch_index.push_back(index);
    if (batch.size() == 256) flush();
  });
  flush();
  return constraints;
}

// The information of a motion between consecutive scans: a floor plus shares of its length
// and turn, as odometry errs.
Eigen::Matrix3d motion_information(const Pose2& motion, const RefinementOptions& options) {
  const double distance = motion.translation().norm();
  const double turn = std::abs(motion.theta());
  const double st2 = std::pow(options.translation_sigma_floor_m, 2) +
                     std::pow(options.translation_sigma_per_m * distance, 2);
  const double sr2 = std::pow(options.rotation_sigma_floor_rad, 2) +
                     std::pow(options.rotation_sigma_per_rad * turn, 2) +
                     std::pow(options.rotation_sigma_per_m * distance, 2);
  return Eigen::Vector3d(1.0 / st2, 1.0 / st2, 1.0 / sr2).asDiagonal();
}

}  // namespace

RefinementResult refine_trajectory(const SourceOpener& open, const RefinementInput& input,
                                   const DistanceField& final_field, const RbpfOptions& slam,
                                   const RefinementOptions& options,
                                   const ProgressCallback& progress) {
  options.validate();
  const std::size_t n = input.trajectory.size();
  tbb::task_arena arena(slam.threads == 0 ? tbb::task_arena::automatic
                                          : static_cast<int>(slam.threads));
  RefinementResult result;
  result.trajectory = input.trajectory;
  DistanceField field = final_field;
  for (int pass = 0; pass < options.passes; ++pass) {
    const std::vector<ScanMatchConstraint> constraints =
        match_scans(open, input, result.trajectory, field, slam, options, arena);
    PoseGraph graph;
    for (const auto& stamped : result.trajectory) graph.add_node(stamped.pose);
    for (std::size_t i = 1; i < n; ++i) {
      const Pose2 motion =
          input.with_odometry
              ? Pose2::between(input.odometry[i - 1].pose, input.odometry[i].pose)
              : Pose2::between(input.trajectory[i - 1].pose, input.trajectory[i].pose);
      graph.add_relative(i - 1, i, motion, motion_information(motion, options));
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!constraints[i].valid) continue;
      graph.add_absolute(i, constraints[i].pose, constraints[i].information);
      ++count;
    }
    if (count == 0) break;  // nothing to refine against; keep the estimate's trajectory
    result.constraints = count;
    result.chi_squared_before = graph.chi_squared();
    graph.optimize(10);
    result.chi_squared_after = graph.chi_squared();
    for (std::size_t i = 0; i < n; ++i) result.trajectory[i].pose = graph.poses()[i];
    ++result.passes;
    // The map again, from the map scans at their refined poses.
    RefinementInput refined = input;
    refined.trajectory = result.trajectory;
    MatchableMap rebuilt = build_map_at(open, refined, slam);
    result.grid = std::move(rebuilt.grid);
    field = std::move(rebuilt.field);
    if (progress)
      progress(
          {static_cast<std::size_t>(pass + 1), static_cast<std::size_t>(options.passes), -1.0});
  }
  if (result.passes == 0) result.grid = OccupancyGrid(slam.grid);
  return result;
}

}  // namespace laserslam
