// robustness_runner: `laserslam slam` on every log of ../shared/datasets, judged as a new user
// would judge it (docs/slam.md, "Robustness suite").
//
//   noisy: every *-corrected.log.gz made raw-looking by the shared tool (tools/noisy_odom.py) at
//          noise seeds 1 2 3 and two levels (default 5 % / 2 %, strong --trans 0.1 --rot 0.05),
//          scored by the absolute trajectory error (ATE) against the corrected poses; a run
//          passes with ATE <= 0.15 m and <= odometry ATE / 5.
//   raw:   the three raw logs with benchmark relations (MIT CSAIL, ACES, Intel), filter seeds
//          1-8, scored by the relation error of Kuemmerle et al. 2009.
//   particles: the filter at 1, 10, 30, 100 particles on a subset.
//
// Every run is a child process (its CPU time and peak RSS are its own); --jobs of them at a time.
// Writes DIR/report.md, DIR/metrics.json (flat keys, units in the names) and a map PNG of every
// run that fails its bound (DIR/failures/). Example, the whole suite on 2 cores:
//   build/release/bench/robustness_runner --out out/robustness --jobs 2
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/eval/eval_job.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "support/robustness_suite.h"

namespace {

using namespace laserslam::bench;  // NOLINT(google-build-using-namespace): the suite's own types
using laserslam::Metrics;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

template <typename T>
std::vector<T> split_numbers(const std::string& text) {
  std::vector<T> numbers;
  for (const std::string& part : split(text)) numbers.push_back(static_cast<T>(std::stoull(part)));
  return numbers;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--out")
      a.out = value;
    else if (key == "--jobs")
      a.jobs = std::stoul(value);
    else if (key == "--groups")
      a.groups = split(value);
    else if (key == "--methods")
      a.methods = split(value);
    else if (key == "--logs")
      a.logs = split(value);
    else if (key == "--noise-seeds")
      a.noise_seeds = split_numbers<int>(value);
    else if (key == "--levels")
      a.levels = split(value);
    else if (key == "--filter-seeds")
      a.filter_seeds = split_numbers<std::uint64_t>(value);
    else if (key == "--particles")
      a.particle_counts = split_numbers<std::size_t>(value);
    else if (key == "--particle-logs")
      a.particle_logs = split(value);
    else if (key == "--set")
      a.sets.push_back(value);
    else {
      std::fprintf(stderr, "robustness_runner: unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return a;
}

bool wanted(const Arguments& a, const std::string& log) {
  return a.logs.empty() || std::find(a.logs.begin(), a.logs.end(), log) != a.logs.end();
}

// The noisy log of a corrected one (made once, kept in DIR/inputs).
std::pair<fs::path, fs::path> noisy_input(const fs::path& datasets, const fs::path& corrected,
                                          const fs::path& inputs, const std::string& name, int seed,
                                          const std::string& level) {
  const std::string stem = name + "-s" + std::to_string(seed) + (level == "strong" ? "-hi" : "");
  const fs::path log = inputs / (stem + ".log");
  const fs::path reference = inputs / (stem + ".ref.tum");
  if (!fs::exists(log) || !fs::exists(reference)) {
    const std::string command = "python3 '" + (datasets / "tools" / "noisy_odom.py").string() +
                                "' '" + corrected.string() + "' '" + log.string() + ".tmp' '" +
                                reference.string() + "' --seed " + std::to_string(seed) +
                                (level == "strong" ? " --trans 0.1 --rot 0.05" : "");
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "robustness_runner: failed: %s\n", command.c_str());
      std::exit(1);
    }
    fs::rename(log.string() + ".tmp", log);
  }
  return {log, reference};
}

std::string corrected_name(const fs::path& file) {
  std::string name = file.filename().string();
  return name.substr(0, name.find("-corrected"));
}

// The map picture that ships beside a corrected log (its reference's map), if any.
fs::path reference_image(const fs::path& corrected) {
  const fs::path image = corrected.parent_path() / (corrected_name(corrected) + "-corrected.png");
  return fs::exists(image) ? image.lexically_normal() : fs::path();
}

std::vector<Run> plan(const Arguments& a, const fs::path& datasets) {
  std::vector<Run> runs;
  const auto has = [&](const char* group) {
    return std::find(a.groups.begin(), a.groups.end(), group) != a.groups.end();
  };
  std::vector<fs::path> corrected;
  for (const auto& entry : fs::recursive_directory_iterator(datasets)) {
    const std::string name = entry.path().filename().string();
    // A name with something before the suffix ("fhw-corrected.log.gz" is 20 characters).
    constexpr std::string_view kSuffix = "-corrected.log.gz";
    if (name.size() > kSuffix.size() && name.ends_with(kSuffix)) corrected.push_back(entry.path());
  }
  std::sort(corrected.begin(), corrected.end());
  const fs::path inputs = a.out / "inputs";
  fs::create_directories(inputs);
  for (const fs::path& file : corrected) {
    const std::string name = corrected_name(file);
    for (const std::string& level : a.levels) {
      for (const int seed : a.noise_seeds) {
        const bool noisy = has("noisy") && wanted(a, name);
        const bool particles = has("particles") && seed == a.noise_seeds.front() &&
                               level == "default" &&
                               std::find(a.particle_logs.begin(), a.particle_logs.end(), name) !=
                                   a.particle_logs.end();
        if (!noisy && !particles) continue;
        const auto [log, reference] = noisy_input(datasets, file, inputs, name, seed, level);
        for (const std::string& method : a.methods) {
          if (!noisy) break;
          runs.push_back({name + "-s" + std::to_string(seed) + "-" + level + "-" + method,
                          "noisy",
                          name,
                          level,
                          seed,
                          method,
                          30,
                          1,
                          log,
                          reference,
                          {},
                          reference_image(file)});
        }
        for (const std::size_t count : a.particle_counts) {
          if (!particles) break;
          runs.push_back({name + "-p" + std::to_string(count),
                          "particles",
                          name,
                          level,
                          seed,
                          "filter",
                          count,
                          1,
                          log,
                          reference,
                          {},
                          reference_image(file)});
        }
      }
    }
  }
  struct RawLog {
    const char* name;
    const char* log;
    const char* relations;
  };
  constexpr RawLog kRaw[] = {{"csail", "csail/mit-csail.clf.gz", "csail/mit-csail.relations"},
                             {"aces", "aces/aces.raw.clf.gz", "aces/aces.relations"},
                             {"intel", "intel/intel.raw.clf.gz", "intel/intel.exact.relations"}};
  for (const RawLog& raw : kRaw) {
    if (!has("raw") || !wanted(a, raw.name) || !fs::exists(datasets / raw.log)) continue;
    for (const std::string& method : a.methods) {
      // The graph method draws nothing at random: one seed says it all.
      const std::vector<std::uint64_t> seeds =
          method == "graph" ? std::vector<std::uint64_t>{1} : a.filter_seeds;
      for (const std::uint64_t seed : seeds) {
        runs.push_back({std::string(raw.name) + "-raw-" + method + "-seed" + std::to_string(seed),
                        "raw",
                        raw.name,
                        "raw",
                        0,
                        method,
                        30,
                        seed,
                        datasets / raw.log,
                        {},
                        datasets / raw.relations,
                        {}});
      }
    }
  }
  return runs;
}

Metrics evaluate(const fs::path& trajectory, const Run& run) {
  laserslam::EvalJobOptions options;
  options.relations.skip_missing = true;
  return laserslam::run_eval_job({trajectory, run.relations, run.reference}, options).metrics;
}

double odometry_ate_m(const Run& run) {
  laserslam::EvalJobOptions options;
  laserslam::set_option(options, "trajectory.log_pose=odometry");
  return laserslam::run_eval_job({run.log, {}, run.reference}, options)
      .metrics.number("ate_rmse_m");
}

// The child: runs, scores and writes DIR/runs/ID/outcome.json (and the map when it fails).
int run_child(const Run& run, const Arguments& a) {
  const fs::path directory = a.out / "runs" / run.id;
  fs::create_directories(directory);
  laserslam::SlamJobOptions options;
  laserslam::set_option(options, "method=" + run.method);
  options.slam.particles = run.particles;
  options.slam.seed = run.filter_seed;
  for (const std::string& assignment : a.sets) laserslam::set_option(options, assignment);
  const fs::path log = run.log;
  const laserslam::SourceOpener open = [log] { return laserslam::open_log(log.string()); };
  const auto start = std::chrono::steady_clock::now();
  const laserslam::SlamJobResult result = laserslam::run_slam_job(open, options);
  Metrics outcome;
  outcome.set("wall_time_s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  laserslam::write_tum(directory / "trajectory.tum", result.trajectory);
  outcome.merge(evaluate(directory / "trajectory.tum", run));
  for (const char* key : {"scans", "graph_nodes", "loop_closures"}) {
    if (result.metrics.contains(key)) outcome.set(key, result.metrics.number(key));
  }
  bool passed = true;
  if (!run.reference.empty()) {
    const double odometry = odometry_ate_m(run);
    outcome.set("odometry_ate_rmse_m", odometry);
    const double ate = outcome.number("ate_rmse_m");
    passed = ate <= kAteBoundM && ate <= odometry / kOdometryRatio;
  }
  outcome.set("passed", passed);
  if (!passed) {
    fs::create_directories(a.out / "failures" / run.id);
    laserslam::write_map(a.out / "failures" / run.id, result.state.grid,
                         {{&result.trajectory, {220, 30, 30}, 1}}, options.map_export);
  }
  outcome.write(directory);
  return 0;
}

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

std::vector<Finished> run_all(const std::vector<Run>& runs, const Arguments& a) {
  std::vector<Finished> finished;
  std::map<pid_t, const Run*> running;
  std::size_t next = 0;
  while (next < runs.size() || !running.empty()) {
    while (next < runs.size() && running.size() < std::max<std::size_t>(a.jobs, 1)) {
      std::fflush(stdout);
      const pid_t child = ::fork();
      if (child == 0) {
        int code = 1;
        try {
          code = run_child(runs[next], a);
        } catch (const std::exception& error) {
          std::fprintf(stderr, "%s: %s\n", runs[next].id.c_str(), error.what());
        }
        std::fflush(stdout);
        ::_exit(code);
      }
      running[child] = &runs[next++];
    }
    int status = 0;
    rusage usage{};
    const pid_t done = ::wait4(-1, &status, 0, &usage);
    if (done <= 0) break;
    const Run& run = *running.at(done);
    running.erase(done);
    Finished result{run,
                    {},
                    seconds(usage.ru_utime) + seconds(usage.ru_stime),
                    static_cast<double>(usage.ru_maxrss) / 1024.0,
                    {}};
    const fs::path outcome = a.out / "runs" / run.id / "metrics.json";
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(outcome)) {
      result.outcome = Metrics::read(outcome);
    } else {
      result.error = "failed (status " + std::to_string(status) + ")";
    }
    std::string line = result.error;
    if (line.empty()) {
      line = result.outcome.contains("ate_rmse_m")
                 ? "ate " + laserslam::format_fixed(result.outcome.number("ate_rmse_m"), 3) + " m"
                 : "relation " +
                       laserslam::format_fixed(
                           result.outcome.number("relation_translation_error_mean_m"), 4) +
                       " m";
    }
    std::printf("%-40s %s  cpu %.1f s\n", run.id.c_str(), line.c_str(), result.cpu_s);
    std::fflush(stdout);
    finished.push_back(std::move(result));
  }
  return finished;
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments arguments = parse(argc, argv);
  const fs::path datasets = LASERSLAM_DATASETS_DIR;
  if (!fs::exists(datasets)) {
    std::fprintf(stderr, "robustness_runner: no datasets at %s\n", datasets.c_str());
    return 1;
  }
  const std::vector<Run> runs = plan(arguments, datasets);
  std::printf("%zu runs, %zu at a time; results in %s\n", runs.size(), arguments.jobs,
              arguments.out.c_str());
  const std::vector<Finished> finished = run_all(runs, arguments);
  write_report(arguments, finished);
  return 0;
}
