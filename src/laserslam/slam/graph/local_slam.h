#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/scan_matcher.h"
#include "laserslam/matching/scan_points.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/slam/graph/submap.h"
#include "laserslam/slam/motion_source.h"
#include "laserslam/slam/update_policy.h"

namespace laserslam {

// What the maps and the scan matcher of an estimator are made of (shared by the filter and the
// graph front end, so that one set of options describes the sensor and the map).
struct ScanMapOptions {
  GridOptions grid;
  RangeDataOptions range_data;
  InverseSensorModelOptions sensor_model;
  DistanceFieldOptions distance_field;
  ScanPointsOptions points;
  ScanMatcherOptions matcher;
};

struct LocalSlamOptions {
  // When a scan becomes a node of the graph (and goes into the submaps): after this much path
  // or turn since the last node (Cartographer's motion filter, Karto's minimum travel).
  UpdatePolicyOptions node_policy{0.4, 0.2, 0.0, 0};
  ActiveSubmapsOptions submaps;
  // The correlative search around the prediction covers its likely error: a floor plus a share
  // of the predicted motion (odometry errs in proportion to the distance and the turn), capped.
  double search_linear_floor_m = 0.02;
  double search_linear_per_m = 0.25;
  double search_linear_max_m = 0.5;
  double search_angular_floor_rad = 0.1;
  double search_angular_per_rad = 0.3;
  double search_angular_per_m = 0.1;
  double search_angular_max_rad = 0.4;
  // Without odometry the prediction is a constant velocity, and the search must find the motion.
  double no_odometry_linear_window_m = 0.3;
  double no_odometry_angular_window_rad = 0.35;
  // Matches scoring below this (mean end-point likelihood in [0, 1]) keep the prediction.
  double min_match_score = 0.15;
  // Odometry can stall and then catch up in one jump (a wheel slipping in a fast turn): when
  // the constant-velocity prediction lies outside this share of the odometry prediction's
  // window, the scan is matched from both, and the constant-velocity match is kept when it
  // scores this much more (the odometry's is trusted otherwise: it is right far more often).
  bool second_hypothesis = true;
  double second_hypothesis_window_share = 0.5;
  double second_hypothesis_min_gain = 0.3;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("node_policy", node_policy);
    v("submaps", submaps);
    v("search_linear_floor_m", search_linear_floor_m);
    v("search_linear_per_m", search_linear_per_m);
    v("search_linear_max_m", search_linear_max_m);
    v("search_angular_floor_rad", search_angular_floor_rad);
    v("search_angular_per_rad", search_angular_per_rad);
    v("search_angular_per_m", search_angular_per_m);
    v("search_angular_max_rad", search_angular_max_rad);
    v("no_odometry_linear_window_m", no_odometry_linear_window_m);
    v("no_odometry_angular_window_rad", no_odometry_angular_window_rad);
    v("min_match_score", min_match_score);
    v("second_hypothesis", second_hypothesis);
    v("second_hypothesis_window_share", second_hypothesis_window_share);
    v("second_hypothesis_min_gain", second_hypothesis_min_gain);
  }
  void validate() const;
};

// A scan the front end made a node: where it lies in the local frame, what it saw, and the
// submaps it went into with what the match against them says about it.
struct LocalNode {
  std::size_t index = 0;  // ordinal among the nodes
  double timestamp_s = 0.0;
  Pose2 local_pose;                     // base, local frame
  std::optional<Pose2> odometry;        // the odometry reading at the scan (with odometry)
  LaserScan scan;                       // for the map (intensities dropped)
  std::vector<Eigen::Vector2d> points;  // the matching points, base frame
  // Information of the match against the matching submap (without degenerate directions);
  // zero when the scan was not matched (the first, or a failed match).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  SubmapInsertion submaps;
};

// Where a resumed run starts: the earlier run's last pose, the odometry there, and its map.
struct LocalStart {
  Pose2 pose;
  std::optional<Pose2> odometry;
  const OccupancyGrid* map = nullptr;
};

struct LocalScan {
  Pose2 local_pose;
  bool matched = false;
  std::optional<LocalNode> node;  // when the scan became a node
};

// The graph method's front end (Hess et al. 2016, Sec. IV, "local 2D SLAM"): every scan is
// matched against the older active submap, starting from the odometry (or constant-velocity)
// prediction, by a correlative search over the prediction's likely error and Gauss-Newton
// refinement; scans that moved far enough become nodes and go into both active submaps. Poses
// are in the local frame, which drifts; the back end says where the local frame lies.
class LocalSlam {
 public:
  LocalSlam(const LocalSlamOptions& options, const ScanMapOptions& map, MotionSource motion);
  // Continues an earlier run: the first scan is placed by the motion since `start.odometry`
  // (or at `start.pose`), and the first submap holds the earlier map. Call before any scan.
  void resume(const LocalStart& start);

  // `odometry` may be another estimator's path (the particle filter's, behind which the graph
  // back end runs, with MotionSource::kOdometry): its motion is then the prediction.
  LocalScan add_scan(const LaserScan& scan, const std::optional<Pose2>& odometry);

  std::size_t nodes() const { return nodes_; }
  std::size_t matched_scans() const { return matched_scans_; }
  std::size_t scans() const { return scans_; }

 private:
  SearchWindow window_for(const Pose2& predicted_motion) const;
  ScanMatch match_prediction(const std::vector<Eigen::Vector2d>& points, const Pose2& motion,
                             double timestamp_s) const;
  std::optional<LocalNode> make_node(const LaserScan& scan, const std::optional<Pose2>& odometry,
                                     const Pose2& pose, std::vector<Eigen::Vector2d> points,
                                     const Eigen::Matrix3d& information);

  LocalSlamOptions options_;
  ScanMapOptions map_;
  MotionSource motion_;
  ScanMatcher matcher_;
  ActiveSubmaps submaps_;
  UpdatePolicy node_policy_;
  std::optional<Pose2> last_pose_;
  std::optional<LocalStart> start_;
  std::optional<Pose2> last_odometry_;
  ConstantVelocity velocity_;
  std::size_t nodes_ = 0;
  std::size_t scans_ = 0;
  std::size_t matched_scans_ = 0;
};

}  // namespace laserslam
