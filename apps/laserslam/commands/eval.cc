// laserslam eval --trajectory EST (--relations FILE | --reference REF) --out DIR: accuracy of a
// trajectory by the relation-based error of Kümmerle et al. 2009 and/or the absolute
// trajectory error after SE(2) alignment.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/eval/eval_job.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/outputs/job_reports.h"
#include "laserslam/report/report_html.h"

namespace laserslam::cli {
namespace {

struct EvalArguments {
  std::string trajectory;
  std::string relations;
  std::string reference;
  std::string out;
  double tolerance_s = 0.0;
  bool interpolate = false;
  bool skip_missing = false;
  bool quiet = false;
  LogTopicArguments topics;  // for trajectories and references given as bags
  ConfigArguments config;
};

void print_row(const char* name, const ErrorStatistics& s, const char* unit) {
  std::printf("  %-26s %10.4f %10.4f %10.4f %10.4f  %s\n", name, s.mean, s.standard_deviation,
              s.median, s.max, unit);
}

void print_report(const EvalJobResult& result) {
  std::printf("trajectory: %s (%s, %zu poses)\n", result.estimate.path.c_str(),
              result.estimate.format.c_str(), result.estimate.poses.size());
  if (const auto& r = result.relations) {
    std::printf("relations: %zu evaluated, %zu skipped\n", r->errors.size(), r->skipped);
    std::printf("  %-26s %10s %10s %10s %10s\n", "", "mean", "std", "median", "max");
    print_row("abs translational error", r->translation_m, "m");
    print_row("sqr translational error", r->translation_squared_m2, "m^2");
    print_row("abs rotational error", r->rotation_deg, "deg");
    print_row("sqr rotational error", r->rotation_squared_deg2, "deg^2");
  }
  if (const auto& a = result.ate) {
    std::printf(
        "absolute trajectory error: %zu poses matched, %zu unmatched; alignment "
        "(%.3f m, %.3f m, %.2f deg)\n",
        a->errors.size(), a->unmatched, a->alignment.x(), a->alignment.y(),
        rad_to_deg(a->alignment.theta()));
    std::printf("  %-26s %10s %10s %10s %10s %10s\n", "", "rmse", "mean", "median", "max", "");
    std::printf("  %-26s %10.4f %10.4f %10.4f %10.4f  m\n", "translation", a->translation_m.rmse,
                a->translation_m.mean, a->translation_m.median, a->translation_m.max);
    std::printf("  %-26s %10.4f %10.4f %10.4f %10.4f  deg\n", "rotation", a->rotation_deg.rmse,
                a->rotation_deg.mean, a->rotation_deg.median, a->rotation_deg.max);
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto arguments = std::make_shared<EvalArguments>();
  CLI::App* command = app.add_subcommand(
      "eval",
      "Accuracy of a trajectory: relation-based error (Kuemmerle et al. 2009) and/or "
      "absolute trajectory error after SE(2) alignment; writes metrics.json");
  command
      ->add_option("--trajectory", arguments->trajectory,
                   "Estimated trajectory: TUM file, or a log (CARMEN/bag) whose scan poses "
                   "are the estimate")
      ->required();
  command->add_option("--relations", arguments->relations,
                      "Relations file (t1 t2 x y z roll pitch yaw), as the SLAM benchmark's");
  command->add_option("--reference", arguments->reference,
                      "Reference trajectory (TUM file or log) for the absolute trajectory error");
  command->add_option("--out", arguments->out, "Output folder")->required();
  CLI::Option* tolerance = command->add_option(
      "--tolerance", arguments->tolerance_s, "Timestamp match tolerance in seconds (default 1e-4)");
  command->add_flag("--interpolate", arguments->interpolate,
                    "Interpolate poses at timestamps with no matching pose");
  command->add_flag("--skip-missing", arguments->skip_missing,
                    "Skip and count relations whose timestamps have no pose, instead of failing");
  command->add_flag("--quiet", arguments->quiet, "Print nothing on success");
  arguments->topics.add_to(*command);
  arguments->config.add_to(*command);
  command->callback([arguments, tolerance] {
    EvalJobOptions options = arguments->config.load(EvalJobOptions{});
    if (tolerance->count() > 0) {
      options.relations.lookup.timestamp_tolerance_s = arguments->tolerance_s;
      options.ate.lookup.timestamp_tolerance_s = arguments->tolerance_s;
    }
    if (arguments->interpolate) {
      options.relations.lookup.interpolate = true;
      options.ate.lookup.interpolate = true;
    }
    if (arguments->skip_missing) options.relations.skip_missing = true;
    arguments->topics.apply(options.trajectory.log);
    arguments->topics.apply(options.reference.log);
    options.validate();
    EvalJobInputs inputs{arguments->trajectory, arguments->relations, arguments->reference};
    const OutputDirectory output_directory(arguments->out);
    const EvalJobResult result = run_eval_job(inputs, options);
    write_eval_outputs(arguments->out, result);
    write_report_html(arguments->out, eval_run_report(result));
    if (!arguments->quiet) print_report(result);
  });
}

}  // namespace laserslam::cli
