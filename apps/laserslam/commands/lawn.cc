// laserslam lawn --input DIR --out DIR: lawn-mower mapping with 3D perception from the laser log
// (with GIMBAL lines), the GPS log and the IMU log of a folder.
// laserslam experiment lawn --out DIR: the thesis's two experiments on the simulated lawn.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/lawn/lawn_experiment.h"
#include "laserslam/pipelines/lawn/lawn_input.h"
#include "laserslam/pipelines/lawn/lawn_job.h"
#include "laserslam/pipelines/lawn/lawn_truth.h"
#include "laserslam/pipelines/outputs/run_recording.h"

namespace laserslam::cli {
namespace {

// Everything `laserslam lawn` takes from --config / --set. The station poses are refined by
// matching their level scans unless asked not to: over 10 seeds the refined map's worst object
// error is lower at every GPS noise from 2 to 50 cm (table 6.0 / 11.5 / 15.7 / 21.6 mm against
// 6.2 / 13.0 / 51.9 / 780 mm, bed 9.7 / 11.3 / 12.8 / 26.1 against 14.6 / 32.9 / 126 / 315 mm;
// docs/lawn.md). GPS and IMU poses alone, as in the thesis: --no-refine.
struct LawnCommandOptions {
  LawnInputOptions input;
  LawnJobOptions job;
  RunRecordingOptions run_mcap;

  LawnCommandOptions() { job.refine_with_level_scans = true; }

  template <typename Visitor>
  void visit(Visitor& v) {
    v("input", input);
    v("job", job);
    v("run_mcap", run_mcap);
  }
  void validate() const {
    validate_nested(input, "input");
    validate_nested(job, "job");
    validate_nested(run_mcap, "run_mcap");
  }
};

struct LawnArguments {
  std::string input;
  std::string out;
  bool level_only = false;
  bool refine = true;
  bool quiet = false;
  ConfigArguments config;
  std::string log;  // instead of --input: one log of any format with scans, GPS and IMU
  LogTopicArguments topics;
};

struct ExperimentArguments {
  std::string out;
  int seeds = 0;  // 0: from the options
  std::size_t threads = 0;
  bool quiet = false;
  ConfigArguments config;
};

// The map frame: east-north-up at a fixed datum (the configured one, else the one the
// simulator wrote beside the logs), so that objects keep their coordinates across runs;
// without one, at the first GPS fix (an empty origin).
struct MapFrame {
  std::string name;
  std::vector<double> origin_lat_lon_alt;
};

MapFrame choose_map_frame(const std::vector<double>& configured,
                          const std::optional<std::vector<double>>& scenario_datum) {
  if (!configured.empty()) return {"enu_configured_datum", configured};
  if (scenario_datum) return {"enu_scenario_datum", *scenario_datum};
  std::fprintf(stderr,
               "laserslam: warning: no datum configured (job.poses.origin_lat_lon_alt) and no "
               "scenario.yaml in the input: the map frame is east-north-up at the first GPS "
               "fix\n");
  return {"enu_first_fix", {}};
}

// run.mcap: the input's scans, GPS fixes and IMU samples in time order, the stations' poses and
// the level map. The map is built from the scans projected at each station's 3D pose: no
// snapshots to replay.
void write_lawn_run_mcap(const std::filesystem::path& path, const LawnInput& input,
                         const LawnJobResult& result, const LawnCommandOptions& options) {
  if (!options.run_mcap.enabled) return;
  std::vector<Measurement> measurements;
  measurements.reserve(input.scans.size() + input.fixes.size() + input.imu.size());
  for (const LawnScan& scan : input.scans) measurements.emplace_back(scan.scan);
  for (const GpsFix& fix : input.fixes) measurements.emplace_back(fix);
  for (const ImuSample& sample : input.imu) measurements.emplace_back(sample);
  std::stable_sort(
      measurements.begin(), measurements.end(),
      [](const Measurement& a, const Measurement& b) { return timestamp_of(a) < timestamp_of(b); });
  RunRecorder recorder(path,
                       {result.trajectory, TrajectoryFrame::kBase, result.level_map.grid(),
                        options.job.map_export, std::nullopt},
                       options.run_mcap);
  for (const Measurement& measurement : measurements) recorder.write(measurement);
  recorder.finish();
}

void run_lawn(const LawnArguments& arguments, bool refine_given) {
  LawnCommandOptions options;
  options = arguments.config.load(options);
  if (arguments.level_only) options.job.use_tilted_scans = false;
  if (refine_given) options.job.refine_with_level_scans = arguments.refine;
  if (arguments.input.empty() && arguments.log.empty())
    throw CLI::RequiredError("--input or --log");
  const bool from_log = !arguments.log.empty();
  const LawnInput input =
      from_log ? collect_lawn_input(*open_log(arguments.log, arguments.topics.options()))
               : read_lawn_input(arguments.input, options.input);
  const std::optional<LawnScenarioInfo> scenario =
      from_log ? std::nullopt : read_lawn_scenario(arguments.input);
  std::optional<std::vector<double>> scenario_datum;
  if (scenario && scenario->datum) {
    scenario_datum = {scenario->datum->latitude_deg, scenario->datum->longitude_deg,
                      scenario->datum->altitude_m};
  }
  const MapFrame map_frame = choose_map_frame(options.job.poses.origin_lat_lon_alt, scenario_datum);
  options.job.poses.origin_lat_lon_alt = map_frame.origin_lat_lon_alt;
  const std::string& frame = map_frame.name;
  // Simulator truth is in the world frame, east-north-up at the scenario's datum.
  const bool truth_comparable =
      scenario_datum && options.job.poses.origin_lat_lon_alt == *scenario_datum;
  const OutputDirectory output_directory(arguments.out);
  ProgressReporter progress("lawn", "scans", !arguments.quiet);
  LawnJobResult result = run_lawn_job(input, options.job, progress.callback());
  progress.finish();
  result.metrics.set("map_frame", frame);
  if (truth_comparable) add_truth_metrics(result.metrics, result.objects, scenario->objects);
  write_lawn_outputs(arguments.out, result, options.job);
  write_lawn_run_mcap(std::filesystem::path(arguments.out) / "run.mcap", input, result, options);
  if (!arguments.quiet) {
    std::size_t low = 0;
    for (const auto& object : result.objects) low += object.layer == LawnLayer::kLowObject;
    std::printf("%zu scans at %zu scan points, %zu objects (%zu low) in frame %s, written to %s\n",
                input.scans.size(), result.stations.size(), result.objects.size(), low,
                frame.c_str(), arguments.out.c_str());
  }
}

void add_lawn_command(CLI::App& app) {
  auto arguments = std::make_shared<LawnArguments>();
  CLI::App* command = app.add_subcommand(
      "lawn", "Lawn mapping with 3D perception: layered map, objects with sizes (objects.json)");
  CLI::Option* input_option = command->add_option(
      "--input", arguments->input, "Folder with laser.log (scans + GIMBAL), gps.log, imu.log");
  command
      ->add_option("--log", arguments->log,
                   log_help("Instead of --input, one log with scans, GPS and IMU (a bag's scans "
                            "carry no tilt: use with --level-only)"))
      ->excludes(input_option);
  arguments->topics.add_to(*command);
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_flag("--level-only", arguments->level_only,
                    "Level scans only (2D mapping; same as --set job.use_tilted_scans=false)");
  CLI::Option* refine = command->add_flag(
      "--refine,!--no-refine", arguments->refine,
      "Refine the scan points' GPS poses by matching their level scans (the default); "
      "--no-refine: GPS and IMU poses only, as in the thesis (same as --set "
      "job.refine_with_level_scans=false)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, refine] { run_lawn(*arguments, refine->count() > 0); });
}

void add_experiment_lawn_command(CLI::App& app) {
  auto arguments = std::make_shared<ExperimentArguments>();
  CLI::App* command = experiment_command(app).add_subcommand(
      "lawn", "The lawn thesis's experiments on the simulated lawn: report.md, PNGs, metrics.json");
  command->add_option("--out", arguments->out, "Output folder")->required();
  command->add_option("--seeds", arguments->seeds, "Seeds per setting (default 10)")
      ->check(CLI::Range(1, 1000));
  CLI::Option* threads =
      command->add_option("--threads", arguments->threads,
                          "Worker threads for the runs, 0 = all cores (never changes the result)");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  arguments->config.add_to(*command);
  command->callback([arguments, threads] {
    LawnExperimentOptions options;
    options = arguments->config.load(options);
    if (arguments->seeds > 0) options.seeds = arguments->seeds;
    if (threads->count() > 0) options.threads = arguments->threads;
    const OutputDirectory output_directory(arguments->out);
    ProgressReporter progress("experiment lawn", "runs", !arguments->quiet);
    const LawnExperimentResult result = run_lawn_experiment(options, progress.callback());
    progress.finish();
    write_lawn_experiment(arguments->out, result);
    if (!arguments->quiet) std::printf("report written to %s/report.md\n", arguments->out.c_str());
  });
}

}  // namespace

void add_lawn_commands(CLI::App& app) {
  add_lawn_command(app);
  add_experiment_lawn_command(app);
}

}  // namespace laserslam::cli
