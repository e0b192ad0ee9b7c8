// laserslam fastslam --log FILE --out DIR: FastSLAM over CSS corners and poles on any log.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/pipelines/wheelchair/fastslam_job.h"
#include "laserslam/pipelines/wheelchair/landmark_truth.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam::cli {
namespace {

struct FastSlamArguments {
  std::string log;
  std::string out;
  std::string scenario;
  std::string association;
  int particles = 0;
  std::uint64_t seed = 0;
  bool fastslam2 = false;
  bool skip_bad_lines = false;
  bool quiet = false;
  ConfigArguments config;
  LogTopicArguments topics;
};

void print_summary(const Metrics& m, const std::string& out) {
  std::printf("%lld scans, %lld landmarks mapped", static_cast<long long>(m.number("scans")),
              static_cast<long long>(m.number("landmarks_mapped")));
  if (m.contains("trajectory_rmse_m")) {
    std::printf(", trajectory RMSE %.3f m (odometry %.3f m)", m.number("trajectory_rmse_m"),
                m.number("odometry_rmse_m"));
  }
  if (m.contains("landmark_rmse_m")) {
    std::printf(", landmark RMSE %.3f m", m.number("landmark_rmse_m"));
  }
  std::printf(", written to %s\n", out.c_str());
}

void run_fastslam(const FastSlamArguments& arguments, const FastSlamJobOptions& options) {
  std::optional<std::vector<Landmark>> truth;
  if (!arguments.scenario.empty()) {
    const ScenarioOptions scenario = scenario_defaults(arguments.scenario);
    truth = landmark_truth(scenario_world(scenario)->world(), scenario.laser_mount.z_m);
  }
  LogSourceOptions log_options = arguments.topics.options();
  log_options.carmen.skip_bad_lines = arguments.skip_bad_lines;
  auto source = open_log(arguments.log, log_options);
  const OutputDirectory output_directory(arguments.out);
  ProgressReporter progress("fastslam", "scans", !arguments.quiet);
  const FastSlamJobResult result =
      run_fastslam_job(*source, options, truth ? &*truth : nullptr, progress.callback());
  progress.finish();
  report_log_warnings(*source);
  write_fastslam_outputs(arguments.out, result, options, truth ? &*truth : nullptr);
  write_run_mcap(
      std::filesystem::path(arguments.out) / "run.mcap",
      {open_log(arguments.log, log_options).get()},
      {result.estimate, TrajectoryFrame::kBase, result.map, options.map_export, options.mapper},
      options.run_mcap);
  if (!arguments.quiet) print_summary(result.metrics, arguments.out);
}

}  // namespace

void add_fastslam_command(CLI::App& app) {
  auto arguments = std::make_shared<FastSlamArguments>();
  CLI::App* command = app.add_subcommand(
      "fastslam",
      "FastSLAM over curvature-scale-space corners and poles: trajectory.tum, landmarks.json, "
      "map.png, metrics.json");
  command->add_option("--log", arguments->log, log_help("Laser log with odometry"))->required();
  arguments->topics.add_to(*command);
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--scenario", arguments->scenario,
                      "The log was simulated in this scenario: report the landmark map's errors "
                      "against its world");
  CLI::Option* association =
      command
          ->add_option("--association", arguments->association,
                       "Data association: location (the wheelchair paper's, default) or "
                       "maximum_likelihood")
          ->check(CLI::IsMember({"location", "maximum_likelihood"}));
  CLI::Option* particles =
      command->add_option("--particles", arguments->particles, "Number of particles (default 100)");
  CLI::Option* seed = command->add_option("--seed", arguments->seed, "Seed (default 1)");
  command->add_flag("--fastslam2", arguments->fastslam2, "Use the FastSLAM 2.0 proposal");
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, association, particles, seed] {
    FastSlamJobOptions options = arguments->config.load(FastSlamJobOptions{});
    if (association->count() > 0) {
      options.fastslam.association = arguments->association == "location"
                                         ? FastSlamAssociation::kLocation
                                         : FastSlamAssociation::kMaximumLikelihood;
    }
    if (particles->count() > 0) options.fastslam.particles = arguments->particles;
    if (seed->count() > 0) options.fastslam.seed = arguments->seed;
    if (arguments->fastslam2) options.fastslam.fastslam2 = true;
    options.validate();
    run_fastslam(*arguments, options);
  });
}

}  // namespace laserslam::cli
