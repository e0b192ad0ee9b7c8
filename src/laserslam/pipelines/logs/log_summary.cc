#include "laserslam/pipelines/logs/log_summary.h"

#include <algorithm>
#include <optional>

namespace laserslam {
namespace {

void add_scan(ScanGeometrySummary& summary, const LaserScan& scan) {
  if (summary.scans == 0) {
    summary.beams_min = summary.beams_max = scan.size();
    summary.angle_min_rad = scan.angle_min_rad;
    summary.angle_max_rad = scan.angle_max_rad();
    summary.angle_increment_rad = scan.angle_increment_rad;
    summary.range_max_m = scan.range_max_m;
  }
  ++summary.scans;
  summary.beams_min = std::min(summary.beams_min, scan.size());
  summary.beams_max = std::max(summary.beams_max, scan.size());
  summary.total_beams += scan.size();
  summary.no_return_beams += scan.size() - scan.hit_count();
}

struct PathLength {
  std::optional<Pose2> last;
  double length_m = 0.0;
  void add(const Pose2& pose) {
    if (last) length_m += (pose.translation() - last->translation()).norm();
    last = pose;
  }
};

}  // namespace

Metrics LogSummary::metrics() const {
  Metrics metrics;
  for (const auto& [kind, count] : messages) metrics.set(kind + "_messages", count);
  metrics.set("duration_s", duration_s());
  metrics.set("time_steps_backwards", time_steps_backwards);
  metrics.set("odometry_path_length_m", odometry_path_length_m);
  metrics.set("laser_path_length_m", laser_path_length_m);
  for (const auto& [sensor, scans] : scans_by_sensor) {
    const std::string prefix = "scan_" + sensor + "_";
    metrics.set(prefix + "count", scans.scans);
    metrics.set(prefix + "beams_max", scans.beams_max);
    metrics.set(prefix + "angle_min_rad", scans.angle_min_rad);
    metrics.set(prefix + "angle_max_rad", scans.angle_max_rad);
    metrics.set(prefix + "range_max_m", scans.range_max_m);
  }
  return metrics;
}

LogSummary summarize_log(MeasurementSource& source, const ProgressCallback& progress) {
  LogSummary summary;
  PathLength odometry;
  PathLength scan_odometry;
  PathLength laser;
  std::optional<double> previous_time;
  std::size_t count = 0;
  while (auto measurement = source.next()) {
    const double t = timestamp_of(*measurement);
    if (!previous_time) summary.first_timestamp_s = summary.last_timestamp_s = t;
    if (previous_time && t < *previous_time) ++summary.time_steps_backwards;
    summary.first_timestamp_s = std::min(summary.first_timestamp_s, t);
    summary.last_timestamp_s = std::max(summary.last_timestamp_s, t);
    previous_time = t;
    if (const auto* scan = std::get_if<LaserScan>(&*measurement)) {
      ++summary.messages["laser"];
      add_scan(summary.scans_by_sensor[scan->sensor], *scan);
      if (scan->odometry_pose) scan_odometry.add(*scan->odometry_pose);
      if (scan->laser_pose) laser.add(*scan->laser_pose);
    } else if (const auto* odom = std::get_if<Odometry>(&*measurement)) {
      ++summary.messages["odometry"];
      odometry.add(odom->pose);
    } else if (std::holds_alternative<ImuSample>(*measurement)) {
      ++summary.messages["imu"];
    } else if (std::holds_alternative<GpsFix>(*measurement)) {
      ++summary.messages["gps"];
    } else if (std::holds_alternative<TruePose>(*measurement)) {
      ++summary.messages["truth"];
    }
    if (progress && (++count % 256) == 0) progress({count, 0, source.fraction_consumed()});
  }
  summary.odometry_path_length_m = odometry.last ? odometry.length_m : scan_odometry.length_m;
  summary.laser_path_length_m = laser.length_m;
  return summary;
}

}  // namespace laserslam
