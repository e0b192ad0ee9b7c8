// laserslam demo --out DIR: the helmet pipeline on the simulated corridor walk, no data needed.
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/headslam_demo.h"

namespace laserslam::cli {

void add_demo_command(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "demo",
      "Simulate the helmet walk through corridor-open and run headslam on it (laserslam's "
      "defaults, and the paper's settings for comparison): map, trajectory, report.md");
  command->add_option("--out", *out, "Output folder")->required();
  command->add_flag("--quiet", *quiet, "No progress output");
  command->callback([out, quiet] {
    prepare_output_directory(*out);
    ProgressReporter progress("demo", "scans", !*quiet);
    const Metrics metrics = run_headslam_demo(*out, progress.callback());
    progress.finish();
    if (!*quiet) {
      std::printf(
          "corridor-open, laserslam's defaults: max marker error %.2f m (paper's "
          "settings: %.2f m); report in %s/report.md\n",
          metrics.number("max_marker_error_m"), metrics.number("paper_settings_max_marker_error_m"),
          out->c_str());
    }
  });
}

}  // namespace laserslam::cli
