#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "laserslam/common/error.h"
#include "laserslam/common/progress.h"
#include "laserslam/common/stopwatch.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/options_yaml.h"

namespace laserslam::cli {

// Exit codes of the laserslam CLI (README: "Exit codes").
enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,
  kUsageError = 2,   // bad command line or option value
  kInputError = 3,   // malformed or missing input data
  kOutputError = 4,  // an output could not be written
  kTaskFailed = 5,   // the job ran but could not do what was asked (e.g. goal unreachable)
};

// Thrown by a command that ran but failed at its task; main prints it and exits with `code`.
class CommandFailed : public std::runtime_error {
 public:
  CommandFailed(ExitCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// --config FILE and --set key=value, shared by every command that has options.
struct ConfigArguments {
  std::string config_file;
  std::vector<std::string> overrides;

  void add_to(CLI::App& command, const std::string& default_config = "");

  // Defaults, then the YAML file (if any), then each --set, then validate().
  template <typename Options>
  Options load(Options options) const {
    if (!config_file.empty()) load_options_file(config_file, options);
    for (const auto& assignment : overrides) set_option(options, assignment);
    options.validate();
    return options;
  }
};

// --scan-topic, --odom-topic, --imu-topic, --gps-topic, --odom-frame, --base-frame: the bag
// topics and tf frames to read, shared by every command that reads a log (empty: the one topic of
// each type, and the options' frames).
struct LogTopicArguments {
  std::string scan_topic;
  std::string odom_topic;
  std::string imu_topic;
  std::string gps_topic;
  std::string odom_frame;
  std::string base_frame;

  void add_to(CLI::App& command);
  // Sets the topics given on the command line (others keep the options' values).
  void apply(LogSourceOptions& options) const;
  LogSourceOptions options() const;
};

// Prints a log's warnings (a bag cut off while recording, read up to its last whole record) on
// stderr, after a command has read it.
void report_log_warnings(const MeasurementSource& source);

// The help text of a --log option: what the log is for, and the formats read (kLogFormats).
std::string log_help(const std::string& purpose);

// Progress on stderr when it is a terminal (scans done / total, rate, ETA); silent when piped.
class ProgressReporter {
 public:
  ProgressReporter(std::string label, std::string unit, bool enabled = true);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  ProgressCallback callback();
  void finish();

 private:
  void draw(const ProgressUpdate& update);

  std::string label_;
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  double start_s_;
  double last_draw_s_ = -1.0;
};

// The `experiment` command that groups the paper reproductions (`laserslam experiment lawn`,
// ...): created by the first command that needs it, found by the others.
CLI::App& experiment_command(CLI::App& app);

long peak_rss_kib();

}  // namespace laserslam::cli
