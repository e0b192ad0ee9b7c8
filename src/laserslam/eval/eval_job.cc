#include "laserslam/eval/eval_job.h"

#include <array>
#include <cstdio>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/tum_file.h"

namespace laserslam {

void EvalJobOptions::validate() const {
  validate_nested(trajectory, "trajectory");
  validate_nested(reference, "reference");
  validate_nested(relations, "relations");
  validate_nested(ate, "ate");
}

EvalJobResult run_eval_job(const EvalJobInputs& inputs, const EvalJobOptions& options) {
  options.validate();
  if (inputs.relations.empty() && inputs.reference.empty()) {
    throw ConfigError("--relations/--reference", "give a relations file, a reference, or both");
  }
  EvalJobResult result;
  // Inputs are read before the estimate so that a bad small file fails before a large log.
  std::optional<RelationsFile> relations;
  if (!inputs.relations.empty()) relations = read_relations(inputs.relations);
  std::optional<TrajectoryFile> reference;
  if (!inputs.reference.empty())
    reference = read_trajectory_file(inputs.reference, options.reference);
  result.estimate = read_trajectory_file(inputs.trajectory, options.trajectory);
  const PoseIndex index(result.estimate.poses);
  result.metrics.set("trajectory_poses", result.estimate.poses.size());
  if (relations) {
    result.relations =
        evaluate_relations(index, *relations, options.relations, result.estimate.path);
    result.metrics.merge(result.relations->metrics());
  }
  if (reference) {
    result.ate = evaluate_absolute_trajectory_error(index, reference->poses, options.ate,
                                                    result.estimate.path, reference->path);
    result.metrics.merge(result.ate->metrics());
  }
  return result;
}

void write_eval_outputs(const std::filesystem::path& directory, const EvalJobResult& result) {
  std::array<char, 256> line{};
  if (result.relations) {
    AtomicFile file(directory / "relation_errors.txt");
    file.stream() << "# line t1 t2 translation_error_m rotation_error_deg\n";
    for (const RelationError& error : result.relations->errors) {
      std::snprintf(line.data(), line.size(), "%zu %.6f %.6f %.6f %.6f\n", error.line,
                    error.timestamp1_s, error.timestamp2_s, error.translation_m,
                    rad_to_deg(error.rotation_rad));
      file.stream() << line.data();
    }
    file.commit();
  }
  if (result.ate) {
    AtomicFile file(directory / "ate_errors.txt");
    file.stream() << "# t translation_error_m rotation_error_deg\n";
    for (const AbsolutePoseError& error : result.ate->errors) {
      std::snprintf(line.data(), line.size(), "%.6f %.6f %.6f\n", error.timestamp_s,
                    error.translation_m, rad_to_deg(error.rotation_rad));
      file.stream() << line.data();
    }
    file.commit();
    write_tum(directory / "aligned_trajectory.tum", result.ate->aligned_estimate);
  }
  result.metrics.write(directory);
}

}  // namespace laserslam
