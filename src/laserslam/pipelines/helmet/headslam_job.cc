#include "laserslam/pipelines/helmet/headslam_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/seconds_text.h"
#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/pipelines/outputs/live_frames.h"

namespace laserslam {
namespace {

constexpr std::uint64_t kNoiseStream = 7;
// A TRUEPOS belongs to a scan when their stamps agree this closely.
constexpr double kTruthMatchS = 1e-3;

Pose2 interpolate(const StampedPose2& a, const StampedPose2& b, double t) {
  const double span = b.timestamp_s - a.timestamp_s;
  const double f = span > 0.0 ? std::clamp((t - a.timestamp_s) / span, 0.0, 1.0) : 1.0;
  const Eigen::Vector2d p =
      a.pose.translation() + f * (b.pose.translation() - a.pose.translation());
  return {p.x(), p.y(), a.pose.theta() + f * normalize_angle(b.pose.theta() - a.pose.theta())};
}

}  // namespace

void IdealOdometryNoiseOptions::validate() const {
  require_in_range(x_cm, 0.0, 100.0, "x_cm");
  require_in_range(y_cm, 0.0, 100.0, "y_cm");
  require_in_range(theta_deg, 0.0, 45.0, "theta_deg");
}

void HeadSlamOptions::validate() const {
  validate_nested(step, "step");
  validate_nested(ideal_noise, "ideal_noise");
  validate_nested(projection, "projection");
  require_in_range(max_imu_gap_s, 1e-4, 10.0, "max_imu_gap_s");
  require(std::isfinite(start_x_m), "start_x_m", "must be finite");
  require(std::isfinite(start_y_m), "start_y_m", "must be finite");
  require(std::isfinite(start_theta_rad), "start_theta_rad", "must be finite");
  RbpfOptions filter = slam;
  filter.motion_source = MotionSource::kOdometry;
  validate_nested(filter, "slam");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
}

HeadSlam::HeadSlam(const HeadSlamOptions& options)
    : options_((options.validate(), options)),
      projector_(options.projection),
      step_odometry_(options.step),
      noise_rng_(make_rng(options.ideal_noise.seed, kNoiseStream)) {
  options_.slam.motion_source = MotionSource::kOdometry;
}

HeadSlam::~HeadSlam() = default;

void HeadSlam::add_imu(const ImuSample& sample, const SourcePosition& where) {
  if (!sample.orientation) {
    throw InputError(where.file, where.line, "IMU",
                     "sample at t = " + seconds_text(sample.timestamp_s) +
                         " has no orientation (attitude projection needs the IMU's fused "
                         "orientation)");
  }
  if (!imu_.add(sample)) {
    throw InputError(
        where.file, where.line, "IMU",
        "IMU stream out of time order: sample at t = " + seconds_text(sample.timestamp_s) +
            " is not after the previous one at t = " + seconds_text(imu_.last_time_s()) +
            " (line " + std::to_string(last_imu_where_.line) + ")");
  }
  last_imu_where_ = where;
  const Odometry odometry = step_odometry_.update(sample);
  step_poses_.push_back({sample.timestamp_s, odometry.pose});
  if (step_odometry_.last_step()) result_.steps.push_back(*step_odometry_.last_step());
  process_ready();
}

void HeadSlam::add_truth(const TruePose& truth) { latest_truth_ = truth; }

void HeadSlam::add_scan(const LaserScan& scan, const SourcePosition& where) {
  if (options_.laser_sensor.empty()) options_.laser_sensor = scan.sensor;
  if (scan.sensor != options_.laser_sensor) {
    ++other_laser_scans_;
    return;
  }
  if (scan.timestamp_s < last_scan_time_s_) {
    throw InputError(where.file, where.line, scan.sensor,
                     "laser log out of time order: scan at t = " + seconds_text(scan.timestamp_s) +
                         " is before the previous scan at t = " + seconds_text(last_scan_time_s_));
  }
  last_scan_time_s_ = scan.timestamp_s;
  PendingScan pending{scan, where, std::nullopt};
  if (latest_truth_ && std::abs(latest_truth_->timestamp_s - scan.timestamp_s) <= kTruthMatchS) {
    pending.truth = latest_truth_;
  }
  pending_.push_back(std::move(pending));
  process_ready();
}

std::optional<Eigen::Quaterniond> HeadSlam::orientation_at(double t) const {
  const auto& samples = imu_.samples();
  if (samples.empty()) return std::nullopt;
  const double gap = options_.max_imu_gap_s;
  if (t <= samples.front().timestamp_s) {
    if (samples.front().timestamp_s - t > gap) return std::nullopt;
    return samples.front().orientation;
  }
  if (t >= samples.back().timestamp_s) {
    if (t - samples.back().timestamp_s > gap) return std::nullopt;
    return samples.back().orientation;
  }
  const auto after = std::lower_bound(
      samples.begin(), samples.end(), t,
      [](const ImuSample& sample, double time) { return sample.timestamp_s < time; });
  const auto before = after - 1;
  if (after->timestamp_s - before->timestamp_s > gap) return std::nullopt;
  const double f = (t - before->timestamp_s) / (after->timestamp_s - before->timestamp_s);
  return before->orientation->slerp(f, *after->orientation);
}

void HeadSlam::fail_no_imu(const PendingScan& pending) const {
  const double t = pending.scan.timestamp_s;
  std::string message = "no IMU orientation for the scan at t = " + seconds_text(t);
  const auto& samples = imu_.samples();
  if (samples.empty()) {
    message += " (the IMU stream holds no samples)";
  } else if (t < samples.front().timestamp_s || t > samples.back().timestamp_s) {
    message += " (the IMU stream covers " + seconds_text(samples.front().timestamp_s) + " .. " +
               seconds_text(samples.back().timestamp_s) + ")";
  } else {
    message += " (the IMU samples around it lie more than max_imu_gap_s = " +
               seconds_text(options_.max_imu_gap_s) + " apart)";
  }
  throw InputError(pending.where.file, pending.where.line, pending.scan.sensor, message);
}

void HeadSlam::process_ready() {
  while (!pending_.empty() && !imu_.empty() &&
         imu_.last_time_s() >= pending_.front().scan.timestamp_s) {
    process(pending_.front());
    pending_.pop_front();
  }
}

Pose2 HeadSlam::step_odometry_at(double t) {
  // Step odometry at the scan time, between the IMU samples around it.
  while (step_poses_.size() > 2 && step_poses_[1].timestamp_s <= t) step_poses_.pop_front();
  return step_poses_.size() == 1 || t <= step_poses_.front().timestamp_s
             ? step_poses_.front().pose
             : interpolate(step_poses_[0], step_poses_[1], t);
}

Pose2 HeadSlam::ideal_odometry_at(const PendingScan& pending) {
  if (!pending.truth) {
    throw InputError(pending.where.file, pending.where.line, pending.scan.sensor,
                     "ideal odometry needs a TRUEPOS line before every scan; none at t = " +
                         seconds_text(pending.scan.timestamp_s));
  }
  const Pose2 truth = pending.truth->pose;
  if (!previous_truth_) {
    noisy_odometry_ = truth;
  } else {
    // ⟨x, y, θ⟩ noise on the scan-to-scan increment, in its start frame.
    const Pose2 increment = Pose2::between(*previous_truth_, truth);
    const IdealOdometryNoiseOptions& noise = options_.ideal_noise;
    const double dx = noise.x_cm > 0.0 ? 0.01 * noise.x_cm * standard_normal(noise_rng_) : 0.0;
    const double dy = noise.y_cm > 0.0 ? 0.01 * noise.y_cm * standard_normal(noise_rng_) : 0.0;
    const double dtheta =
        noise.theta_deg > 0.0 ? deg_to_rad(noise.theta_deg) * standard_normal(noise_rng_) : 0.0;
    noisy_odometry_ =
        noisy_odometry_ * Pose2(increment.x() + dx, increment.y() + dy, increment.theta() + dtheta);
  }
  previous_truth_ = truth;
  return noisy_odometry_;
}

void HeadSlam::start_filter(const PendingScan& pending, const Pose2& odometry) {
  start_pose_ = options_.start_at_truth && pending.truth
                    ? pending.truth->pose
                    : Pose2(options_.start_x_m, options_.start_y_m, options_.start_theta_rad);
  first_odometry_ = odometry;
  RbpfStart start;
  start.pose = start_pose_;
  start.odometry = odometry;
  filter_ = std::make_unique<Rbpf>(options_.slam, std::move(start));
}

void HeadSlam::process(PendingScan& pending) {
  const LaserScan& scan = pending.scan;
  const double t = scan.timestamp_s;
  const std::optional<Eigen::Quaterniond> orientation = orientation_at(t);
  if (!orientation) {
    if (!options_.skip_scans_without_imu) fail_no_imu(pending);
    ++scans_without_imu_;
    return;
  }
  const Pose2 odometry = options_.odometry == HeadOdometrySource::kStep
                             ? step_odometry_at(t)
                             : ideal_odometry_at(pending);
  if (!filter_) start_filter(pending, odometry);
  beams_in_ += scan.size();
  if (options_.project_attitude) {
    const ProjectedScan projected =
        projector_.project(scan, Attitude::from_quaternion(*orientation));
    result_.projection.kept += projected.counts.kept;
    result_.projection.floor += projected.counts.floor;
    result_.projection.ceiling += projected.counts.ceiling;
    filter_->add_scan(projected.scan, odometry);
  } else {
    result_.projection.kept += scan.size();
    filter_->add_scan(scan, odometry);
  }
  if (live_ != nullptr) live_publisher_.publish(*live_, *filter_, t, options_.map_export);
  result_.odometry.push_back({t, *start_pose_ * Pose2::between(*first_odometry_, odometry)});
  if (pending.truth) result_.truth.push_back({t, pending.truth->pose});
  ++scans_done_;
}

HeadSlamResult HeadSlam::finish(const std::string& source_name) {
  for (PendingScan& pending : pending_) process(pending);
  pending_.clear();
  if (!filter_) {
    throw InputError(source_name, 0, "",
                     scans_without_imu_ > 0 ? "no laser scan has an IMU orientation"
                                            : "log holds no laser scans");
  }
  HeadSlamResult result = std::move(result_);
  result.trajectory = filter_->trajectory();
  result.grid = filter_->best().grid;
  result.statistics = filter_->statistics();
  if (result.truth.size() != result.trajectory.size()) result.truth.clear();

  Metrics& m = result.metrics;
  const RbpfStatistics& statistics = result.statistics;
  m.set("scans", statistics.scans);
  m.set("updates", statistics.updates);
  m.set("resamplings", statistics.resamplings);
  m.set("particles", options_.slam.particles);
  m.set("fallback_proposals", statistics.fallback_proposals);
  m.set("degenerate_matches", statistics.degenerate_matches);
  m.set("scans_without_imu", scans_without_imu_);
  m.set("other_laser_scans", other_laser_scans_);
  m.set("laser_sensor", options_.laser_sensor);
  m.set("imu_samples", imu_.samples().size());
  m.set("beams", beams_in_);
  m.set("beams_kept", result.projection.kept);
  m.set("floor_beams", result.projection.floor);
  m.set("ceiling_beams", result.projection.ceiling);
  m.set("odometry_source", options_.odometry == HeadOdometrySource::kStep ? "step" : "ideal");
  m.set("steps", result.steps.size());
  m.set("step_odometry_distance_m", step_odometry_.distance_m());
  m.set("odometry_length_m", path_length_m(result.odometry));
  m.set("trajectory_length_m", path_length_m(result.trajectory));
  double neff_min = 1e300;
  for (const NeffSample& sample : statistics.neff) neff_min = std::min(neff_min, sample.neff);
  m.set("neff_min", neff_min);
  m.set("neff_final", statistics.neff.back().neff);
  if (!result.truth.empty()) {
    const double true_length = path_length_m(result.truth);
    m.set("true_path_length_m", true_length);
    if (!result.steps.empty()) m.set("weinberg_k_fit", fit_weinberg_k(result.steps, true_length));
    double max_error = 0.0;
    double sum_error = 0.0;
    for (std::size_t i = 0; i < result.truth.size(); ++i) {
      const double e =
          (result.trajectory[i].pose.translation() - result.truth[i].pose.translation()).norm();
      max_error = std::max(max_error, e);
      sum_error += e;
    }
    m.set("max_position_error_m", max_error);
    m.set("mean_position_error_m", sum_error / static_cast<double>(result.truth.size()));
    m.set("final_position_error_m",
          (result.trajectory.back().pose.translation() - result.truth.back().pose.translation())
              .norm());
  }
  return result;
}

HeadSlamResult run_headslam(const std::vector<MeasurementSource*>& sources,
                            const HeadSlamOptions& options, const ProgressCallback& progress,
                            LiveFeed* live) {
  const auto start = std::chrono::steady_clock::now();
  HeadSlam slam(options);
  slam.set_live_feed(live);
  struct Head {
    std::optional<Measurement> measurement;
    SourcePosition where;
  };
  const auto read = [](MeasurementSource& source) {
    Head head;
    head.measurement = source.next();
    head.where.file = source.name();
    if (const auto* carmen = dynamic_cast<const CarmenReader*>(&source)) {
      head.where.line = carmen->line_number();
    }
    return head;
  };
  std::vector<Head> heads;
  for (MeasurementSource* source : sources) heads.push_back(read(*source));
  std::size_t reported = 0;
  while (true) {
    // The earliest head next (ties: the source listed first, i.e. the laser before the IMU).
    std::size_t next = heads.size();
    for (std::size_t i = 0; i < heads.size(); ++i) {
      if (heads[i].measurement &&
          (next == heads.size() ||
           timestamp_of(*heads[i].measurement) < timestamp_of(*heads[next].measurement))) {
        next = i;
      }
    }
    if (next == heads.size()) break;
    const Head head = std::move(heads[next]);
    heads[next] = read(*sources[next]);
    if (const auto* imu = std::get_if<ImuSample>(&*head.measurement)) {
      slam.add_imu(*imu, head.where);
    } else if (const auto* truth = std::get_if<TruePose>(&*head.measurement)) {
      slam.add_truth(*truth);
    } else if (const auto* scan = std::get_if<LaserScan>(&*head.measurement)) {
      slam.add_scan(*scan, head.where);
    }
    if (progress && slam.scans_done() >= reported + 16) {
      reported = slam.scans_done();
      progress({reported, 0, sources.front()->fraction_consumed()});
    }
  }
  HeadSlamResult result = slam.finish(sources.front()->name());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.metrics.set("wall_time_s", wall_s);
  result.metrics.set("time_per_scan_ms",
                     1000.0 * wall_s / static_cast<double>(result.statistics.scans));
  return result;
}

MarkerErrorReport evaluate_headslam_markers(HeadSlamResult& result,
                                            const std::vector<ReferenceMarker>& markers,
                                            const std::string& markers_name) {
  // The filter started at the surveyed start pose: the estimate is in the markers' frame.
  MarkerErrorReport report = evaluate_markers(result.trajectory, markers, Pose2(), markers_name);
  Metrics& m = result.metrics;
  m.set("markers", report.markers.size());
  m.set("max_marker_error_m", report.max_error_m);
  m.set("mean_marker_error_m", report.mean_error_m);
  m.set("final_marker_error_m", report.final_error_m);
  m.set("cumulative_marker_error_m", report.cumulative_error_m);
  return report;
}

}  // namespace laserslam
