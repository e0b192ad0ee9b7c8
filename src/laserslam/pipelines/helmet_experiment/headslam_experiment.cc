#include "laserslam/pipelines/helmet_experiment/headslam_experiment.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "laserslam/common/validate.h"
#include "laserslam/pipelines/helmet/headslam_outputs.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/helmet/time_limited_source.h"
#include "laserslam/pipelines/outputs/parallel_runs.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

std::string format(const char* pattern, double value) {
  char text[48];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

OdometryVariant settings_odometry() { return {}; }

OdometryVariant ideal(double x_cm = 0.0, double y_cm = 0.0, double theta_deg = 0.0) {
  OdometryVariant v;
  v.kind = OdometryVariant::Kind::kIdeal;
  v.noise.x_cm = x_cm;
  v.noise.y_cm = y_cm;
  v.noise.theta_deg = theta_deg;
  return v;
}

OdometryVariant fixed_speed(double speed_mps) {
  OdometryVariant v;
  v.kind = OdometryVariant::Kind::kFixedSpeed;
  v.speed_mps = speed_mps;
  return v;
}

void add_runs(ExperimentTable& table, const std::vector<std::string>& scenarios,
              const std::vector<std::string>& settings,
              const std::vector<OdometryVariant>& variants, std::size_t seeds) {
  for (const auto& scenario : scenarios) {
    for (const auto& setting : settings) {
      for (const auto& variant : variants) {
        for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
          table.runs.push_back({scenario, setting, variant, seed});
        }
      }
    }
  }
}

}  // namespace

void HeadSlamExperimentOptions::validate() const {
  require_in_range<std::size_t>(seeds, 1, 100, "seeds");
  require(threads <= 1024, "threads", "must be at most 1024");
  require(particles <= 10000, "particles", "must be at most 10000");
  require_non_negative(max_duration_s, "max_duration_s");
  const auto& known = headslam_experiment_tables();
  for (const std::string& name : tables) {
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError("tables", "unknown table '" + name + "' (known: " + list + ")");
  }
}

const std::vector<std::string>& headslam_experiment_tables() {
  static const std::vector<std::string> names = {"environment", "speed", "noise",
                                                 "rooms",       "loop",  "targets"};
  return names;
}

std::string OdometryVariant::label() const {
  switch (kind) {
    case Kind::kSettings:
      return "settings";
    case Kind::kFixedSpeed:
      return format("%.2f m/s", speed_mps);
    case Kind::kIdeal:
      if (!noise.enabled()) return "ideal";
      return "ideal <" + format("%g", noise.x_cm) + "," + format("%g", noise.y_cm) + "," +
             format("%g", noise.theta_deg) + ">";
  }
  return "";
}

std::string OdometryVariant::key() const { return label(); }

std::string ExperimentRun::key() const {
  return scenario + "|" + settings + "|" + odometry.key() + "|" + std::to_string(seed);
}

std::vector<ExperimentTable> headslam_experiment_plan(const HeadSlamExperimentOptions& options) {
  options.validate();
  const bool quick = options.quick;
  const std::size_t seeds = quick ? 1 : options.seeds;
  const std::vector<std::string> both = {"paper", "laserslam"};
  std::vector<ExperimentTable> plan;

  ExperimentTable environment{"environment", "Ideal odometry: the environment", {}};
  add_runs(environment, {"corridor-open", "corridor-closed", "corridor-obstacles", "room"}, both,
           {ideal()}, seeds);
  plan.push_back(environment);

  ExperimentTable speed{"speed", "Step odometry at a fixed walking speed", {}};
  const std::vector<double> speeds =
      quick ? std::vector<double>{1.35, 2.0} : std::vector<double>{0.5, 1.0, 1.35, 1.6, 2.0};
  std::vector<OdometryVariant> speed_variants;
  for (const double v : speeds) speed_variants.push_back(fixed_speed(v));
  add_runs(speed, {"corridor-open", "room"}, both, speed_variants, seeds);
  add_runs(speed, {"corridor-open", "room"}, {"laserslam"}, {settings_odometry()}, seeds);
  plan.push_back(speed);

  ExperimentTable noise{"noise", "Gaussian noise on ideal odometry against head motion", {}};
  const std::vector<OdometryVariant> noise_sets =
      quick ? std::vector<OdometryVariant>{ideal(5, 5, 0)}
            : std::vector<OdometryVariant>{ideal(),          ideal(2, 2, 0), ideal(5, 5, 0),
                                           ideal(10, 10, 0), ideal(0, 0, 1), ideal(5, 5, 1)};
  add_runs(noise, {"corridor-obstacles"}, both, noise_sets, seeds);
  add_runs(noise, {"corridor-head-motion"}, both, {ideal(), settings_odometry()}, seeds);
  plan.push_back(noise);

  ExperimentTable rooms{"rooms", "Error against the number of rooms explored", {}};
  const std::vector<std::string> loops =
      quick ? std::vector<std::string>{"office-loop-6"}
            : std::vector<std::string>{"office-loop-6", "office-loop-7", "office-loop-8"};
  add_runs(rooms, loops, both, {settings_odometry()}, seeds);
  plan.push_back(rooms);

  ExperimentTable loop{"loop", "Loop closure on the way back", rooms.runs};
  plan.push_back(loop);

  ExperimentTable targets{"targets", "laserslam's defaults against the targets", {}};
  std::vector<std::string> target_scenarios = {"corridor-open", "corridor-closed", "room"};
  target_scenarios.insert(target_scenarios.end(), loops.begin(), loops.end());
  add_runs(targets, target_scenarios, {"laserslam"}, {settings_odometry()},
           quick ? 1 : std::max<std::size_t>(seeds, 5));
  plan.push_back(targets);
  if (!options.tables.empty()) {
    std::erase_if(plan, [&](const ExperimentTable& table) {
      return std::find(options.tables.begin(), options.tables.end(), table.name) ==
             options.tables.end();
    });
  }
  return plan;
}

HeadSlamOptions experiment_run_options(const ExperimentRun& run,
                                       const HeadSlamExperimentOptions& options) {
  HeadSlamOptions o = headslam_preset(run.settings);
  switch (run.odometry.kind) {
    case OdometryVariant::Kind::kSettings:
      break;
    case OdometryVariant::Kind::kIdeal:
      o.odometry = HeadOdometrySource::kIdeal;
      o.ideal_noise = run.odometry.noise;
      o.ideal_noise.seed = run.seed;
      break;
    case OdometryVariant::Kind::kFixedSpeed:
      o.odometry = HeadOdometrySource::kStep;
      o.step.mode = StepOdometryMode::kFixedSpeed;
      o.step.walking_speed_mps = run.odometry.speed_mps;
      break;
  }
  o.slam.seed = run.seed;
  o.slam.threads = 1;  // runs are parallel, each on one thread
  if (options.particles > 0) o.slam.particles = options.particles;
  return o;
}

ExperimentRunResult run_headslam_experiment(const ExperimentRun& run,
                                            const HeadSlamExperimentOptions& options,
                                            bool keep_map) {
  ExperimentRunResult result;
  result.run = run;
  try {
    ScenarioOptions scenario = scenario_defaults(run.scenario);
    scenario.seed = run.seed;
    ScenarioRun simulation = make_scenario(scenario);
    // The projection knows the helmet's geometry, as a user would measure it.
    HeadSlamOptions o = experiment_run_options(run, options);
    o.projection.laser_height_m = scenario.walker.head_height_m + scenario.laser_mount.z_m;
    o.projection.ceiling_height_m = scenario.ceiling_height_m;
    std::vector<ReferenceMarker> markers = simulation.markers;
    HeadSlamResult slam;
    if (options.max_duration_s > 0.0) {
      const double end_s = simulation.simulation->start_time_s() + options.max_duration_s;
      TimeLimitedSource limited(*simulation.simulation, end_s);
      slam = run_headslam({&limited}, o);
      std::erase_if(markers, [&](const ReferenceMarker& m) { return m.timestamp_s > end_s - 0.5; });
    } else {
      slam = run_headslam({simulation.simulation.get()}, o);
    }
    const MarkerErrorReport report = evaluate_headslam_markers(slam, markers, "markers");
    result.markers = report.markers;
    result.metrics = slam.metrics;
    result.metrics.set("path_length_m", simulation.path_length_m);
    if (keep_map) result.map = headslam_map_image(slam, o, markers);
    result.ok = true;
  } catch (const std::exception& error) {
    result.error = error.what();
  }
  return result;
}

std::vector<ExperimentRunResult> run_headslam_experiments(const std::vector<ExperimentTable>& plan,
                                                          const HeadSlamExperimentOptions& options,
                                                          const ProgressCallback& progress) {
  options.validate();
  std::vector<ExperimentRun> runs;
  std::map<std::string, std::size_t> index;
  for (const ExperimentTable& table : plan) {
    for (const ExperimentRun& run : table.runs) {
      if (index.emplace(run.key(), runs.size()).second) runs.push_back(run);
    }
  }
  // Longest runs first (the office loops), so that the workers finish together.
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool loop_a = runs[a].scenario.rfind("office-loop", 0) == 0;
    const bool loop_b = runs[b].scenario.rfind("office-loop", 0) == 0;
    return loop_a && !loop_b;
  });
  std::vector<ExperimentRunResult> results(runs.size());
  run_in_parallel(
      order.size(), options.threads,
      [&](std::size_t k) {
        const std::size_t i = order[k];
        results[i] = run_headslam_experiment(runs[i], options, runs[i].seed == 1);
      },
      progress);
  return results;
}

}  // namespace laserslam
