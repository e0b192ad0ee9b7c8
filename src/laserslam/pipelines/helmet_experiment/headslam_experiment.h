#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/io/image.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/helmet/headslam_job.h"

namespace laserslam {

// The helmet paper's experiments on the simulator's scenarios (docs/helmet.md), each run with
// the paper's settings and with laserslam's defaults, over several seeds.
struct HeadSlamExperimentOptions {
  bool quick = false;           // a smoke test: one seed, fewer variants
  std::size_t seeds = 5;        // seeds 1..seeds (quick: 1)
  std::size_t threads = 0;      // runs in parallel; 0: all cores (never changes a result)
  std::size_t particles = 0;    // > 0 replaces both settings' particle counts (for tests)
  double max_duration_s = 0.0;  // > 0 cuts every walk after this long (for tests)
  // Only these tables of the plan (headslam_experiment_tables()); empty: all. Lets the plan be
  // run in pieces, e.g. the targets at 5 seeds and the rest at 3.
  std::vector<std::string> tables;

  void validate() const;
};

// How a run gets its motion prior.
struct OdometryVariant {
  enum class Kind { kSettings, kIdeal, kFixedSpeed };
  Kind kind = Kind::kSettings;  // kSettings: what the settings use (paper: 1.35 m/s, ours: steps)
  double speed_mps = 0.0;       // kFixedSpeed
  IdealOdometryNoiseOptions noise;  // kIdeal

  std::string label() const;  // "settings", "ideal", "ideal <5,5,0>", "1.35 m/s"
  std::string key() const;
};

struct ExperimentRun {
  std::string scenario;
  std::string settings;  // "paper" or "laserslam"
  OdometryVariant odometry;
  std::uint64_t seed = 1;
  std::string key() const;
};

struct ExperimentRunResult {
  ExperimentRun run;
  bool ok = false;
  std::string error;  // when the run failed
  Metrics metrics;    // the headslam metrics plus the marker errors
  std::vector<MarkerErrorEntry> markers;
  std::optional<RgbImage> map;  // kept for the first seed only
};

// One table of the report: a name, the runs it needs, and how it is rendered.
struct ExperimentTable {
  std::string name;  // environment, speed, noise, rooms, loop, targets
  std::string title;
  std::vector<ExperimentRun> runs;
};

// The names of the report's tables, in report order.
const std::vector<std::string>& headslam_experiment_tables();

// The tables of the report and the runs each needs (the same run may serve several tables).
std::vector<ExperimentTable> headslam_experiment_plan(const HeadSlamExperimentOptions& options);

// The options of one run (the settings' preset with the variant's odometry) and its scenario.
HeadSlamOptions experiment_run_options(const ExperimentRun& run,
                                       const HeadSlamExperimentOptions& options);

// Runs one experiment in process: simulate the scenario, run headslam, evaluate the markers.
// Never throws for a failed run (the result says why).
ExperimentRunResult run_headslam_experiment(const ExperimentRun& run,
                                            const HeadSlamExperimentOptions& options,
                                            bool keep_map);

// Every distinct run of the plan, in parallel over `options.threads` workers; progress counts
// finished runs. Results are in the order of the distinct runs (first appearance in the plan).
std::vector<ExperimentRunResult> run_headslam_experiments(const std::vector<ExperimentTable>& plan,
                                                          const HeadSlamExperimentOptions& options,
                                                          const ProgressCallback& progress = {});

// report.md, one PNG per table, example maps, runs.csv and metrics.json into `directory`.
// Returns the report's metrics (also written).
Metrics write_headslam_report(const std::filesystem::path& directory,
                              const std::vector<ExperimentTable>& plan,
                              const std::vector<ExperimentRunResult>& results,
                              const HeadSlamExperimentOptions& options, double wall_time_s);

}  // namespace laserslam
