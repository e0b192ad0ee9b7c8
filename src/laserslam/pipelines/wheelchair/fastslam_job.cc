#include "laserslam/pipelines/wheelchair/fastslam_job.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/outputs/map_plot.h"
#include "laserslam/pipelines/wheelchair/landmark_truth.h"
#include "laserslam/pipelines/wheelchair/navigation_report.h"
#include "laserslam/report/report_html.h"

namespace laserslam {

FastSlamJobOptions::FastSlamJobOptions() {
  mapper.grid.resolution_m = 0.1;
  mapper.range_data.max_usable_range_m = 18.0;
}

void FastSlamJobOptions::validate() const {
  validate_nested(landmarks, "landmarks");
  validate_nested(fastslam, "fastslam");
  validate_nested(mapper, "mapper");
  validate_nested(map_export, "map_export");
  validate_nested(run_mcap, "run_mcap");
  require_positive(landmark_match_distance_m, "landmark_match_distance_m");
}

namespace {

std::vector<Landmark> estimates_as_landmarks(const std::vector<LandmarkEstimate>& estimates) {
  std::vector<Landmark> landmarks;
  for (const auto& e : estimates) {
    Landmark l;
    l.kind = e.kind;
    l.position_m = e.mean;
    l.covariance = e.covariance;
    landmarks.push_back(l);
  }
  return landmarks;
}

Trajectory transformed(const Trajectory& trajectory, const Pose2& transform) {
  Trajectory out = trajectory;
  for (auto& pose : out) pose.pose = transform * pose.pose;
  return out;
}

// The filter's pass over the log: per scan the odometry change and the scan's landmarks.
struct FilterPass {
  std::optional<FastSlam> slam;
  std::vector<LaserScan> scans;
  Trajectory odometry;
  Trajectory truth;
  std::size_t observations = 0;
  std::size_t corners = 0;
  std::size_t poles = 0;
  bool any_scan = false;
};

class LogFilter {
 public:
  LogFilter(const FastSlamJobOptions& options, const ProgressCallback& progress)
      : options_(options), extractor_(options.landmarks), progress_(progress) {}

  FilterPass run(MeasurementSource& source) {
    while (auto measurement = source.next()) {
      if (const auto* truth = std::get_if<TruePose>(&*measurement)) {
        pass_.truth.push_back({truth->timestamp_s, truth->pose});
      } else if (const auto* odometry = std::get_if<Odometry>(&*measurement)) {
        latest_odometry_ = *odometry;
      } else if (const auto* scan = std::get_if<LaserScan>(&*measurement)) {
        add_scan(*scan);
        if (progress_ && pass_.scans.size() % 16 == 0 && added_) {
          progress_({pass_.scans.size(), 0, source.fraction_consumed()});
        }
      }
    }
    return std::move(pass_);
  }

 private:
  void add_scan(const LaserScan& scan) {
    pass_.any_scan = true;
    added_ = false;
    std::optional<Pose2> odometry = scan.odometry_pose;
    if (!odometry && latest_odometry_) odometry = latest_odometry_->pose;
    if (!odometry) return;  // no odometry yet: nothing to predict with
    if (!pass_.slam) {
      // The map frame is the odometry frame at the first scan; re-anchored at the end.
      pass_.slam.emplace(options_.fastslam, *odometry, scan.timestamp_s);
      previous_odometry_ = *odometry;
    }
    const auto extraction = extractor_.extract(scan);
    pass_.observations += extraction.landmarks.size();
    pass_.corners += extraction.counts.corners;
    pass_.poles += extraction.counts.poles;
    if (!pass_.odometry.empty()) {
      pass_.slam->step(scan.timestamp_s, Pose2::between(previous_odometry_, *odometry),
                       to_base_frame(extraction.landmarks, scan.laser_offset),
                       SensorView::of(scan));
    }
    pass_.odometry.push_back({scan.timestamp_s, *odometry});
    previous_odometry_ = *odometry;
    pass_.scans.push_back(scan);
    added_ = true;
  }

  const FastSlamJobOptions& options_;
  const LandmarkExtractor extractor_;
  const ProgressCallback& progress_;
  std::optional<Odometry> latest_odometry_;
  Pose2 previous_odometry_;
  bool added_ = false;
  FilterPass pass_;
};

// With ground truth, everything moves into its frame by the first pose alone (the same as
// starting the filter at the true pose: the filter does not depend on where its frame is).
void anchor_to_truth(FastSlamJobResult& result) {
  Pose2 anchor;
  if (!result.truth.empty()) {
    if (const auto first = pose_at(result.truth, result.odometry.front().timestamp_s, 0.05)) {
      anchor = *first * result.odometry.front().pose.inverse();
    }
  }
  result.estimate = transformed(result.estimate, anchor);
  result.odometry = transformed(result.odometry, anchor);
  for (auto& landmark : result.landmarks) {
    landmark.mean = anchor * landmark.mean;
    landmark.covariance = anchor.rotation() * landmark.covariance * anchor.rotation().transpose();
  }
}

OccupancyGrid map_at(const std::vector<LaserScan>& scans, const Trajectory& poses,
                     const KnownPoseMapperOptions& options) {
  KnownPoseMapper mapper(options);
  for (std::size_t i = 0; i < scans.size() && i < poses.size(); ++i) {
    mapper.insert(scans[i], poses[i].pose * scans[i].laser_offset);
  }
  return mapper.grid();
}

void set_filter_metrics(Metrics& m, const FilterPass& pass, const FastSlamJobResult& result,
                        const FastSlamJobOptions& options, double wall_s) {
  m.set("scans", pass.scans.size());
  m.set("observations", pass.observations);
  m.set("corners_observed", pass.corners);
  m.set("poles_observed", pass.poles);
  std::size_t corners_mapped = 0;
  for (const auto& l : result.landmarks) corners_mapped += l.kind == LandmarkKind::kCorner ? 1 : 0;
  m.set("landmarks_mapped", result.landmarks.size());
  m.set("corners_mapped", corners_mapped);
  m.set("poles_mapped", result.landmarks.size() - corners_mapped);
  m.set("particles", options.fastslam.particles);
  m.set("association", options.fastslam.association == FastSlamAssociation::kLocation
                           ? "location"
                           : "maximum_likelihood");
  m.set("fastslam2", options.fastslam.fastslam2);
  m.set("resamplings", pass.slam->resamplings());
  m.set("wall_time_s", wall_s);
  m.set("time_per_scan_ms",
        1000.0 * wall_s / static_cast<double>(std::max<std::size_t>(1, pass.scans.size())));
  m.set("path_length_m", path_length_m(result.estimate));
}

void set_truth_metrics(Metrics& m, const FastSlamJobResult& result) {
  const TrajectoryErrors slam_errors = evaluate_trajectory(result.estimate, result.truth);
  const TrajectoryErrors odometry_errors = evaluate_trajectory(result.odometry, result.truth);
  m.set("trajectory_rmse_m", slam_errors.rmse_m);
  m.set("trajectory_max_error_m", slam_errors.max_m);
  m.set("trajectory_final_error_m", slam_errors.final_m);
  m.set("heading_rmse_deg", slam_errors.heading_rmse_deg);
  m.set("odometry_rmse_m", odometry_errors.rmse_m);
  m.set("odometry_max_error_m", odometry_errors.max_m);
  m.set("odometry_final_error_m", odometry_errors.final_m);
  m.set("odometry_heading_rmse_deg", odometry_errors.heading_rmse_deg);
  if (slam_errors.rmse_m > 0.0) {
    m.set("odometry_over_slam_rmse_ratio", odometry_errors.rmse_m / slam_errors.rmse_m);
  }
}

void set_landmark_metrics(Metrics& m, const FastSlamJobResult& result,
                          const std::vector<Landmark>& truth, double match_distance_m) {
  const LandmarkMapErrors errors =
      evaluate_landmark_map(estimates_as_landmarks(result.landmarks), truth, match_distance_m);
  m.set("landmark_rmse_m", errors.rmse_m);
  m.set("landmark_max_error_m", errors.max_error_m);
  m.set("landmarks_matched", errors.matched);
  m.set("landmarks_spurious", errors.spurious);
  m.set("landmarks_duplicate", errors.duplicates);
}

}  // namespace

FastSlamJobResult run_fastslam_job(MeasurementSource& source, const FastSlamJobOptions& options,
                                   const std::vector<Landmark>* landmark_truth,
                                   const ProgressCallback& progress) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  FilterPass pass = LogFilter(options, progress).run(source);
  if (!pass.any_scan) throw InputError(source.name(), 0, "", "log holds no laser scans");
  if (!pass.slam)
    throw InputError(source.name(), 0, "", "log holds no odometry (FastSLAM needs it)");
  FastSlamJobResult result;
  result.truth = std::move(pass.truth);
  result.odometry = pass.odometry;
  result.estimate = pass.slam->best_trajectory();
  result.landmarks = pass.slam->best_landmarks();
  anchor_to_truth(result);
  result.map = map_at(pass.scans, result.estimate, options.mapper);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  set_filter_metrics(result.metrics, pass, result, options, wall_s);
  if (!result.truth.empty()) set_truth_metrics(result.metrics, result);
  if (landmark_truth != nullptr) {
    set_landmark_metrics(result.metrics, result, *landmark_truth,
                         options.landmark_match_distance_m);
  }
  return result;
}

void write_fastslam_outputs(const std::filesystem::path& directory, const FastSlamJobResult& result,
                            const FastSlamJobOptions& options,
                            const std::vector<Landmark>* landmark_truth) {
  write_tum(directory / "trajectory.tum", result.estimate);
  write_tum(directory / "odometry.tum", result.odometry);
  nlohmann::ordered_json json;
  json["frame"] = "map";
  json["landmarks"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < result.landmarks.size(); ++i) {
    const auto& l = result.landmarks[i];
    json["landmarks"].push_back(
        {{"id", i},
         {"kind", std::string(kind_name(l.kind))},
         {"x_m", l.mean.x()},
         {"y_m", l.mean.y()},
         {"covariance_m2", {l.covariance(0, 0), l.covariance(0, 1), l.covariance(1, 1)}},
         {"hits", l.hits}});
  }
  write_file_atomically(directory / "landmarks.json", json.dump(2) + "\n");

  // The plot spans the map, the paths and the landmarks.
  Eigen::Vector2d low(1e300, 1e300);
  Eigen::Vector2d high(-1e300, -1e300);
  const auto extend = [&](const Eigen::Vector2d& p) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  };
  if (const auto bounds = result.map.known_bounds()) {
    extend(result.map.cell_center(bounds->first));
    extend(result.map.cell_center(bounds->second));
  }
  for (const auto& p : result.estimate) extend(p.pose.translation());
  for (const auto& l : result.landmarks) extend(l.mean);
  const Eigen::Vector2d margin(2.0, 2.0);
  MapPlot plot(low - margin, high + margin, result.map.resolution_m());
  plot.draw_grid(result.map);
  plot.draw_trajectory(result.odometry, {150, 150, 150}, 1);
  if (!result.truth.empty()) plot.draw_trajectory(result.truth, {40, 160, 40}, 1);
  plot.draw_trajectory(result.estimate, {220, 30, 30}, 1);
  if (landmark_truth != nullptr) {
    for (const auto& t : *landmark_truth) plot.draw_ring(t.position_m, 4.0, {40, 160, 40});
  }
  for (const auto& l : result.landmarks) {
    plot.draw_disc(l.mean, 2.5,
                   l.kind == LandmarkKind::kCorner ? Rgb{30, 60, 220} : Rgb{230, 140, 0});
  }
  plot.write(directory / "map.png");
  // The occupancy grid alone, map_server style (grid.pgm + grid.yaml), for other tools.
  write_map(directory, result.map, {{&result.estimate, {220, 30, 30}, 1}}, options.map_export,
            "grid");
  write_report_html(directory, fastslam_run_report(result, options, landmark_truth));
  result.metrics.write(directory);
}

}  // namespace laserslam
