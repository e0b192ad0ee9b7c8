// laserslam experiment <name> --out DIR: regenerate a paper's experiments as a Markdown report.
#include <chrono>
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/helmet_experiment/headslam_experiment.h"

namespace laserslam::cli {
namespace {

struct HeadSlamExperimentArguments {
  std::string out;
  HeadSlamExperimentOptions options;
  bool quiet = false;
};

void add_headslam_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<HeadSlamExperimentArguments>();
  CLI::App* command = experiment.add_subcommand(
      "headslam",
      "The helmet paper's experiments on the simulated walks, with the paper's settings and "
      "laserslam's defaults: report.md, PNG charts and maps, runs.csv, metrics.json");
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_flag("--quick", arguments->options.quick,
                    "Smoke test: one seed and fewer variants (a few minutes)");
  command->add_option("--seeds", arguments->options.seeds, "Seeds per configuration (default 5)");
  command
      ->add_option("--tables", arguments->options.tables,
                   "Only these tables, comma-separated: environment, speed, noise, rooms, loop, "
                   "targets (default: all)")
      ->delimiter(',');
  command->add_option("--threads", arguments->options.threads,
                      "Runs in parallel, 0 = all cores (never changes a result)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  command->callback([arguments] {
    const HeadSlamExperimentOptions& options = arguments->options;
    options.validate();
    const OutputDirectory output_directory(arguments->out);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ExperimentTable> plan = headslam_experiment_plan(options);
    ProgressReporter progress("experiment headslam", "runs", !arguments->quiet);
    const std::vector<ExperimentRunResult> results =
        run_headslam_experiments(plan, options, progress.callback());
    progress.finish();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Metrics metrics = write_headslam_report(arguments->out, plan, results, options, wall_s);
    if (!arguments->quiet) {
      std::printf(
          "%zu runs (%zu failed) in %.0f s; paper findings holding: %lld of %lld; "
          "laserslam targets met: %s; report in %s/report.md\n",
          results.size(), static_cast<std::size_t>(metrics.number("failed_runs")), wall_s,
          static_cast<long long>(metrics.number("findings_holding")),
          static_cast<long long>(metrics.number("findings")),
          metrics.number("targets_met") > 0.0 ? "yes" : "no", arguments->out.c_str());
    }
  });
}

}  // namespace

void add_experiment_command(CLI::App& app) { add_headslam_experiment(experiment_command(app)); }

}  // namespace laserslam::cli
