#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "laserslam/eval/absolute_trajectory_error.h"
#include "laserslam/eval/relation_error.h"
#include "laserslam/eval/trajectory_file.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

// Options of `laserslam eval` (configs/eval.yaml lists them with their defaults).
struct EvalJobOptions {
  TrajectoryFileOptions trajectory;  // the estimate
  TrajectoryFileOptions reference;   // the reference trajectory of the ATE
  RelationErrorOptions relations;
  AbsoluteTrajectoryErrorOptions ate;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("trajectory", trajectory);
    v("reference", reference);
    v("relations", relations);
    v("ate", ate);
  }
  void validate() const;
};

struct EvalJobInputs {
  std::filesystem::path trajectory;
  std::filesystem::path relations;  // empty: no relation-based error
  std::filesystem::path reference;  // empty: no absolute trajectory error
};

struct EvalJobResult {
  TrajectoryFile estimate;
  std::optional<RelationErrorReport> relations;
  std::optional<AbsoluteTrajectoryErrorReport> ate;
  Metrics metrics;  // both reports' figures plus trajectory_poses
};

// Reads the estimate and scores it against the relations and/or the reference trajectory.
// Throws InputError for bad or unmatched input, ConfigError when neither is given.
EvalJobResult run_eval_job(const EvalJobInputs& inputs, const EvalJobOptions& options);

// metrics.json, relation_errors.txt (one line per relation: file line, t1, t2, errors),
// ate_errors.txt and aligned_trajectory.tum (the estimate aligned onto the reference).
void write_eval_outputs(const std::filesystem::path& directory, const EvalJobResult& result);

}  // namespace laserslam
