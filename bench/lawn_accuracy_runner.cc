// Lawn accuracy sweep: the thesis's two experiments (table by level 2D mapping, flower bed by
// 2D mapping with 3D perception) on the simulator's `lawn` scenario over many seeds, at GPS
// noise 2, 5, 20 and 50 cm, with and without refining the station poses by matching level
// scans, plus the moved-bed second pass. --gps picks the noise levels (m, comma-separated). Prints
// report.md (mean and worst per setting) and writes it with the PNGs and metrics.json to the output
// folder.
//
//   lawn_accuracy_runner [--seeds N] [--out DIR] [--gps 0.02,0.5]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "laserslam/io/atomic_file.h"
#include "laserslam/pipelines/lawn/lawn_experiment.h"

int main(int argc, char** argv) {
  laserslam::LawnExperimentOptions options;
  options.seeds = 10;
  options.gps_noise_m = {0.02, 0.05, 0.20, 0.50};
  std::string out = "lawn_accuracy";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seeds" && i + 1 < argc) {
      options.seeds = std::atoi(argv[++i]);
    } else if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--gps" && i + 1 < argc) {
      options.gps_noise_m.clear();
      for (char* p = argv[++i]; *p != '\0';) {
        char* end = nullptr;
        options.gps_noise_m.push_back(std::strtod(p, &end));
        if (end == p) break;
        p = *end == ',' ? end + 1 : end;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--seeds N] [--out DIR] [--gps 0.02,0.05,...]\n", argv[0]);
      return 2;
    }
  }
  try {
    const laserslam::LawnExperimentResult result = laserslam::run_lawn_experiment(options);
    laserslam::prepare_output_directory(out);
    laserslam::write_lawn_experiment(out, result);
    std::printf("%s\nwall time %.1f s (rough: shared machine)\n", result.report_markdown.c_str(),
                result.metrics.number("wall_time_s"));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lawn_accuracy_runner: %s\n", e.what());
    return 1;
  }
  return 0;
}
