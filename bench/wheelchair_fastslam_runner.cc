// FastSLAM on the simulated wheelchair-outdoor loop (150 m around an urban block): trajectory and
// landmark-map errors against the simulator's truth, next to raw odometry, for both data
// associations and both proposals, over several seeds, with the scenario's odometry and with a
// noisier one. Usage: wheelchair_fastslam_runner [seeds (default 5)] [particles (default 100)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "laserslam/io/options_yaml.h"
#include "laserslam/pipelines/wheelchair/fastslam_job.h"
#include "laserslam/pipelines/wheelchair/landmark_truth.h"
#include "laserslam/sim/scenarios.h"

using namespace laserslam;

namespace {

struct Summary {
  std::vector<double> slam, odometry, landmarks, ratio, time_ms;
  void add(const Metrics& m) {
    slam.push_back(m.number("trajectory_rmse_m"));
    odometry.push_back(m.number("odometry_rmse_m"));
    landmarks.push_back(m.number("landmark_rmse_m"));
    ratio.push_back(m.number("odometry_rmse_m") / m.number("trajectory_rmse_m"));
    time_ms.push_back(m.number("time_per_scan_ms"));
  }
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double worst(const std::vector<double>& v, bool largest = true) {
  double w = v.empty() ? 0.0 : v.front();
  for (const double x : v) w = largest ? std::max(w, x) : std::min(w, x);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int particles = argc > 2 ? std::atoi(argv[2]) : 100;
  struct Setting {
    const char* name;
    FastSlamAssociation association;
    bool fastslam2;
  };
  const std::vector<Setting> settings = {
      {"1.0 location", FastSlamAssociation::kLocation, false},
      {"1.0 max-likelihood", FastSlamAssociation::kMaximumLikelihood, false},
      {"2.0 location", FastSlamAssociation::kLocation, true},
      {"2.0 max-likelihood", FastSlamAssociation::kMaximumLikelihood, true},
  };
  for (const bool noisy : {false, true}) {
    std::printf("\nwheelchair-outdoor, %s odometry, %d particles, %d seeds\n",
                noisy ? "noisy (2 % scale, 3 % turn scale, 2x noise)" : "scenario", particles,
                seeds);
    std::printf("%-20s %12s %12s %12s %12s %10s %10s\n", "setting", "slam_rmse_m", "max_slam_m",
                "odom_rmse_m", "ratio_min", "lm_rmse_m", "ms/scan");
    for (const Setting& setting : settings) {
      Summary summary;
      for (int seed = 1; seed <= seeds; ++seed) {
        ScenarioOptions scenario = scenario_defaults("wheelchair-outdoor");
        scenario.seed = static_cast<std::uint64_t>(seed);
        if (noisy) {
          scenario.odometry.translation_scale_error = 0.02;
          scenario.odometry.rotation_scale_error = 0.03;
          scenario.odometry.translation_noise_m_per_sqrt_m = 0.02;
          scenario.odometry.rotation_noise_rad_per_sqrt_m = 0.01;
          scenario.odometry.rotation_noise_rad_per_sqrt_rad = 0.04;
        }
        ScenarioRun run = make_scenario(scenario);
        const auto truth = landmark_truth(run.world->world(), scenario.laser_mount.z_m);
        FastSlamJobOptions options;
        options.fastslam.particles = particles;
        options.fastslam.seed = static_cast<std::uint64_t>(seed);
        options.fastslam.association = setting.association;
        options.fastslam.fastslam2 = setting.fastslam2;
        const FastSlamJobResult result = run_fastslam_job(*run.simulation, options, &truth);
        summary.add(result.metrics);
      }
      std::printf("%-20s %12.3f %12.3f %12.3f %12.1f %10.3f %10.2f\n", setting.name,
                  mean(summary.slam), worst(summary.slam), mean(summary.odometry),
                  worst(summary.ratio, false), mean(summary.landmarks), mean(summary.time_ms));
      std::fflush(stdout);
    }
  }
  return 0;
}
