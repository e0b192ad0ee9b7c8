// laserslam demo --out DIR: the helmet pipeline on the simulated corridor walk, no data needed.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/helmet/headslam_demo.h"

namespace laserslam::cli {
namespace {

struct DemoArguments {
  std::string out;
  HeadSlamDemoOptions options;
  bool no_paper = false;
  bool quiet = false;
};

}  // namespace

void add_demo_command(CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  CLI::App* command = app.add_subcommand(
      "demo",
      "Simulate the helmet walk through corridor-open and run headslam on it (laserslam's "
      "defaults, and the paper's settings for comparison): map, trajectory, markers, report.md, "
      "metrics.json");
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--seed", arguments->options.seed,
                      "Seed of the simulation and the filter (default 1)");
  command->add_option("--max-duration-s", arguments->options.max_duration_s,
                      "End the walk after this many seconds (0: the whole walk, about 47 s)");
  command->add_option("--particles", arguments->options.particles,
                      "Particles of both settings (0: each setting's own count)");
  command->add_flag("--no-paper", arguments->no_paper,
                    "Skip the run with the paper's settings (about twice as fast)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  command->callback([arguments] {
    HeadSlamDemoOptions options = arguments->options;
    options.compare_paper = !arguments->no_paper;
    options.validate();
    const OutputDirectory output_directory(arguments->out);
    ProgressReporter progress("demo", "scans", !arguments->quiet);
    const Metrics metrics = run_headslam_demo(arguments->out, options, progress.callback());
    progress.finish();
    if (!arguments->quiet) {
      std::printf("corridor-open, laserslam's defaults: max marker error %.2f m, mean %.2f m",
                  metrics.number("max_marker_error_m"), metrics.number("mean_marker_error_m"));
      if (options.compare_paper) {
        std::printf(" (paper's settings: %.2f m)",
                    metrics.number("paper_settings_max_marker_error_m"));
      }
      std::printf("; report in %s/report.md\n", arguments->out.c_str());
    }
  });
}

}  // namespace laserslam::cli
