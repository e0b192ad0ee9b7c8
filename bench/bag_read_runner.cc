// bag_read_runner [BAG...]: reading throughput of the ROS bag reader (decompression, message
// decoding, odometry interpolation) on the real bags of ../shared/datasets (all bz2), or on the
// bags given. Prints wall and CPU time, messages/s, scans/s and MB/s (per CPU second) per bag,
// and the peak RSS of the process.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/io/bag_reader.h"

namespace {

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> bags;
  for (int i = 1; i < argc; ++i) bags.emplace_back(argv[i]);
  if (bags.empty()) {
    const std::filesystem::path datasets = LASERSLAM_DATASETS_DIR;
    if (std::filesystem::is_directory(datasets)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(datasets)) {
        if (entry.path().string().ends_with(".clf2bag.bag")) bags.push_back(entry.path());
      }
    }
    std::sort(bags.begin(), bags.end());
  }
  if (bags.empty()) {
    std::fprintf(stderr, "bag_read_runner: no bags given and none in %s\n", LASERSLAM_DATASETS_DIR);
    return 1;
  }
  std::printf("%-34s %7s %9s %7s %7s %7s %11s %9s %6s\n", "bag", "MB", "messages", "scans",
              "wall_s", "cpu_s", "messages/s", "scans/s", "MB/s");
  for (const auto& path : bags) {
    try {
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      laserslam::BagReader reader(path.string());
      std::size_t messages = 0;
      std::size_t scans = 0;
      while (auto measurement = reader.next()) {
        ++messages;
        scans += std::holds_alternative<laserslam::LaserScan>(*measurement) ? 1U : 0U;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double cpu_seconds =
          static_cast<double>(std::clock() - cpu_start) / static_cast<double>(CLOCKS_PER_SEC);
      const double megabytes = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
      // Rates per CPU second: on a shared machine the wall time also counts other work.
      std::printf("%-34s %7.2f %9zu %7zu %7.3f %7.3f %11.0f %9.0f %6.1f\n",
                  path.filename().string().c_str(), megabytes, messages, scans, seconds,
                  cpu_seconds, static_cast<double>(messages) / cpu_seconds,
                  static_cast<double>(scans) / cpu_seconds, megabytes / cpu_seconds);
    } catch (const std::exception& error) {
      std::printf("%-34s error: %s\n", path.filename().string().c_str(), error.what());
    }
  }
  std::printf("peak RSS: %.1f MiB\n", static_cast<double>(peak_rss_kib()) / 1024.0);
  return 0;
}
