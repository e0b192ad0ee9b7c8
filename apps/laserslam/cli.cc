#include "cli.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace laserslam::cli {

void ConfigArguments::add_to(CLI::App& command, const std::string& default_config) {
  config_file = default_config;
  command.add_option("--config", config_file, "YAML options file")->check(CLI::ExistingFile);
  command.add_option("--set", overrides,
                     "Override one option, e.g. --set mapper.grid.resolution_m=0.1 (repeatable)");
}

void LogTopicArguments::add_to(CLI::App& command) {
  command.add_option("--scan-topic", scan_topic,
                     "Bag topic of the sensor_msgs/LaserScan to read (default: the only one)");
  command.add_option("--odom-topic", odom_topic,
                     "Bag topic of the nav_msgs/Odometry to read (default: the only one, else tf)");
  command.add_option("--imu-topic", imu_topic,
                     "Bag topic of the sensor_msgs/Imu to read (default: the only one)");
  command.add_option("--gps-topic", gps_topic,
                     "Bag topic of the sensor_msgs/NavSatFix to read (default: the only one)");
  command.add_option("--odom-frame", odom_frame,
                     "tf frame of the odometry origin, for odometry from tf (default: odom)");
  command.add_option("--base-frame", base_frame,
                     "tf frame of the robot base the laser is mounted on (default: base_link)");
}

void LogTopicArguments::apply(LogSourceOptions& options) const {
  if (!scan_topic.empty()) options.scan_topic = scan_topic;
  if (!odom_topic.empty()) options.odom_topic = odom_topic;
  if (!imu_topic.empty()) options.imu_topic = imu_topic;
  if (!gps_topic.empty()) options.gps_topic = gps_topic;
  if (!odom_frame.empty()) options.bag.odom_frame = odom_frame;
  if (!base_frame.empty()) options.bag.base_frame = base_frame;
}

LogSourceOptions LogTopicArguments::options() const {
  LogSourceOptions options;
  apply(options);
  return options;
}

void report_log_warnings(const MeasurementSource& source) {
  if (const auto* bag = dynamic_cast<const BagSource*>(&source)) {
    for (const auto& warning : bag->statistics().warnings)
      std::fprintf(stderr, "laserslam: warning: %s\n", warning.c_str());
  }
}

std::string log_help(const std::string& purpose) { return purpose + ": " + kLogFormats; }

CLI::App& experiment_command(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == "experiment") return *sub;
  }
  CLI::App* experiment =
      app.add_subcommand("experiment", "Reproduce a paper's experiments (reports, PNGs, metrics)");
  experiment->require_subcommand(1);
  return *experiment;
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

ProgressReporter::ProgressReporter(std::string label, std::string unit, bool enabled)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      enabled_(enabled && isatty(STDERR_FILENO) != 0),
      start_s_(steady_seconds()) {}

ProgressReporter::~ProgressReporter() { finish(); }

ProgressCallback ProgressReporter::callback() {
  if (!enabled_) return {};
  return [this](const ProgressUpdate& update) { draw(update); };
}

void ProgressReporter::draw(const ProgressUpdate& update) {
  const double now = steady_seconds();
  if (last_draw_s_ >= 0.0 && now - last_draw_s_ < 0.1) return;
  last_draw_s_ = now;
  const double elapsed = now - start_s_;
  const double rate = elapsed > 0.0 ? static_cast<double>(update.done) / elapsed : 0.0;
  double fraction = update.fraction;
  if (update.total > 0)
    fraction = static_cast<double>(update.done) / static_cast<double>(update.total);
  std::string line = "\r" + label_ + ": " + std::to_string(update.done);
  if (update.total > 0) line += "/" + std::to_string(update.total);
  line += " " + unit_;
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), ", %.0f %s/s", rate, unit_.c_str());
  line += buffer;
  if (fraction > 0.0 && fraction <= 1.0) {
    const double eta = elapsed * (1.0 - fraction) / fraction;
    std::snprintf(buffer, sizeof(buffer), ", %3.0f%%, ETA %.0f s", 100.0 * fraction, eta);
    line += buffer;
  }
  line += "   ";
  std::fputs(line.c_str(), stderr);
  drawn_ = true;
}

void ProgressReporter::finish() {
  if (drawn_) std::fputs("\n", stderr);
  drawn_ = false;
}

}  // namespace laserslam::cli
