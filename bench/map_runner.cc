// Maps whole logs at their logged poses and prints beams, cells updated, wall and CPU time and
// peak memory. Usage: map_runner [LOG ...]  (default: the Intel logs in ../shared/datasets).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/slam/map_job.h"

namespace {

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

long peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> logs(argv + 1, argv + argc);
  if (logs.empty()) {
    const std::filesystem::path datasets = LASERSLAM_DATASETS_DIR;
    logs = {(datasets / "intel/intel-corrected.log.gz").string(),
            (datasets / "intel/intel.raw.clf.gz").string()};
  }
  std::printf("%-28s %8s %10s %12s %9s %9s %10s %8s\n", "log", "scans", "beams", "cells", "wall_s",
              "cpu_s", "Mcells/s", "rss_MiB");
  for (const auto& log : logs) {
    if (!std::filesystem::exists(log)) {
      std::printf("%-28s (missing, skipped)\n", std::filesystem::path(log).filename().c_str());
      continue;
    }
    auto source = laserslam::open_log(log);
    const laserslam::MapJobOptions options;
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    const auto result = laserslam::run_map_job(*source, options);
    const double cpu_s = cpu_seconds() - cpu_start;
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const auto& mapper = result.mapper;
    std::printf("%-28s %8zu %10zu %12zu %9.3f %9.3f %10.1f %8ld\n",
                std::filesystem::path(log).filename().c_str(), mapper.scans_inserted(),
                mapper.beams_inserted(), mapper.cells_updated(), wall_s, cpu_s,
                static_cast<double>(mapper.cells_updated()) / cpu_s / 1e6, peak_rss_mib());
  }
  return 0;
}
