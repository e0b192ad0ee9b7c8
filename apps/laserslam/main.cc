// laserslam: 2D laser SLAM and mapping. One executable, one subcommand per job.
#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli.h"
#include "commands.h"
#include "laserslam/common/error.h"

namespace {

int report(laserslam::cli::ExitCode code, const char* message) {
  std::fprintf(stderr, "laserslam: error: %s\n", message);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace laserslam::cli;
  CLI::App app{"laserslam: 2D laser SLAM and mapping (run 'laserslam <command> --help')",
               "laserslam"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "laserslam 0.1.0");
  add_eval_command(app);
  add_info_command(app);
  add_convert_command(app);
  add_map_command(app);
  add_scenarios_command(app);
  add_sim_command(app);
  add_slam_command(app);
  add_localize_command(app);
  add_headslam_command(app);
  add_experiment_command(app);
  add_demo_command(app);
  add_fastslam_command(app);
  add_landmarks_command(app);
  add_navigate_command(app);
  add_record_command(app);
  add_lawn_commands(app);
  add_report_command(app);
  add_view_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return kUsageError;
  } catch (const laserslam::ConfigError& error) {
    return report(kUsageError, error.what());
  } catch (const laserslam::InputError& error) {
    return report(kInputError, error.what());
  } catch (const laserslam::OutputError& error) {
    return report(kOutputError, error.what());
  } catch (const CommandFailed& error) {
    return report(error.code(), error.what());
  } catch (const std::exception& error) {
    return report(kInternalError, error.what());
  }
  return kSuccess;
}
