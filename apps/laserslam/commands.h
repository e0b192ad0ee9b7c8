#pragma once

#include <CLI/CLI.hpp>

namespace laserslam::cli {

// One function per subcommand (commands/<name>.cc); each adds itself to the app.
void add_eval_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_map_command(CLI::App& app);
void add_scenarios_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_slam_command(CLI::App& app);
void add_headslam_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_localize_command(CLI::App& app);
void add_fastslam_command(CLI::App& app);
void add_landmarks_command(CLI::App& app);
void add_navigate_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_record_command(CLI::App& app);
// `lawn` and `experiment lawn` (commands/lawn.cc).
void add_lawn_commands(CLI::App& app);

}  // namespace laserslam::cli
