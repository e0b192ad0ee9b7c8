// report_fixture_runner --out DIR [--cells N]: writes DIR/report.html with a synthetic N × N
// cell map (default 10,000 × 10,000: rooms of 100 cells, one-cell walls with doors, seeded
// clutter) and a 20,000-pose trajectory through it, for the browser's pan benchmark
// (tests/browser/pan_benchmark.mjs: frame times while panning).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "laserslam/io/atomic_file.h"
#include "laserslam/report/report_html.h"

namespace {

laserslam::ReportMap synthetic_map(int cells) {
  laserslam::ReportMap map;
  map.width_cells = cells;
  map.height_cells = cells;
  map.resolution_m = 0.05;
  map.cells.assign(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells), 8);
  std::mt19937 rng(7);
  // Free space as a filter leaves it (near 0, a few values), with sparse clutter.
  std::uniform_int_distribution<int> draw(0, 999);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      std::uint8_t& cell = map.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(cells) +
                                     static_cast<std::size_t>(x)];
      const bool wall = (x % 100 == 0 && y % 100 > 12) || (y % 100 == 0 && x % 100 > 12);
      if (wall) {
        cell = 250;
      } else if ((x / 100 + y / 100) % 7 == 3) {
        cell = laserslam::ReportMap::kUnknown;
      } else {
        const int r = draw(rng);
        cell = r < 2 ? 240 : (r < 60 ? 30 : 5);
      }
    }
  }
  return map;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out;
  int cells = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
    if (std::strcmp(argv[i], "--cells") == 0) cells = std::atoi(argv[i + 1]);
  }
  if (out.empty() || cells < 100) {
    std::fprintf(stderr, "usage: report_fixture_runner --out DIR [--cells N >= 100]\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  laserslam::RunReport run;
  run.title = "pan benchmark: " + std::to_string(cells) + " x " + std::to_string(cells) + " cells";
  run.command = "bench";
  run.map = synthetic_map(cells);
  laserslam::Trajectory path;
  const double side_m = cells * 0.05;
  for (int i = 0; i < 20000; ++i) {
    const double s = i / 20000.0;
    path.push_back({0.1 * i, laserslam::Pose2(side_m * (0.1 + 0.8 * s),
                                              side_m * (0.5 + 0.3 * std::sin(12.0 * s)), 0.0)});
  }
  run.trajectories.push_back({"estimate", laserslam::TrajectoryRole::kEstimate, path});
  run.metrics.set("cells", static_cast<std::int64_t>(cells) * cells);
  laserslam::prepare_output_directory(out);
  laserslam::write_report_html(out, run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %.1f MB in %.1f s\n", (out / "report.html").c_str(),
              static_cast<double>(std::filesystem::file_size(out / "report.html")) / 1e6, seconds);
  return 0;
}
