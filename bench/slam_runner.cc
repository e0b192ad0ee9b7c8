// slam_runner [--particles N] [--threads T] [--set key=value ...] [NAME...]: `laserslam slam`
// with its default options (or these overrides, keys as in configs/slam.yaml)
// on the full real logs of ../shared/datasets that carry raw odometry and relations whose
// timestamps match (MIT CSAIL, ACES, Intel; see SOURCES.md there), scored with the relation-based
// error of Kümmerle et al. 2009. Prints, per log, the error of the filter's best particle alone
// and after the pose-graph refinement, beside the published figures, plus wall time, scans/s and
// CPU time (user + sys) and peak RSS. Each log runs in a child process so that its peak RSS and
// CPU time are its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/eval/eval_job.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/slam_job.h"

namespace {

struct Benchmark {
  const char* name;
  const char* log;        // relative to the datasets folder
  const char* relations;  // idem
  // Kümmerle et al. 2009, Table I (absolute translational error in m, rotational in deg, mean):
  // RBPF (GMapping, 50 particles) and graph mapping. From memory of the paper; the issue quotes
  // the same RBPF figures.
  double rbpf_m, rbpf_deg, graph_m, graph_deg;
  double cartographer_m;   // Hess et al. 2016, Table II (same metric)
  double gmapping_here_m;  // OpenSLAM GMapping, 30 particles, on these files (issue 3)
  double gmapping_here_s;  // its wall time on this kind of machine, one core (issue 3)
};

constexpr Benchmark kBenchmarks[] = {
    {"csail", "csail/mit-csail.clf.gz", "csail/mit-csail.relations", 0.049, 0.6, 0.004, 0.05,
     0.0319, 0.0510, 72.6},
    {"aces", "aces/aces.raw.clf.gz", "aces/aces.relations", 0.060, 1.2, 0.044, 0.4, 0.0375, 0.0749,
     44.2},
    {"intel", "intel/intel.raw.clf.gz", "intel/intel.exact.relations", 0.070, 3.0, 0.031, 1.3,
     0.0229, 0.0469, 79.6},
};

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

double cpu_s() {  // user + sys of this process, all threads
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

laserslam::RelationErrorReport score(const std::filesystem::path& directory,
                                     const laserslam::Trajectory& trajectory,
                                     const std::filesystem::path& relations) {
  const std::filesystem::path file = directory / "trajectory.tum";
  laserslam::write_tum(file, trajectory);
  laserslam::EvalJobOptions options;
  options.relations.skip_missing = true;
  return *laserslam::run_eval_job({file, relations, {}}, options).relations;
}

int run_one(const Benchmark& benchmark, const std::filesystem::path& datasets,
            std::size_t particles, std::size_t threads, const std::vector<std::string>& sets) {
  const std::filesystem::path log = datasets / benchmark.log;
  const std::filesystem::path relations = datasets / benchmark.relations;
  if (!std::filesystem::exists(log) || !std::filesystem::exists(relations)) {
    std::printf("%-6s missing %s\n", benchmark.name, log.c_str());
    return 0;
  }
  laserslam::SlamJobOptions options;
  options.slam.particles = particles;
  options.slam.threads = threads;
  for (const std::string& assignment : sets) laserslam::set_option(options, assignment);
  const laserslam::SourceOpener open = [&log] { return laserslam::open_log(log.string()); };
  const auto start = std::chrono::steady_clock::now();
  const laserslam::SlamJobResult result = laserslam::run_slam_job(open, options);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("slam_runner_" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const auto filter = score(directory, result.filter_trajectory, relations);
  const auto refined = score(directory, result.trajectory, relations);
  std::filesystem::remove_all(directory);
  std::printf(
      "%-6s %3zu %6zu %5zu  %6.4f±%6.4f %5.2f  %6.4f±%6.4f %5.2f  %6.4f %5.1f  %6.4f %5.2f  %6.4f  "
      "%6.4f %5.1f  %7.1f %6.1f %6.1f %6.1f %5zu %5.1f\n",
      benchmark.name, particles, result.statistics.scans, refined.errors.size(),
      filter.translation_m.mean, filter.translation_m.standard_deviation, filter.rotation_deg.mean,
      refined.translation_m.mean, refined.translation_m.standard_deviation,
      refined.rotation_deg.mean, benchmark.rbpf_m, benchmark.rbpf_deg, benchmark.graph_m,
      benchmark.graph_deg, benchmark.cartographer_m, benchmark.gmapping_here_m,
      benchmark.gmapping_here_s, wall_s, result.metrics.number("filter_time_s"), cpu_s(),
      static_cast<double>(result.statistics.scans) / wall_s, result.statistics.updates,
      peak_rss_mib());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t particles = 30;
  std::size_t threads = 0;
  std::vector<std::string> names;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--set" && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else if ((argument == "--particles" || argument == "--threads") && i + 1 < argc) {
      (argument == "--particles" ? particles : threads) = std::strtoul(argv[++i], nullptr, 10);
    } else {
      names.push_back(argument);
    }
  }
  const std::filesystem::path datasets = LASERSLAM_DATASETS_DIR;
  std::printf(
      "relation error (Kuemmerle et al. 2009): abs translational mean±std m, rotational mean deg;\n"
      "filter = best particle alone, refined = after the pose-graph back end (the default "
      "output);\n"
      "published: RBPF and graph mapping (Kuemmerle 2009, Table I), Cartographer (Hess 2016);\n"
      "GM-here: OpenSLAM GMapping 30 particles on these files and its one-core wall time (issue "
      "3)\n");
  std::printf(
      "%-6s %3s %6s %5s  %-13s %5s  %-13s %5s  %-12s  %-12s  %6s  %-12s  %7s %6s %6s %6s %5s "
      "%5s\n",
      "log", "N", "scans", "rels", "filter m", "deg", "refined m", "deg", "RBPF m deg",
      "graph m deg", "carto", "GM-here m s", "wall_s", "filt_s", "cpu_s", "scan/s", "upd",
      "RSSMiB");
  for (const Benchmark& benchmark : kBenchmarks) {
    if (!names.empty() && std::find(names.begin(), names.end(), benchmark.name) == names.end())
      continue;
    std::fflush(stdout);  // or the child inherits the buffered header
    const pid_t child = ::fork();
    if (child == 0) {
      int code = 1;
      try {
        code = run_one(benchmark, datasets, particles, threads, sets);
      } catch (const std::exception& error) {
        std::printf("%-6s error: %s\n", benchmark.name, error.what());
      }
      std::fflush(stdout);
      ::_exit(code);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::printf("%-6s failed (status %d)\n", benchmark.name, status);
    }
  }
  return 0;
}
