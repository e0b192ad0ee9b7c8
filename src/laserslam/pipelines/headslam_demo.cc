#include "laserslam/pipelines/headslam_demo.h"

#include <cstdio>
#include <sstream>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/image_file.h"
#include "laserslam/pipelines/headslam_outputs.h"
#include "laserslam/pipelines/headslam_presets.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

constexpr const char* kScenario = "corridor-open";

struct DemoRun {
  HeadSlamOptions options;
  HeadSlamResult result;
  MarkerErrorReport markers;
  ScenarioRun scenario;
};

DemoRun run(HeadSlamOptions options, std::size_t scans_before, std::size_t scans_total,
            const ProgressCallback& progress) {
  DemoRun demo;
  ScenarioOptions scenario = scenario_defaults(kScenario);
  demo.scenario = make_scenario(scenario);
  options.projection.laser_height_m = scenario.walker.head_height_m + scenario.laser_mount.z_m;
  options.projection.ceiling_height_m = scenario.ceiling_height_m;
  demo.options = options;
  const ProgressCallback forward = [&](const ProgressUpdate& update) {
    if (progress) progress({scans_before + update.done, scans_total, -1.0});
  };
  demo.result = run_headslam({demo.scenario.simulation.get()}, options, forward);
  demo.markers = evaluate_headslam_markers(demo.result, demo.scenario.markers, "markers");
  return demo;
}

std::string fixed(double value, int decimals = 2) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

}  // namespace

Metrics run_headslam_demo(const std::filesystem::path& directory,
                          const ProgressCallback& progress) {
  const std::size_t scans =
      make_scenario(scenario_defaults(kScenario)).simulation->setup().scan_times_s.size();
  DemoRun ours = run(headslam_laserslam_options(), 0, 2 * scans, progress);
  DemoRun paper = run(headslam_paper_options(), scans, 2 * scans, progress);

  Metrics& m = ours.result.metrics;
  m.set("scenario", kScenario);
  m.set("settings", "laserslam");
  for (const char* key : {"max_marker_error_m", "mean_marker_error_m", "final_marker_error_m",
                          "cumulative_marker_error_m", "wall_time_s"}) {
    m.set(std::string("paper_settings_") + key, paper.result.metrics.number(key));
  }
  write_headslam_outputs(directory, ours.result, ours.options, ours.markers);
  std::vector<ReferenceMarker> surveyed = ours.scenario.markers;
  write_png(directory / "map_paper_settings.png",
            headslam_map_image(paper.result, paper.options, surveyed));

  std::ostringstream md;
  md << "# laserslam demo: helmet SLAM on a simulated walk\n\n"
     << "A person wearing a helmet with a Hokuyo URG-04LX (4 m, 240°) and an IMU walks "
     << fixed(ours.scenario.path_length_m, 1)
     << " m along the L-shaped corridor of a 40 × 17 m office floor (14 offices, doors open) "
        "past 16 surveyed floor markers (simulator scenario `"
     << kScenario
     << "`, seed 1). laserslam projects every scan to the horizontal plane with the "
        "IMU attitude, drops floor and ceiling hits, counts steps for odometry and runs its "
        "particle filter.\n\n"
     << "| settings | max marker error (m) | mean (m) | final (m) | wall time (s) |\n"
     << "|---|---|---|---|---|\n"
     << "| laserslam's defaults (`configs/headslam-laserslam.yaml`) | "
     << fixed(ours.markers.max_error_m) << " | " << fixed(ours.markers.mean_error_m) << " | "
     << fixed(ours.markers.final_error_m) << " | " << fixed(m.number("wall_time_s"), 1) << " |\n"
     << "| the helmet paper's (`configs/headslam.yaml`) | " << fixed(paper.markers.max_error_m)
     << " | " << fixed(paper.markers.mean_error_m) << " | " << fixed(paper.markers.final_error_m)
     << " | " << fixed(paper.result.metrics.number("wall_time_s"), 1) << " |\n\n"
     << "The map with laserslam's defaults (red: estimate, green: truth, blue: step odometry, "
        "orange: markers):\n\n![map](map.png)\n\n"
     << "With the paper's settings (GMapping's matcher pulls the pose back along the corridor, "
        "the map shrinks):\n\n![map, paper's settings](map_paper_settings.png)\n\n"
     << "![error at each marker](marker_errors.png)\n\n![error over time](position_error.png)\n\n"
     << "Files: `map.pgm` + `map.yaml` (ROS map_server), `map.png`, `trajectory.tum` (estimate), "
        "`truth.tum`, `odometry.tum`, `markers.csv`, `metrics.json`.\n\n"
     << "The same from files:\n\n```sh\nlaserslam sim --scenario " << kScenario
     << " --out walk\nlaserslam headslam --log walk/laser.log --imu walk/imu.log --markers "
        "walk/markers.txt --preset laserslam --out slam\n```\n\n"
     << "All the paper's experiments: `laserslam experiment headslam --out report` "
        "(docs/helmet.md).\n";
  write_file_atomically(directory / "report.md", md.str());
  return m;
}

}  // namespace laserslam
