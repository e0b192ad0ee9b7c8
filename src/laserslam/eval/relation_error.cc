#include "laserslam/eval/relation_error.h"

#include <cmath>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"

namespace laserslam {
namespace {

std::string format_seconds(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6f", value);
  return text;
}

void set_statistics(Metrics& metrics, const std::string& prefix, const std::string& unit,
                    const ErrorStatistics& statistics, bool all) {
  metrics.set(prefix + "_mean_" + unit, statistics.mean);
  metrics.set(prefix + "_std_" + unit, statistics.standard_deviation);
  if (all) {
    metrics.set(prefix + "_median_" + unit, statistics.median);
    metrics.set(prefix + "_max_" + unit, statistics.max);
    metrics.set(prefix + "_rmse_" + unit, statistics.rmse);
  }
}

}  // namespace

void RelationErrorOptions::validate() const { validate_nested(lookup, "lookup"); }

RelationError relation_error(const Pose2& pose1, const Pose2& pose2, const Relation& relation,
                             RelationErrorFrame frame) {
  const Pose2 estimated = Pose2::between(pose1, pose2);
  const Pose2 error = frame == RelationErrorFrame::kReference
                          ? relation.motion.inverse() * estimated
                          : estimated * relation.motion.inverse();
  RelationError result;
  result.line = relation.line;
  result.timestamp1_s = relation.timestamp1_s;
  result.timestamp2_s = relation.timestamp2_s;
  result.translation_m = error.translation().norm();
  result.rotation_rad = std::abs(error.theta());
  return result;
}

RelationErrorReport evaluate_relations(const PoseIndex& trajectory, const RelationsFile& relations,
                                       const RelationErrorOptions& options,
                                       const std::string& trajectory_name) {
  options.validate();
  RelationErrorReport report;
  report.errors.reserve(relations.relations.size());
  for (const Relation& relation : relations.relations) {
    const PoseLookup first = trajectory.find(relation.timestamp1_s, options.lookup);
    const PoseLookup second = trajectory.find(relation.timestamp2_s, options.lookup);
    if (!first.pose || !second.pose) {
      if (options.skip_missing) {
        ++report.skipped;
        continue;
      }
      const bool first_missing = !first.pose;
      const double stamp = first_missing ? relation.timestamp1_s : relation.timestamp2_s;
      const double gap = first_missing ? first.nearest_gap_s : second.nearest_gap_s;
      std::string message =
          "timestamp " + format_seconds(stamp) + " has no pose in " + trajectory_name;
      if (std::isfinite(gap)) {
        message += " (nearest pose " + format_seconds(gap) + " s away, tolerance " +
                   format_seconds(options.lookup.timestamp_tolerance_s) + " s)";
      }
      throw InputError(relations.path, relation.line, first_missing ? "t1" : "t2", message);
    }
    report.interpolated_poses += (first.interpolated ? 1U : 0U) + (second.interpolated ? 1U : 0U);
    report.errors.push_back(
        relation_error(*first.pose, *second.pose, relation, options.error_frame));
  }
  if (report.errors.empty()) {
    throw InputError(relations.path, 0, "",
                     "none of its " + std::to_string(relations.relations.size()) +
                         " relations has both timestamps in " + trajectory_name);
  }
  std::vector<double> translation;
  std::vector<double> translation_squared;
  std::vector<double> rotation;
  std::vector<double> rotation_squared;
  for (const RelationError& error : report.errors) {
    const double degrees = rad_to_deg(error.rotation_rad);
    translation.push_back(error.translation_m);
    translation_squared.push_back(error.translation_m * error.translation_m);
    rotation.push_back(degrees);
    rotation_squared.push_back(degrees * degrees);
  }
  report.translation_m = compute_statistics(std::move(translation));
  report.translation_squared_m2 = compute_statistics(std::move(translation_squared));
  report.rotation_deg = compute_statistics(std::move(rotation));
  report.rotation_squared_deg2 = compute_statistics(std::move(rotation_squared));
  return report;
}

Metrics RelationErrorReport::metrics() const {
  Metrics metrics;
  metrics.set("relation_count", errors.size());
  metrics.set("relation_skipped", skipped);
  metrics.set("relation_interpolated_poses", interpolated_poses);
  set_statistics(metrics, "relation_translation_error", "m", translation_m, true);
  set_statistics(metrics, "relation_translation_error_squared", "m2", translation_squared_m2,
                 false);
  set_statistics(metrics, "relation_rotation_error", "deg", rotation_deg, true);
  set_statistics(metrics, "relation_rotation_error_squared", "deg2", rotation_squared_deg2, false);
  return metrics;
}

}  // namespace laserslam
