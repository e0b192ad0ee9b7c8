#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/common/random.h"
#include "laserslam/eval/marker_error.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/perception/attitude_projection.h"
#include "laserslam/perception/step_odometry.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/sensors/imu_track.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/rbpf.h"

namespace laserslam {

// Where the helmet's motion prior comes from.
enum class HeadOdometrySource {
  kStep,   // step detection on the IMU (fixed speed or step length), heading = IMU yaw
  kIdeal,  // the log's TRUEPOS truth (simulated runs), optionally with Gaussian noise added
};
inline std::array<std::pair<HeadOdometrySource, std::string_view>, 2> enum_names(
    HeadOdometrySource) {
  return {{{HeadOdometrySource::kStep, "step"}, {HeadOdometrySource::kIdeal, "ideal"}}};
}

// The helmet paper's noise experiment: ideal odometry with Gaussian noise ⟨x, y, θ⟩ added to
// every scan-to-scan increment, in the frame of the increment's start (standard deviations in
// cm, cm and degrees per scan).
struct IdealOdometryNoiseOptions {
  double x_cm = 0.0;
  double y_cm = 0.0;
  double theta_deg = 0.0;
  std::uint64_t seed = 1;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("x_cm", x_cm);
    v("y_cm", y_cm);
    v("theta_deg", theta_deg);
    v("seed", seed);
  }
  void validate() const;
  bool enabled() const { return x_cm > 0.0 || y_cm > 0.0 || theta_deg > 0.0; }
};

struct HeadSlamOptions {
  HeadOdometrySource odometry = HeadOdometrySource::kStep;
  StepOdometryOptions step;
  IdealOdometryNoiseOptions ideal_noise;
  AttitudeProjectionOptions projection;
  // false: the scans go to the filter as the laser took them (a level laser; no floor/ceiling
  // removal) -- the ablation that shows what the projection is worth under head motion.
  bool project_attitude = true;
  // The orientation at a scan's time is interpolated between the IMU samples around it; when
  // they lie further apart than this (or there is none on one side), the scan has no IMU.
  double max_imu_gap_s = 0.1;
  // Scans without IMU: an error (default), or dropped and counted.
  bool skip_scans_without_imu = false;
  // The filter starts at the first TRUEPOS when the log has one (the surveyed start), else at
  // this pose (the markers' frame).
  bool start_at_truth = true;
  double start_x_m = 0.0;
  double start_y_m = 0.0;
  double start_theta_rad = 0.0;
  // The laser the map is built from; empty: the first one seen.
  std::string laser_sensor;
  // The particle filter. Its motion source is the helmet odometry above (slam.motion_source is
  // ignored).
  RbpfOptions slam;
  MapExportOptions map_export;
  RunRecordingOptions run_mcap;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("odometry", odometry);
    v("step", step);
    v("ideal_noise", ideal_noise);
    v("projection", projection);
    v("project_attitude", project_attitude);
    v("max_imu_gap_s", max_imu_gap_s);
    v("skip_scans_without_imu", skip_scans_without_imu);
    v("start_at_truth", start_at_truth);
    v("start_x_m", start_x_m);
    v("start_y_m", start_y_m);
    v("start_theta_rad", start_theta_rad);
    v("laser_sensor", laser_sensor);
    v("slam", slam);
    v("map_export", map_export);
    v("run_mcap", run_mcap);
  }
  void validate() const;
};

// Where a measurement came from, for error messages ("imu.log:120").
struct SourcePosition {
  std::string file;
  std::size_t line = 0;
};

struct HeadSlamResult {
  Trajectory trajectory;  // best particle, one pose per scan used
  Trajectory odometry;    // the motion prior dead-reckoned from the start pose (map frame)
  Trajectory truth;       // TRUEPOS at each scan used (empty when the log has none)
  OccupancyGrid grid;
  RbpfStatistics statistics;
  ProjectionCounts projection;  // beams kept / dropped as floor / ceiling, over all scans
  std::vector<Step> steps;      // detected by the step odometry
  Metrics metrics;              // scans, updates, beams, steps, distances, wall time, ...
};

// Helmet SLAM (the helmet paper's pipeline): IMU orientation at each scan time → attitude
// projection with floor/ceiling removal → step odometry (or ideal odometry) → RBPF. Feed the
// measurements in time order per stream (IMU and laser may come from different files, merged by
// time); a scan is processed once the IMU stream has passed its time.
class HeadSlam {
 public:
  explicit HeadSlam(const HeadSlamOptions& options);
  ~HeadSlam();
  HeadSlam(const HeadSlam&) = delete;
  HeadSlam& operator=(const HeadSlam&) = delete;

  // Throws InputError naming `where` when the sample is not later than the previous one or has
  // no orientation.
  void add_imu(const ImuSample& sample, const SourcePosition& where);
  void add_truth(const TruePose& truth);
  // Throws InputError naming `where` when the scan goes back in time or has no IMU.
  void add_scan(const LaserScan& scan, const SourcePosition& where);
  // Processes the scans still waiting and returns the result. Throws InputError when no scan
  // could be used.
  HeadSlamResult finish(const std::string& source_name);

  std::size_t scans_done() const { return scans_done_; }
  // A live page's feed (--serve), or nullptr; it gets the filter's state after every scan.
  void set_live_feed(LiveFeed* feed) { live_ = feed; }
  // The filter, once the first scan started it (live runs write snapshots of its map).
  const Rbpf* filter() const { return filter_.get(); }
  double imu_end_s() const { return imu_.empty() ? -1e300 : imu_.last_time_s(); }

 private:
  struct PendingScan {
    LaserScan scan;
    SourcePosition where;
    std::optional<TruePose> truth;
  };
  void process(PendingScan& pending);
  // The motion prior at the scan: step odometry interpolated to its time, or the truth with
  // the ideal-odometry noise added to its increment.
  Pose2 step_odometry_at(double t);
  Pose2 ideal_odometry_at(const PendingScan& pending);
  void start_filter(const PendingScan& pending, const Pose2& odometry);
  void process_ready();
  std::optional<Eigen::Quaterniond> orientation_at(double timestamp_s) const;
  [[noreturn]] void fail_no_imu(const PendingScan& pending) const;

  HeadSlamOptions options_;
  AttitudeProjector projector_;
  StepOdometry step_odometry_;
  ImuTrack imu_;
  SourcePosition last_imu_where_;
  std::deque<StampedPose2> step_poses_;  // step odometry at the IMU samples not yet passed
  std::optional<TruePose> latest_truth_;
  std::deque<PendingScan> pending_;
  std::unique_ptr<Rbpf> filter_;
  std::optional<Pose2> start_pose_;
  std::optional<Pose2> first_odometry_;
  std::optional<Pose2> previous_truth_;
  Pose2 noisy_odometry_;
  Rng noise_rng_;
  double last_scan_time_s_ = -1e300;
  std::size_t scans_done_ = 0;
  std::size_t scans_without_imu_ = 0;
  std::size_t other_laser_scans_ = 0;
  std::size_t beams_in_ = 0;
  HeadSlamResult result_;
  LiveFeed* live_ = nullptr;
  RbpfLivePublisher live_publisher_;
};

// Runs HeadSlam over the given sources (laser log and IMU log, or one stream holding both, such
// as the simulator), merged by time stamp. Progress counts scans. `live`: a live page's feed
// (--serve), or nullptr.
HeadSlamResult run_headslam(const std::vector<MeasurementSource*>& sources,
                            const HeadSlamOptions& options, const ProgressCallback& progress = {},
                            LiveFeed* live = nullptr);

// Errors at the markers (their times must lie inside the run); adds max/mean/final/cumulative
// marker error keys to result.metrics.
MarkerErrorReport evaluate_headslam_markers(HeadSlamResult& result,
                                            const std::vector<ReferenceMarker>& markers,
                                            const std::string& markers_name);

}  // namespace laserslam
