#include "laserslam/slam/graph/local_slam.h"

#include <algorithm>
#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void LocalSlamOptions::validate() const {
  validate_nested(node_policy, "node_policy");
  validate_nested(submaps, "submaps");
  require_non_negative(search_linear_floor_m, "search_linear_floor_m");
  require_non_negative(search_linear_per_m, "search_linear_per_m");
  require_non_negative(search_linear_max_m, "search_linear_max_m");
  require_non_negative(search_angular_floor_rad, "search_angular_floor_rad");
  require_non_negative(search_angular_per_rad, "search_angular_per_rad");
  require_non_negative(search_angular_per_m, "search_angular_per_m");
  require_in_range(search_angular_max_rad, 0.0, 3.15, "search_angular_max_rad");
  require_non_negative(no_odometry_linear_window_m, "no_odometry_linear_window_m");
  require_in_range(no_odometry_angular_window_rad, 0.0, 3.15, "no_odometry_angular_window_rad");
  require_in_range(min_match_score, 0.0, 1.0, "min_match_score");
  require_in_range(second_hypothesis_window_share, 0.0, 10.0, "second_hypothesis_window_share");
  require_in_range(second_hypothesis_min_gain, 0.0, 1.0, "second_hypothesis_min_gain");
}

LocalSlam::LocalSlam(const LocalSlamOptions& options, const ScanMapOptions& map,
                     MotionSource motion)
    : options_(options),
      map_(map),
      motion_(motion),
      matcher_(map.matcher),
      submaps_(options.submaps, map.grid, map.distance_field, map.range_data, map.sensor_model),
      node_policy_(options.node_policy) {
  options_.validate();
}

void LocalSlam::resume(const LocalStart& start) {
  start_ = start;
  start_->map = nullptr;
  if (start.map != nullptr) submaps_.seed(*start.map);
}

SearchWindow LocalSlam::window_for(const Pose2& predicted_motion) const {
  if (motion_ == MotionSource::kNone) {
    return {options_.no_odometry_linear_window_m, options_.no_odometry_angular_window_rad};
  }
  const double distance = predicted_motion.translation().norm();
  const double turn = std::abs(predicted_motion.theta());
  return {std::min(options_.search_linear_max_m,
                   options_.search_linear_floor_m + options_.search_linear_per_m * distance),
          std::min(options_.search_angular_max_rad, options_.search_angular_floor_rad +
                                                        options_.search_angular_per_rad * turn +
                                                        options_.search_angular_per_m * distance)};
}

ScanMatch LocalSlam::match_prediction(const std::vector<Eigen::Vector2d>& points,
                                      const Pose2& motion, double timestamp_s) const {
  const Submap* submap = submaps_.matching_submap();
  const SearchWindow window = window_for(motion);
  ScanMatch match = matcher_.match(submap->field(), points, *last_pose_ * motion, window);
  if (motion_ != MotionSource::kOdometry || !options_.second_hypothesis) return match;
  const Pose2 steady = velocity_.step(timestamp_s);
  const Pose2 apart = Pose2::between(motion, steady);
  const double share = options_.second_hypothesis_window_share;
  if (apart.translation().norm() <= share * window.linear_m &&
      std::abs(apart.theta()) <= share * window.angular_rad) {
    return match;
  }
  ScanMatch other = matcher_.match(submap->field(), points, *last_pose_ * steady, window);
  const bool other_better =
      other.valid &&
      (!match.valid || other.score > match.score + options_.second_hypothesis_min_gain);
  return other_better ? other : match;
}

LocalScan LocalSlam::add_scan(const LaserScan& scan, const std::optional<Pose2>& odometry) {
  ++scans_;
  const bool with_odometry = motion_ == MotionSource::kOdometry;
  std::vector<Eigen::Vector2d> points = scan_points(scan, map_.points);
  LocalScan result;
  if (!last_pose_) {
    // The first scan starts the local frame at its odometry pose (identity without odometry),
    // or continues where the resumed run ended.
    result.local_pose = with_odometry && odometry ? *odometry : Pose2();
    if (start_) {
      result.local_pose = with_odometry && odometry && start_->odometry
                              ? start_->pose * Pose2::between(*start_->odometry, *odometry)
                              : start_->pose;
    }
    node_policy_.should_update(Pose2(), scan.timestamp_s);  // the first scan is a node
    result.node =
        make_node(scan, odometry, result.local_pose, std::move(points), Eigen::Matrix3d::Zero());
  } else {
    const Pose2 motion = with_odometry
                             ? Pose2::between(*last_odometry_, odometry.value_or(*last_odometry_))
                             : velocity_.step(scan.timestamp_s);
    const Pose2 predicted = *last_pose_ * motion;
    result.local_pose = predicted;
    const ScanMatch match = match_prediction(points, motion, scan.timestamp_s);
    if (match.valid && match.score >= options_.min_match_score) {
      result.local_pose = match.pose;
      result.matched = true;
      ++matched_scans_;
    }
    const Pose2 since_last = Pose2::between(*last_pose_, result.local_pose);
    if (node_policy_.should_update(since_last, scan.timestamp_s)) {
      result.node = make_node(
          scan, odometry, result.local_pose, std::move(points),
          result.matched ? match.constrained_information : Eigen::Matrix3d::Zero().eval());
    }
  }
  last_pose_ = result.local_pose;
  if (with_odometry) last_odometry_ = odometry.value_or(last_odometry_.value_or(Pose2()));
  velocity_.observe({scan.timestamp_s, result.local_pose});
  return result;
}

std::optional<LocalNode> LocalSlam::make_node(const LaserScan& scan,
                                              const std::optional<Pose2>& odometry,
                                              const Pose2& pose,
                                              std::vector<Eigen::Vector2d> points,
                                              const Eigen::Matrix3d& information) {
  LocalNode node;
  node.index = nodes_++;
  node.timestamp_s = scan.timestamp_s;
  node.local_pose = pose;
  if (motion_ == MotionSource::kOdometry) node.odometry = odometry;
  node.scan = scan;
  node.scan.intensities.clear();
  node.points = std::move(points);
  node.information = information;
  node.submaps = submaps_.insert(node.index, node.scan, pose);
  return node;
}

}  // namespace laserslam
