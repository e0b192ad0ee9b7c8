#include "laserslam/eval/marker_error.h"

#include <algorithm>

#include "laserslam/common/error.h"

namespace laserslam {

MarkerErrorReport evaluate_markers(const Trajectory& estimate,
                                   const std::vector<ReferenceMarker>& markers,
                                   const Pose2& start_pose, const std::string& markers_name) {
  std::vector<ReferenceMarker> ordered = markers;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; });
  MarkerErrorReport report;
  for (const auto& marker : ordered) {
    const std::optional<Pose2> pose = pose_at(estimate, marker.timestamp_s, 0.5);
    if (!pose) {
      throw InputError(markers_name, 0, marker.id,
                       "time " + std::to_string(marker.timestamp_s) +
                           " s lies outside the estimated trajectory");
    }
    MarkerErrorEntry entry;
    entry.id = marker.id;
    entry.timestamp_s = marker.timestamp_s;
    entry.surveyed_m = marker.position_m;
    entry.estimated_m = (start_pose * *pose).translation();
    entry.error_m = (entry.estimated_m - entry.surveyed_m).norm();
    report.cumulative_error_m += entry.error_m;
    entry.cumulative_error_m = report.cumulative_error_m;
    report.max_error_m = std::max(report.max_error_m, entry.error_m);
    report.markers.push_back(entry);
  }
  if (!report.markers.empty()) {
    report.mean_error_m = report.cumulative_error_m / static_cast<double>(report.markers.size());
    report.final_error_m = report.markers.back().error_m;
  }
  return report;
}

}  // namespace laserslam
