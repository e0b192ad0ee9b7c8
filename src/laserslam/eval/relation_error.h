#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/eval/error_statistics.h"
#include "laserslam/eval/pose_lookup.h"
#include "laserslam/eval/relations_file.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

// Which side of the relation the error motion is expressed on. Both give the same rotational
// error; the translational error differs by about |rotational error| · |relation length|.
enum class RelationErrorFrame {
  // Kümmerle et al. 2009, eq. 1: e = δ_ij ⊖ δ*_ij = δ*⁻¹ ⊕ δ, so |trans(e)| = |t - t*|, the
  // difference of the two relative translations. This is the published benchmark's figure.
  kReference,
  // Cartographer's compute_relations_metrics: e = δ ⊕ δ*⁻¹, |trans(e)| = |t - R(θ - θ*) t*|.
  kEstimate,
};

inline constexpr std::array<std::pair<RelationErrorFrame, std::string_view>, 2> enum_names(
    RelationErrorFrame /*unused*/) {
  return {
      {{RelationErrorFrame::kReference, "reference"}, {RelationErrorFrame::kEstimate, "estimate"}}};
}

struct RelationErrorOptions {
  PoseLookupOptions lookup;
  // Off: a relation whose timestamp has no pose in the trajectory is an error naming the
  // relations file's line. On: it is skipped and counted (relation_skipped).
  bool skip_missing = false;
  RelationErrorFrame error_frame = RelationErrorFrame::kReference;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("lookup", lookup);
    v("skip_missing", skip_missing);
    v("error_frame", error_frame);
  }
  void validate() const;
};

struct RelationError {
  std::size_t line = 0;  // in the relations file
  double timestamp1_s = 0.0;
  double timestamp2_s = 0.0;
  double translation_m = 0.0;
  double rotation_rad = 0.0;  // absolute, in [0, pi]
};

struct RelationErrorReport {
  std::vector<RelationError> errors;  // in the relations file's order
  std::size_t skipped = 0;            // relations with a timestamp not in the trajectory
  std::size_t interpolated_poses = 0;
  // Kümmerle et al. 2009, Table 1 columns: absolute and squared errors, mean ± std.
  ErrorStatistics translation_m;
  ErrorStatistics translation_squared_m2;
  ErrorStatistics rotation_deg;
  ErrorStatistics rotation_squared_deg2;

  // relation_count, relation_skipped, relation_translation_error_{mean,std,median,max}_m,
  // relation_translation_error_squared_{mean,std}_m2, relation_rotation_error_{...}_deg,
  // relation_rotation_error_squared_{mean,std}_deg2.
  Metrics metrics() const;
};

// The relation-based error of Kümmerle et al. 2009 ("On measuring the accuracy of SLAM
// algorithms", eq. 1 and Table 1): for each relation, the estimated relative motion
// δ_ij = x_i⁻¹ ⊕ x_j between the poses at t1 and t2 is compared with the reference δ*_ij.
// `trajectory_name` names the trajectory in errors. Throws InputError naming the relations file,
// line and field (t1 or t2) when a timestamp has no pose and skip_missing is off, and when no
// relation could be evaluated.
RelationErrorReport evaluate_relations(const PoseIndex& trajectory, const RelationsFile& relations,
                                       const RelationErrorOptions& options,
                                       const std::string& trajectory_name);

// The error of one relation given the two estimated poses.
RelationError relation_error(const Pose2& pose1, const Pose2& pose2, const Relation& relation,
                             RelationErrorFrame frame);

}  // namespace laserslam
