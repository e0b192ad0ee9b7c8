#include "laserslam/pipelines/helmet/headslam_demo.h"

#include <optional>
#include <sstream>

#include "laserslam/common/error.h"
#include "laserslam/common/validate.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/pipelines/helmet/headslam_outputs.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/helmet/time_limited_source.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

constexpr const char* kScenario = "corridor-open";
// The helmet paper's maximum marker error in its corridor with open doors (ideal odometry).
constexpr double kPaperMaxErrorM = 12.0;

struct DemoRun {
  HeadSlamOptions options;
  HeadSlamResult result;
  MarkerErrorReport markers;
  ScenarioRun scenario;
};

ScenarioRun demo_scenario(const HeadSlamDemoOptions& options) {
  ScenarioOptions scenario = scenario_defaults(kScenario);
  scenario.seed = options.seed;
  return make_scenario(scenario);
}

DemoRun run(HeadSlamOptions settings, const HeadSlamDemoOptions& options, std::size_t scans_before,
            std::size_t scans_total, const ProgressCallback& progress) {
  DemoRun demo;
  demo.scenario = demo_scenario(options);
  const ScenarioOptions& scenario = demo.scenario.options;
  // The projection knows the helmet's geometry, as the wearer would measure it.
  settings.projection.laser_height_m = scenario.walker.head_height_m + scenario.laser_mount.z_m;
  settings.projection.ceiling_height_m = scenario.ceiling_height_m;
  settings.slam.seed = options.seed;
  if (options.particles > 0) settings.slam.particles = options.particles;
  demo.options = settings;
  const ProgressCallback forward = [&](const ProgressUpdate& update) {
    if (progress) progress({scans_before + update.done, scans_total, -1.0});
  };
  std::vector<ReferenceMarker> markers = demo.scenario.markers;
  if (options.max_duration_s > 0.0) {
    const double end_s = demo.scenario.simulation->start_time_s() + options.max_duration_s;
    TimeLimitedSource limited(*demo.scenario.simulation, end_s);
    demo.result = run_headslam({&limited}, settings, forward);
    std::erase_if(markers, [&](const ReferenceMarker& m) { return m.timestamp_s > end_s - 0.5; });
  } else {
    demo.result = run_headslam({demo.scenario.simulation.get()}, settings, forward);
  }
  demo.scenario.markers = markers;
  demo.markers = evaluate_headslam_markers(demo.result, markers, "markers");
  return demo;
}

}  // namespace

void HeadSlamDemoOptions::validate() const {
  require_non_negative(max_duration_s, "max_duration_s");
  require(particles <= 10000, "particles", "must be at most 10000");
}

namespace {

// What was run and the table of both settings' marker errors beside the paper's figure.
std::string demo_summary(const DemoRun& ours, const std::optional<DemoRun>& paper,
                         const HeadSlamDemoOptions& options) {
  const Metrics& m = ours.result.metrics;
  std::ostringstream md;
  md << "# laserslam demo: helmet SLAM on a simulated walk\n\n"
     << "A person wearing a helmet with a Hokuyo URG-04LX (4 m, 240°) and an IMU walks "
     << format_fixed(path_length_m(ours.result.truth), 1)
     << " m along the L-shaped corridor of a 40 × 17 m office floor (14 offices, doors open) "
        "past "
     << ours.markers.markers.size() << " surveyed floor markers (simulator scenario `" << kScenario
     << "`, seed " << options.seed
     << "). laserslam projects every scan to the horizontal plane with the IMU attitude, drops "
        "floor and ceiling hits, counts steps for odometry and runs its particle filter ("
     << ours.options.slam.particles << " particles).\n\n"
     << "| settings | max marker error (m) | mean (m) | final (m) | wall time (s) |\n"
     << "|---|---|---|---|---|\n"
     << "| laserslam's defaults (`configs/headslam.yaml`) | "
     << format_fixed(ours.markers.max_error_m) << " | " << format_fixed(ours.markers.mean_error_m)
     << " | " << format_fixed(ours.markers.final_error_m) << " | "
     << format_fixed(m.number("wall_time_s"), 1) << " |\n";
  if (paper) {
    md << "| the helmet paper's settings (`configs/headslam-paper.yaml`, "
       << paper->options.slam.particles << " particles) | "
       << format_fixed(paper->markers.max_error_m) << " | "
       << format_fixed(paper->markers.mean_error_m) << " | "
       << format_fixed(paper->markers.final_error_m) << " | "
       << format_fixed(paper->result.metrics.number("wall_time_s"), 1) << " |\n";
  }
  md << "| the helmet paper's published result (its corridor, doors open) | about "
     << format_fixed(kPaperMaxErrorM, 0) << " | | | |\n\n";
  return md.str();
}

// The maps, the plots and the files, and how to get the same from files.
std::string demo_pictures_and_files(bool with_paper) {
  std::ostringstream md;
  md << "The map with laserslam's defaults (red: estimate, green: truth, blue: step odometry, "
        "orange: markers):\n\n![map](map.png)\n\n";
  if (with_paper) {
    md << "With the paper's settings (GMapping's matcher pulls the pose back along the "
          "featureless corridor, the map shrinks):\n\n"
          "![map, paper's settings](map_paper_settings.png)\n\n";
  }
  md << "![error at each marker](marker_errors.png)\n\n![error over time](position_error.png)"
        "\n\n"
     << "Files: `map.pgm` + `map.yaml` (ROS map_server), `map.png`, `trajectory.tum` (estimate), "
        "`truth.tum`, `odometry.tum`, `markers.csv` (error at each marker), `metrics.json`.\n\n"
     << "The same from files:\n\n```sh\nlaserslam sim --scenario " << kScenario
     << " --out walk\nlaserslam headslam --log walk/laser.log --imu walk/imu.log --markers "
        "walk/markers.txt --out slam\n```\n\n"
     << "All the paper's experiments: `laserslam experiment headslam --out report` "
        "(docs/helmet.md).\n";
  return md.str();
}

void set_demo_metrics(Metrics& m, const std::optional<DemoRun>& paper,
                      const HeadSlamDemoOptions& options) {
  m.set("scenario", kScenario);
  m.set("seed", static_cast<std::size_t>(options.seed));
  m.set("settings", "laserslam");
  m.set("paper_reported_max_marker_error_m", kPaperMaxErrorM);
  if (paper) {
    for (const char* key : {"max_marker_error_m", "mean_marker_error_m", "final_marker_error_m",
                            "cumulative_marker_error_m", "wall_time_s"}) {
      m.set(std::string("paper_settings_") + key, paper->result.metrics.number(key));
    }
  }
}

}  // namespace

Metrics run_headslam_demo(const std::filesystem::path& directory,
                          const HeadSlamDemoOptions& options, const ProgressCallback& progress) {
  options.validate();
  const std::size_t scans = demo_scenario(options).simulation->setup().scan_times_s.size();
  const std::size_t runs = options.compare_paper ? 2 : 1;
  DemoRun ours = run(headslam_laserslam_options(), options, 0, runs * scans, progress);
  std::optional<DemoRun> paper;
  if (options.compare_paper) {
    paper = run(headslam_paper_options(), options, scans, runs * scans, progress);
  }
  if (ours.markers.markers.empty()) {
    throw ConfigError("max_duration_s", "the walk is too short to pass a marker");
  }
  Metrics& m = ours.result.metrics;
  set_demo_metrics(m, paper, options);
  const std::string report =
      demo_summary(ours, paper, options) + demo_pictures_and_files(paper.has_value());
  write_headslam_outputs(directory, ours.result, ours.options, ours.markers);
  if (paper) {
    write_png(directory / "map_paper_settings.png",
              headslam_map_image(paper->result, paper->options, paper->scenario.markers));
  }
  write_file_atomically(directory / "report.md", report);
  return m;
}

}  // namespace laserslam
