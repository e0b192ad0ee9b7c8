#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/io/metrics.h"

// The robustness suite's plan and results (bench/robustness_runner.cc) and its report.
namespace laserslam::bench {

namespace fs = std::filesystem;

// The bounds a noisy run must meet (issue 13): ATE <= 0.15 m and <= odometry ATE / 5.
constexpr double kAteBoundM = 0.15;
constexpr double kOdometryRatio = 5.0;

struct Arguments {
  fs::path out = "out/robustness";
  std::size_t jobs = 2;
  std::vector<std::string> groups = {"noisy", "raw", "particles"};
  std::vector<std::string> methods = {"graph", "filter"};
  std::vector<std::string> logs;  // empty: all
  std::vector<int> noise_seeds = {1, 2, 3};
  std::vector<std::string> levels = {"default", "strong"};
  std::vector<std::uint64_t> filter_seeds = {1, 2, 3, 4, 5, 6, 7, 8};
  std::vector<std::size_t> particle_counts = {1, 10, 30, 100};
  std::vector<std::string> particle_logs = {"aces", "csail", "fhw", "intel"};
  std::vector<std::string> sets;
};

// One `slam` run and how to judge it.
struct Run {
  std::string id;
  std::string group;  // noisy, raw, particles
  std::string log_name;
  std::string level;
  int noise_seed = 0;
  std::string method;
  std::size_t particles = 30;
  std::uint64_t filter_seed = 1;
  fs::path log;
  fs::path reference;        // TUM, noisy runs
  fs::path relations;        // raw runs
  fs::path reference_image;  // the corrected log's own map picture, when it ships one
};

struct Finished {
  Run run;
  laserslam::Metrics outcome;
  double cpu_s = 0.0;
  double rss_mib = 0.0;
  std::string error;
};

// report.md (tables per group) and metrics.json (every run's figures, keyed by its id, and the
// summary) in arguments.out.
void write_report(const Arguments& arguments, const std::vector<Finished>& finished);

}  // namespace laserslam::bench
