#pragma once

#include <tbb/task_arena.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/range_data.h"
#include "laserslam/grid/scan_inserter.h"
#include "laserslam/matching/scan_matcher.h"
#include "laserslam/matching/scan_points.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/slam/motion_model.h"
#include "laserslam/slam/motion_source.h"
#include "laserslam/slam/particle.h"
#include "laserslam/slam/proposal.h"
#include "laserslam/slam/update_policy.h"

namespace laserslam {

struct RbpfOptions {
  std::size_t particles = 30;       // particles
  double resample_threshold = 0.5;  // resampleThreshold: resample when N_eff < this · N
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores; never changes a result
  MotionSource motion_source = MotionSource::kOdometry;
  // Every scan is tracked against the best particle's map: a correlative search over these
  // windows around the predicted pose (odometry, or constant velocity without it), then
  // refinement. The tracked pose starts each particle's scan match (odometry errs most in
  // heading when a robot turns fast) and places the scans between updates.
  double tracking_linear_window_m = 0.0;
  double tracking_angular_window_rad = 0.3;
  // Without odometry the search must also find the translation.
  double no_odometry_linear_window_m = 0.3;
  double no_odometry_angular_window_rad = 0.35;
  // Scans between updates at their tracked poses; false: the last update's pose plus odometry
  // (what GMapping reports).
  bool refine_between_updates = true;
  // Match only the scan points that land in observed cells of the particle's map at the
  // predicted pose: where the map ends (a corridor ahead, a room seen through a door) the
  // nearest mapped wall is not what the beam hit, and scoring it pulls the pose back towards
  // the mapped part (the map shrinks along a corridor). Off: every point is matched (GMapping).
  bool match_observed_only = false;
  GridOptions grid;             // delta
  RangeDataOptions range_data;  // maxUrange
  InverseSensorModelOptions sensor_model;
  DistanceFieldOptions distance_field;
  ScanPointsOptions points;
  ScanMatcherOptions matcher;  // sigma, iterations, ...
  MotionModelOptions motion;   // srr, srt, str, stt
  UpdatePolicyOptions update;  // linearUpdate, angularUpdate, temporalUpdate
  ProposalOptions proposal;    // lsigma/ogain analogues

  template <typename Visitor>
  void visit(Visitor& v) {
    v("particles", particles);
    v("resample_threshold", resample_threshold);
    v("seed", seed);
    v("threads", threads);
    v("motion_source", motion_source);
    v("tracking_linear_window_m", tracking_linear_window_m);
    v("tracking_angular_window_rad", tracking_angular_window_rad);
    v("no_odometry_linear_window_m", no_odometry_linear_window_m);
    v("no_odometry_angular_window_rad", no_odometry_angular_window_rad);
    v("refine_between_updates", refine_between_updates);
    v("match_observed_only", match_observed_only);
    v("grid", grid);
    v("range_data", range_data);
    v("sensor_model", sensor_model);
    v("distance_field", distance_field);
    v("points", points);
    v("matcher", matcher);
    v("motion", motion);
    v("update", update);
    v("proposal", proposal);
  }
  void validate() const;
};

// Where a filter starts: a pose, optionally a map (resuming), and the odometry reading the pose
// corresponds to (so that motion continues from it).
struct RbpfStart {
  std::optional<Pose2> pose;  // absent: the first odometry pose (identity without odometry)
  std::optional<OccupancyGrid> grid;
  std::optional<Pose2> odometry;
  // Localization (Monte Carlo localization with the same proposal): `grid` is a fixed map that
  // is never written, so memory does not grow with the log.
  bool fixed_map = false;
  // Spread of the particles around `pose` at the start (x, y, theta standard deviations).
  Eigen::Vector3d initial_sigma = Eigen::Vector3d::Zero();
};

struct NeffSample {
  std::size_t scan = 0;
  double timestamp_s = 0.0;
  double neff = 0.0;
  bool resampled = false;
};

struct RbpfStatistics {
  std::size_t scans = 0;
  std::size_t updates = 0;
  std::size_t resamplings = 0;
  std::size_t proposals = 0;           // particle updates
  std::size_t fallback_proposals = 0;  // scan match not trusted: classic proposal
  std::size_t degenerate_matches = 0;  // matches with a degenerate direction
  std::size_t tracked_scans = 0;       // scans whose tracking match was trusted
  std::vector<NeffSample> neff;        // one per update
};

// Rao-Blackwellized particle filter for grid maps, GMapping's algorithm (Grisetti et al.
// 2007): improved proposal, adaptive (selective) low-variance resampling, particles sharing
// their maps' unchanged tiles. Particles are processed in parallel (oneTBB), each with its own
// random stream make_rng(seed, update · 2^24 + particle), so the result does not depend on the
// number of threads.
class Rbpf {
 public:
  explicit Rbpf(const RbpfOptions& options, RbpfStart start = {});
  ~Rbpf();
  Rbpf(const Rbpf&) = delete;
  Rbpf& operator=(const Rbpf&) = delete;

  // One scan with the odometry pose of the base at its time (ignored without odometry; when
  // missing in odometry mode the robot is taken to have stood still). Returns true when the
  // scan updated the filter.
  bool add_scan(const LaserScan& scan, const std::optional<Pose2>& odometry);

  const std::vector<Particle>& particles() const { return particles_; }
  std::size_t best_index() const;
  const Particle& best() const { return particles_[best_index()]; }
  // The best particle's path, one pose per scan (base frame): update poses from its history,
  // the scans between updates placed relative to the update before them.
  Trajectory trajectory() const;
  const RbpfStatistics& statistics() const { return statistics_; }
  const RbpfOptions& options() const { return options_; }
  // The odometry (or, without odometry, the tracked pose) of the last scan.
  std::optional<Pose2> last_odometry() const { return last_odometry_; }

 private:
  struct ScanRecord {
    double timestamp_s = 0.0;
    std::size_t update = 0;  // ordinal of the last update at or before the scan
    Pose2 offset;            // pose relative to that update's pose
  };
  void create_particles(const Pose2& pose);
  void update(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
              const Pose2& motion, const Pose2& matched_motion);
  void resample(const std::vector<double>& weights);
  void insert(Particle& particle, const LaserScan& scan, const std::vector<float>& normals) const;
  Pose2 track(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
              const Pose2& predicted);
  // `points` without those landing in unobserved cells of `grid` at `pose`, when
  // match_observed_only is set (else `points` as they are).
  std::vector<Eigen::Vector2d> matchable(const std::vector<Eigen::Vector2d>& points,
                                         const OccupancyGrid& grid, const Pose2& pose) const;
  template <typename Body>
  void for_each_particle(Body&& body);

  RbpfOptions options_;
  ScanMatcher matcher_;
  ScanMatcher tracking_matcher_;
  MotionModel motion_model_;
  Proposal proposal_;
  ScanInserter inserter_;
  UpdatePolicy policy_;
  std::unique_ptr<tbb::task_arena> arena_;
  RbpfStart start_;
  std::vector<Particle> particles_;
  std::vector<ScanRecord> scans_;
  RbpfStatistics statistics_;
  std::optional<Pose2> last_odometry_;    // of the previous scan
  std::optional<Pose2> update_odometry_;  // at the last update
  // The tracked poses of the last two scans (best particle's map frame) and their times.
  ConstantVelocity tracked_;
};

}  // namespace laserslam
