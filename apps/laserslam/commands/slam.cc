// laserslam slam --log FILE --out DIR: particle-filter SLAM (map, trajectory, statistics).
#include <cstdio>

#include "cli.h"
#include "commands.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/outputs/live_frames.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/pipelines/outputs/run_report.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "live_slam.h"
#include "serve.h"

namespace laserslam::cli {
namespace {

struct SlamArguments {
  std::string log;
  std::string out;
  std::string resume;
  std::string method;         // empty: from the options
  std::size_t particles = 0;  // 0: from the options
  std::size_t threads = 0;
  bool no_odometry = false;
  bool skip_bad_lines = false;
  double range_max_m = 0.0;
  bool quiet = false;
  ConfigArguments config;
  LogTopicArguments topics;
  LiveArguments live;  // --sensor: a live scanner instead of --log
  ServeArguments serve;
};

// Passes a source through and keeps its CARMEN statistics (bad lines) when it is done.
class StatisticsKeeper : public MeasurementSource {
 public:
  StatisticsKeeper(std::unique_ptr<MeasurementSource> source, std::shared_ptr<CarmenStatistics> out)
      : source_(std::move(source)), out_(std::move(out)) {}
  ~StatisticsKeeper() override {
    if (const auto* carmen = dynamic_cast<const CarmenReader*>(source_.get()))
      *out_ = carmen->statistics();
  }
  StatisticsKeeper(const StatisticsKeeper&) = delete;
  StatisticsKeeper& operator=(const StatisticsKeeper&) = delete;
  std::optional<Measurement> next() override { return source_->next(); }
  double fraction_consumed() const override { return source_->fraction_consumed(); }
  std::string name() const override { return source_->name(); }

 private:
  std::unique_ptr<MeasurementSource> source_;
  std::shared_ptr<CarmenStatistics> out_;
};

// `slam --log`: the job on a log file, then every output.
void run_slam_on_log(const SlamArguments& arguments, const SlamJobOptions& options) {
  if (arguments.log.empty()) throw ConfigError("--log", "required (or --sensor URI)");
  std::optional<SlamState> resume;
  if (!arguments.resume.empty()) {
    resume = read_slam_state(std::filesystem::path(arguments.resume) / "state.lss");
  }
  LogSourceOptions log_options = arguments.topics.options();
  log_options.carmen.skip_bad_lines = arguments.skip_bad_lines;
  log_options.carmen.range_max_override_m = arguments.range_max_m;
  // The log is read once by the filter and again by the back end and for corrected.log.
  const std::string log = arguments.log;
  auto bad_lines = std::make_shared<CarmenStatistics>();
  const SourceOpener open = [log, log_options, bad_lines]() -> std::unique_ptr<MeasurementSource> {
    return std::make_unique<StatisticsKeeper>(open_log(log, log_options), bad_lines);
  };
  open();  // fails early on a missing or unreadable log
  const OutputDirectory output_directory(arguments.out);
  LiveSession live_page(arguments.serve, "laserslam slam: " + arguments.log);
  ProgressReporter progress("slam", "scans", !arguments.quiet);
  SlamJobResult result = run_slam_job(open, options, resume, progress.callback(), live_page.feed());
  progress.finish();
  result.metrics.set("peak_rss_mib", static_cast<double>(peak_rss_kib()) / 1024.0);
  result.metrics.set("bad_lines", bad_lines->bad_lines);
  if (bad_lines->bad_lines > 0) {
    std::fprintf(stderr, "laserslam: warning: skipped %zu bad lines, first: %s\n",
                 bad_lines->bad_lines, bad_lines->first_bad_line_errors.front().c_str());
  }
  write_slam_job_outputs(arguments.out, result, options, open);
  write_run_mcap(std::filesystem::path(arguments.out) / "run.mcap", {open().get()},
                 {result.trajectory, TrajectoryFrame::kBase, result.state.grid, options.map_export,
                  KnownPoseMapperOptions{options.slam.grid, options.slam.range_data,
                                         options.slam.sensor_model}},
                 options.run_mcap);
  LiveFrame last = final_frame(result.trajectory, result.state.grid, options.map_export);
  last.loop_closures = loop_closure_events(result.loop_closure_marks);
  live_page.finish(std::move(last));
  if (!arguments.quiet) {
    std::printf("%zu scans, %zu graph nodes, %zu loop closures, %.1f s; outputs in %s\n",
                result.scans, result.graph.nodes, result.graph.closures_taken,
                result.metrics.number("wall_time_s"), arguments.out.c_str());
  }
}

}  // namespace

void add_slam_command(CLI::App& app) {
  auto arguments = std::make_shared<SlamArguments>();
  CLI::App* command = app.add_subcommand(
      "slam",
      "SLAM from a log or a live sensor (graph with loop closure, or particle filter plus "
      "graph): map.pgm/yaml/png, trajectory.tum, corrected.log, state.lss, neff.csv, metrics.json");
  command->add_option("--log", arguments->log, log_help("Laser log"));
  arguments->topics.add_to(*command);
  arguments->live.add_to(*command);
  arguments->serve.add_to(*command);
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--resume", arguments->resume,
                      "Continue the map of an earlier run (its output folder, holding state.lss)");
  command
      ->add_option("--method", arguments->method,
                   "graph: scan-to-submap front end and loop-closing graph (no particles); "
                   "filter: particle filter with the same graph behind it (same as --set "
                   "method=...)")
      ->check(CLI::IsMember({"graph", "filter"}));
  CLI::Option* particles = command->add_option(
      "--particles", arguments->particles, "Number of particles (same as --set slam.particles=N)");
  CLI::Option* threads = command->add_option(
      "--threads", arguments->threads, "Worker threads, 0 = all cores (never changes the result)");
  command->add_flag("--no-odometry", arguments->no_odometry,
                    "Ignore odometry: constant-velocity guess plus scan matching "
                    "(same as --set slam.motion_source=none)");
  command->add_option("--range-max", arguments->range_max_m,
                      "Treat readings at or beyond this range as no-returns");
  command->add_flag("--skip-bad-lines", arguments->skip_bad_lines,
                    "Count malformed lines and go on instead of stopping");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, particles, threads] {
    SlamJobOptions options = arguments->config.load(SlamJobOptions{});
    if (!arguments->method.empty()) {
      options.method = arguments->method == "graph" ? SlamMethod::kGraph : SlamMethod::kFilter;
    }
    if (particles->count() > 0) options.slam.particles = arguments->particles;
    if (threads->count() > 0) options.slam.threads = options.back_end.threads = arguments->threads;
    if (arguments->no_odometry) options.slam.motion_source = MotionSource::kNone;
    options.validate();
    if (arguments->live.enabled()) {
      // The live front end does not feed the page yet: refused rather than silently unserved.
      if (arguments->serve.port >= 0) throw ConfigError("--serve", "not with --sensor (yet)");
      run_live_slam(arguments->live, options, arguments->out, arguments->quiet);
      return;
    }
    run_slam_on_log(*arguments, options);
  });
}

}  // namespace laserslam::cli
