#include "laserslam/pipelines/lawn/lawn_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/number_format.h"
#include "laserslam/perception/lawn_map_output.h"
#include "laserslam/pipelines/lawn/lawn_truth.h"
#include "laserslam/pipelines/outputs/job_reports.h"
#include "laserslam/pipelines/outputs/parallel_runs.h"
#include "laserslam/report/report_html.h"
#include "laserslam/sim/scenarios.h"
#include "laserslam/sim/simulation.h"

namespace laserslam {
namespace {

// The objects of the lawn scenario (sim/worlds.h) and the thesis's measurements of them (mm).
constexpr double kTableLengthMm = 1050.0;
constexpr double kTableWidthMm = 350.0;
constexpr double kBedLengthMm = 2280.0;
constexpr double kBedWidthMm = 1030.0;
constexpr double kThesisTableLengthMm = 1043.0;
constexpr double kThesisTableWidthMm = 350.0;
constexpr double kThesisBedLengthMm = 2265.0;
constexpr double kThesisBedWidthMm = 1014.0;
// An object counts as the table (bed) when its centre lies this close to the true one.
constexpr double kMatchRadiusM = 0.6;

struct Truth {
  Eigen::Vector2d center;
  double length_mm;
  double width_mm;
};

// Where the table and the bed stand (the scenario's places).
struct Placement {
  Eigen::Vector3d table;  // x, y, yaw_deg
  Eigen::Vector3d bed;
};

ScenarioOptions lawn_scenario(std::uint64_t seed, double gps_noise_m, double range_noise_m) {
  ScenarioOptions o = scenario_defaults("lawn");
  o.seed = seed;
  o.gps.vertical_noise_m *= gps_noise_m / o.gps.horizontal_noise_m;
  o.gps.horizontal_noise_m = gps_noise_m;
  o.laser.range_noise_m = range_noise_m;
  return o;
}

// The job's rig and GPS set up as the scenario's mower carries them.
LawnJobOptions job_for(const ScenarioOptions& o, LawnJobOptions job) {
  if (o.laser_mount.roll_deg != 0.0 || o.laser_mount.pitch_deg != 0.0 ||
      o.laser_mount.yaw_deg != 0.0) {
    throw ConfigError("laser_mount", "the lawn experiment expects an upright laser mount");
  }
  job.rig.gimbal_position_m = {o.laser_mount.x_m, o.laser_mount.y_m, o.laser_mount.z_m};
  job.rig.laser_offset_m = {0.0, 0.0, 0.0};
  job.poses.gps_antenna_m = {o.gps_mount.x_m, o.gps_mount.y_m, o.gps_mount.z_m};
  job.poses.origin_lat_lon_alt = {o.gps.origin_latitude_deg, o.gps.origin_longitude_deg,
                                  o.gps.origin_altitude_m};
  return job;
}

// The logs of one simulated run and where the mower truly stood at each scan.
struct Simulated {
  LawnInput input;
  std::vector<Eigen::Vector2d> true_positions;  // per scan of the input
};

Simulated simulate(const ScenarioOptions& o) {
  ScenarioRun run = make_scenario(o);
  Simulated out{collect_lawn_input(*run.simulation), {}};
  const std::vector<ScanTruth>& truth = run.simulation->scan_truth();
  std::size_t k = 0;
  for (const LawnScan& scan : out.input.scans) {
    while (k + 1 < truth.size() && truth[k].timestamp_s < scan.scan.timestamp_s - 1e-9) ++k;
    out.true_positions.push_back(truth[k].base_pose.translation().head<2>());
  }
  return out;
}

StationPoseError station_errors(const LawnJobResult& result, const Simulated& simulated) {
  std::vector<Eigen::Vector2d> estimated;
  std::vector<Eigen::Vector2d> truth;
  for (const LawnStation& station : result.stations) {
    estimated.push_back(station.map_from_body.translation().head<2>());
    truth.push_back(simulated.true_positions[station.first_scan]);
  }
  return station_pose_error(estimated, truth);
}

// Station errors over the seeds of one setting: mean of the per-run rms, worst station.
struct StationStats {
  double rms_mean_mm = 0.0;
  double worst_mm = 0.0;
  int runs = 0;
  void add(const StationPoseError& e) {
    rms_mean_mm += (1000.0 * e.rms_m - rms_mean_mm) / ++runs;
    worst_mm = std::max(worst_mm, 1000.0 * e.worst_m);
  }
};

Measured measure(const LawnJobResult& result, LawnLayer layer, const Truth& truth) {
  Measured measured;
  const LawnObject* object = nearest_object(result.objects, layer, truth.center, kMatchRadiusM);
  if (object == nullptr) return measured;
  const OrientedRectangle& r = object->fitted.rectangle;
  measured.found = true;
  measured.length_mm = 1000.0 * r.length_m;
  measured.width_mm = 1000.0 * r.width_m;
  measured.center_error_mm = 1000.0 * (r.center_m - truth.center).norm();
  return measured;
}

// Any object (either layer) within the footprint's reach: "seen".
bool anything_at(const LawnJobResult& result, const Truth& truth) {
  for (const auto& object : result.objects) {
    if ((object.fitted.rectangle.center_m - truth.center).norm() < kMatchRadiusM) return true;
  }
  return false;
}

DimensionStats statistics(const std::vector<Measured>& runs, const Truth& truth) {
  DimensionStats stats;
  stats.runs = static_cast<int>(runs.size());
  double squares = 0.0;
  for (const auto& m : runs) {
    if (!m.found) continue;
    ++stats.found;
    stats.length_mean_mm += m.length_mm;
    stats.width_mean_mm += m.width_mm;
    stats.worst_error_mm = std::max({stats.worst_error_mm, std::abs(m.length_mm - truth.length_mm),
                                     std::abs(m.width_mm - truth.width_mm)});
    squares += m.center_error_mm * m.center_error_mm;
  }
  if (stats.found > 0) {
    stats.length_mean_mm /= stats.found;
    stats.width_mean_mm /= stats.found;
    stats.length_mean_error_mm = stats.length_mean_mm - truth.length_mm;
    stats.width_mean_error_mm = stats.width_mean_mm - truth.width_mm;
    stats.center_rms_error_mm = std::sqrt(squares / stats.found);
  }
  return stats;
}

std::string key_for(double gps_noise_m) {
  char text[32];
  std::snprintf(text, sizeof text, "gps_%gcm", 100.0 * gps_noise_m);
  return text;
}

std::string signed_mm(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f", value);
  return text;
}

void add_stats(Metrics& metrics, const std::string& prefix, const DimensionStats& s) {
  metrics.set(prefix + "_found_runs", s.found);
  metrics.set(prefix + "_length_mean_mm", s.length_mean_mm);
  metrics.set(prefix + "_width_mean_mm", s.width_mean_mm);
  metrics.set(prefix + "_length_mean_error_mm", s.length_mean_error_mm);
  metrics.set(prefix + "_width_mean_error_mm", s.width_mean_error_mm);
  metrics.set(prefix + "_worst_error_mm", s.worst_error_mm);
  metrics.set(prefix + "_center_rms_error_mm", s.center_rms_error_mm);
}

std::string stats_row(const std::string& label, const DimensionStats& s) {
  if (s.found == 0)
    return "| " + label + " | not found in " + std::to_string(s.runs) + " runs | | | |\n";
  return "| " + label + " | " + format_fixed(s.length_mean_mm, 1) + " × " +
         format_fixed(s.width_mean_mm, 1) + " | " + signed_mm(s.length_mean_error_mm) + " / " +
         signed_mm(s.width_mean_error_mm) + " | " + format_fixed(s.worst_error_mm, 1) + " | " +
         std::to_string(s.found) + "/" + std::to_string(s.runs) + " |\n";
}

RgbImage picture(const LawnJobResult& result) {
  std::vector<Eigen::Vector2d> stations;
  for (const auto& pose : result.trajectory) stations.push_back(pose.pose.translation());
  return render_lawn_map(result.layers, result.objects, stations).image;
}

std::size_t low_cells_in(const LawnJobResult& result, const Truth& truth, double yaw_rad) {
  const OrientedRectangle footprint = make_oriented_rectangle(
      truth.center, truth.length_mm / 1000.0, truth.width_mm / 1000.0, yaw_rad);
  const double r = result.layers.resolution_m();
  std::size_t count = 0;
  const Cell low = result.layers.cell_of(truth.center - Eigen::Vector2d::Constant(2.0));
  const Cell high = result.layers.cell_of(truth.center + Eigen::Vector2d::Constant(2.0));
  for (int y = low.y; y <= high.y; ++y) {
    for (int x = low.x; x <= high.x; ++x) {
      if (!footprint.contains(cell_center({x, y}, r))) continue;
      count += result.layers.layer({x, y}) == LawnLayer::kLowObject ? 1 : 0;
    }
  }
  return count;
}

}  // namespace

void LawnExperimentOptions::validate() const {
  require_in_range(seeds, 1, 1000, "seeds");
  require(!gps_noise_m.empty(), "gps_noise_m", "needs at least one noise level");
  for (const double g : gps_noise_m) require_in_range(g, 0.0, 10.0, "gps_noise_m");
  require_in_range(range_noise_m, 0.0, 1.0, "range_noise_m");
  validate_nested(job, "job");
}

namespace {

// Experiments 1 and 2 for one placement: rows of statistics per GPS noise level.
struct Row {
  double gps;
  DimensionStats table[2];   // level 2D mapping, without / with refinement
  DimensionStats bed[2];     // with 3D perception
  StationStats stations[2];  // of the level job
};

struct PlacementRun {
  std::vector<Row> rows;
  Measured first_table;
  Measured first_bed;
  int bed_seen_level_only = 0;
  int level_only_runs = 0;
};

// One seed at one GPS noise level: the level and the tilted job, without and (if asked) with
// refinement; pictures only when `keep_pictures`.
struct SeedRun {
  bool refined_ran = false;
  Measured table[2];
  Measured bed[2];
  StationPoseError stations[2];
  bool bed_seen_level_only = false;
  std::vector<std::pair<std::string, RgbImage>> images;
};

SeedRun run_seed(const LawnExperimentOptions& options, const Placement& place, double gps,
                 std::uint64_t seed, bool keep_pictures) {
  const Truth table{place.table.head<2>(), kTableLengthMm, kTableWidthMm};
  const Truth bed{place.bed.head<2>(), kBedLengthMm, kBedWidthMm};
  const ScenarioOptions scenario = lawn_scenario(seed, gps, options.range_noise_m);
  const Simulated simulated = simulate(scenario);
  SeedRun out;
  for (const int refine : {0, 1}) {
    if (refine == 1 && !options.refinement_runs) continue;
    LawnJobOptions job = job_for(scenario, options.job);
    job.refine_with_level_scans = refine == 1;
    job.use_tilted_scans = false;
    const LawnJobResult level = run_lawn_job(simulated.input, job);
    out.table[refine] = measure(level, LawnLayer::kObstacle, table);
    out.stations[refine] = station_errors(level, simulated);
    if (refine == 0) out.bed_seen_level_only = anything_at(level, bed);
    job.use_tilted_scans = true;
    const LawnJobResult tilted = run_lawn_job(simulated.input, job);
    out.bed[refine] = measure(tilted, LawnLayer::kLowObject, bed);
    out.refined_ran = refine == 1;
    if (keep_pictures) {
      const std::string tag = key_for(gps) + (refine == 1 ? "_refined" : "");
      out.images.emplace_back(tag + "_level.png", picture(level));
      out.images.emplace_back(tag + "_tilted.png", picture(tilted));
    }
  }
  return out;
}

// Every seed at every noise level, in parallel; the statistics are gathered in seed order, so
// they are the same for any thread count.
PlacementRun run_placement(const LawnExperimentOptions& options, const Placement& place,
                           LawnExperimentResult& result, const ProgressCallback& progress) {
  const auto seeds = static_cast<std::size_t>(options.seeds);
  const std::vector<double>& levels = options.gps_noise_m;
  std::vector<SeedRun> runs(levels.size() * seeds);
  run_in_parallel(
      runs.size(), options.threads,
      [&](std::size_t i) {
        const double gps = levels[i / seeds];
        const std::size_t k = i % seeds;
        const bool pictures = k == 0 && (gps == levels.front() || gps == levels.back());
        runs[i] = run_seed(options, place, gps, options.first_seed + k, pictures);
      },
      progress);
  const Truth table{place.table.head<2>(), kTableLengthMm, kTableWidthMm};
  const Truth bed{place.bed.head<2>(), kBedLengthMm, kBedWidthMm};
  PlacementRun out;
  for (std::size_t level = 0; level < levels.size(); ++level) {
    std::vector<Measured> tables[2];
    std::vector<Measured> beds[2];
    StationStats stations[2];
    for (std::size_t k = 0; k < seeds; ++k) {
      SeedRun& run = runs[level * seeds + k];
      for (int refine = 0; refine < (run.refined_ran ? 2 : 1); ++refine) {
        tables[refine].push_back(run.table[refine]);
        beds[refine].push_back(run.bed[refine]);
        stations[refine].add(run.stations[refine]);
      }
      ++out.level_only_runs;
      out.bed_seen_level_only += run.bed_seen_level_only ? 1 : 0;
      for (auto& image : run.images) result.images.push_back(std::move(image));
      if (k == 0 && level == 0) {
        out.first_table = run.table[0];
        out.first_bed = run.bed[0];
      }
    }
    out.rows.push_back({levels[level],
                        {statistics(tables[0], table), statistics(tables[1], table)},
                        {statistics(beds[0], bed), statistics(beds[1], bed)},
                        {stations[0], stations[1]}});
  }
  return out;
}

void add_placement_metrics(Metrics& metrics, const PlacementRun& run,
                           const LawnExperimentOptions& options) {
  for (const auto& row : run.rows) {
    const std::string key = key_for(row.gps);
    add_stats(metrics, key + "_table", row.table[0]);
    add_stats(metrics, key + "_bed", row.bed[0]);
    metrics.set(key + "_station_error_rms_mm", row.stations[0].rms_mean_mm);
    metrics.set(key + "_station_error_worst_mm", row.stations[0].worst_mm);
    if (options.refinement_runs) {
      add_stats(metrics, key + "_table_refined", row.table[1]);
      add_stats(metrics, key + "_bed_refined", row.bed[1]);
      metrics.set(key + "_refined_station_error_rms_mm", row.stations[1].rms_mean_mm);
      metrics.set(key + "_refined_station_error_worst_mm", row.stations[1].worst_mm);
    }
  }
  metrics.set("bed_seen_level_only_runs", run.bed_seen_level_only);
  metrics.set("level_only_runs", run.level_only_runs);
}

std::string size_or_not_found(const Measured& m) {
  return m.found ? format_fixed(m.length_mm, 1) + " × " + format_fixed(m.width_mm, 1)
                 : std::string("not found");
}

// Where the objects stand and the first seed's sizes beside the thesis's.
std::string placement_summary(const Placement& place, const PlacementRun& run,
                              const LawnExperimentOptions& options) {
  const auto at = [](const Eigen::Vector3d& p) {
    return "(" + format_fixed(p.x(), 2) + ", " + format_fixed(p.y(), 2) + ") m, " +
           format_fixed(p.z(), 0) + "°";
  };
  std::ostringstream report;
  report << "## The scenario as shipped\n\nTable at " << at(place.table) << "; flower bed at "
         << at(place.bed) << " (every face of both is seen by some scan point).\n\n"
         << "### Our measurement beside the thesis's (first seed, GPS "
         << format_fixed(100.0 * options.gps_noise_m.front(), 0) << " cm, no refinement)\n\n"
         << "| object | true (mm) | thesis (mm) | laserslam (mm) |\n|---|---|---|---|\n"
         << "| table (experiment 1, level 2D mapping) | 1050 × 350 | "
         << format_fixed(kThesisTableLengthMm, 0) << " × " << format_fixed(kThesisTableWidthMm, 0)
         << " | " << size_or_not_found(run.first_table)
         << " |\n| flower bed (experiment 2, 2D mapping with 3D perception) | 2280 × 1030 | "
         << format_fixed(kThesisBedLengthMm, 0) << " × " << format_fixed(kThesisBedWidthMm, 0)
         << " | " << size_or_not_found(run.first_bed) << " |\n\n";
  return report.str();
}

// One row per noise level (and its refined row) of an object's statistics.
std::string size_rows(const PlacementRun& run, bool refinement_runs, bool bed) {
  std::string rows =
      "| GPS noise | mean size (mm) | mean error (mm) | worst (mm) | found |\n"
      "|---|---|---|---|---|\n";
  for (const auto& row : run.rows) {
    const DimensionStats* stats = bed ? row.bed : row.table;
    rows += stats_row(format_fixed(100.0 * row.gps, 0) + " cm", stats[0]);
    if (refinement_runs) {
      rows += stats_row(format_fixed(100.0 * row.gps, 0) + " cm, refined", stats[1]);
    }
  }
  return rows;
}

std::string station_rows(const PlacementRun& run, bool refinement_runs) {
  std::ostringstream report;
  report << "| GPS noise | rms (mm) | worst (mm) |\n|---|---|---|\n";
  for (const auto& row : run.rows) {
    for (int refine = 0; refine < (refinement_runs ? 2 : 1); ++refine) {
      report << "| " << format_fixed(100.0 * row.gps, 0) << " cm"
             << (refine == 1 ? ", refined" : "") << " | "
             << format_fixed(row.stations[refine].rms_mean_mm, 1) << " | "
             << format_fixed(row.stations[refine].worst_mm, 1) << " |\n";
    }
  }
  return report.str();
}

void report_placement(std::ostringstream& report, Metrics& metrics, const Placement& place,
                      const PlacementRun& run, const LawnExperimentOptions& options) {
  add_placement_metrics(metrics, run, options);
  report << placement_summary(place, run, options)
         << "### Experiment 1: level 2D mapping of the table\n\n"
         << "Mean measured size, mean signed error (length / width), worst |error| of either "
         << "over the runs, runs in which the table was found.\n\n"
         << size_rows(run, options.refinement_runs, false)
         << "\nThe flower bed in level scans alone: an object there in " << run.bed_seen_level_only
         << " of " << run.level_only_runs << " runs (it is lower than the laser).\n\n"
         << "### Experiment 2: 2D mapping with 3D perception of the flower bed\n\n"
         << size_rows(run, options.refinement_runs, true)
         << "\n### Station poses against the truth\n\n"
         << "Each station's position error once the common offset of all stations is taken out "
         << "(a shift of the whole map changes no size): mean over the seeds of the rms over "
         << "stations, and the worst station of any seed.\n\n"
         << station_rows(run, options.refinement_runs) << "\n";
}

std::string experiment_header(const LawnExperimentOptions& options,
                              const ScenarioOptions& defaults) {
  std::ostringstream report;
  report << "# Lawn mapping with 3D perception: the thesis's experiments on the `lawn` scenario\n\n"
         << "Simulated garden (`laserslam sim --scenario lawn`, 16 × 12 m): SICK LMS200 (180°, "
         << "0.5°, 8 m, range noise " << format_fixed(1000.0 * options.range_noise_m, 0)
         << " mm) on a "
         << "gimbal " << format_fixed(defaults.laser_mount.z_m, 2)
         << " m up tilting 5..30°, 18 scan points; "
         << "GPS (white noise per fix, " << format_fixed(defaults.gps.rate_hz, 0)
         << " Hz, the noise levels "
         << "below) and IMU. " << options.seeds << " seeds per setting. Station poses: the mean "
         << "of the GPS fixes and IMU orientations while the mower stands still at a scan point; "
         << "\"refined\": each station's level scan matched against the other stations' "
         << "(ScanMatcher on point sets, prior from the scatter of the station's fixes). Sizes are "
         << "fitted rectangles (least-squares sides on the face points). The thesis measured the "
         << "table as 1043 × 350 mm (-7 / 0) and the flower bed as 2265 × 1014 mm (-15 / -16).\n\n";
  return report.str();
}

// Part 3: the same garden mapped again 5 minutes later with the bed moved. Returns the
// report's section.
std::string moved_bed_pass(const LawnExperimentOptions& options, const Placement& place,
                           LawnExperimentResult& result) {
  const double gps = options.gps_noise_m.front();
  const ScenarioOptions first = lawn_scenario(options.first_seed, gps, options.range_noise_m);
  LawnInput input = simulate(first).input;
  ScenarioOptions second = first;
  second.seed = options.first_seed + 1000;
  second.lawn.flower_bed_x_m = options.moved_bed_x_m;
  second.lawn.flower_bed_y_m = options.moved_bed_y_m;
  second.lawn.flower_bed_yaw_deg = options.moved_bed_yaw_deg;
  second.start_time_s = input.scans.back().scan.timestamp_s + 300.0;
  const LawnInput later = simulate(second).input;
  input.scans.insert(input.scans.end(), later.scans.begin(), later.scans.end());
  input.fixes.insert(input.fixes.end(), later.fixes.begin(), later.fixes.end());
  input.imu.insert(input.imu.end(), later.imu.begin(), later.imu.end());
  const LawnJobResult both = run_lawn_job(input, job_for(first, options.job));
  const Truth old_place{place.bed.head<2>(), kBedLengthMm, kBedWidthMm};
  const Truth moved{{options.moved_bed_x_m, options.moved_bed_y_m}, kBedLengthMm, kBedWidthMm};
  const Measured at_new = measure(both, LawnLayer::kLowObject, moved);
  const Measured at_old = measure(both, LawnLayer::kLowObject, old_place);
  const std::size_t old_cells = low_cells_in(both, old_place, deg_to_rad(place.bed.z()));
  const std::size_t new_cells = low_cells_in(both, moved, deg_to_rad(options.moved_bed_yaw_deg));
  Metrics& metrics = result.metrics;
  metrics.set("moved_bed_passes", both.metrics.number("passes"));
  metrics.set("moved_bed_found_at_new_place", at_new.found);
  metrics.set("moved_bed_found_at_old_place", at_old.found);
  metrics.set("moved_bed_length_mm", at_new.length_mm);
  metrics.set("moved_bed_width_mm", at_new.width_mm);
  metrics.set("moved_bed_old_footprint_low_cells", old_cells);
  metrics.set("moved_bed_new_footprint_low_cells", new_cells);
  result.images.emplace_back("moved_bed_two_passes.png", picture(both));
  std::ostringstream report;
  report << "## Repeated passes: the flower bed moved between two passes\n\n"
         << "Pass 1 as above (first seed); pass 2, 5 min later, with the bed at ("
         << format_fixed(options.moved_bed_x_m, 2) << ", " << format_fixed(options.moved_bed_y_m, 2)
         << ") m turned " << format_fixed(options.moved_bed_yaw_deg, 0)
         << "°. Passes found: " << both.metrics.number("passes") << ". Found at the new place: "
         << (at_new.found ? "yes (" + size_or_not_found(at_new) + " mm)" : std::string("no"))
         << "; at the old place: " << (at_old.found ? "yes" : "no")
         << "; low-object cells left in the old footprint: " << old_cells
         << " (new footprint: " << new_cells << "). Picture: moved_bed_two_passes.png.\n\n";
  return report.str();
}

}  // namespace

LawnExperimentResult run_lawn_experiment(const LawnExperimentOptions& options,
                                         const ProgressCallback& progress) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  const ScenarioOptions defaults = scenario_defaults("lawn");
  const Placement place{
      {defaults.lawn.table_x_m, defaults.lawn.table_y_m, defaults.lawn.table_yaw_deg},
      {defaults.lawn.flower_bed_x_m, defaults.lawn.flower_bed_y_m,
       defaults.lawn.flower_bed_yaw_deg}};
  LawnExperimentResult result;
  Metrics& metrics = result.metrics;
  std::ostringstream report;
  report << experiment_header(options, defaults);
  const PlacementRun run = run_placement(options, place, result, progress);
  report_placement(report, metrics, place, run, options);
  metrics.set("seeds", options.seeds);
  metrics.set("range_noise_m", options.range_noise_m);
  metrics.set("thesis_table_length_mm", kThesisTableLengthMm);
  metrics.set("thesis_table_width_mm", kThesisTableWidthMm);
  metrics.set("thesis_bed_length_mm", kThesisBedLengthMm);
  metrics.set("thesis_bed_width_mm", kThesisBedWidthMm);
  if (options.moved_bed_pass) report << moved_bed_pass(options, place, result);
  report << "## Pictures\n\n`gps_<noise>[_refined]_level.png`: level scans only; "
         << "`..._tilted.png`: with the tilted scans. Grey unknown, green free/mowable, orange "
         << "low object, black obstacle; red: fitted rectangles of low objects, blue: of "
         << "obstacles, purple: outlines; blue dots: scan points.\n";
  metrics.set("wall_time_s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  result.report_markdown = report.str();
  return result;
}

void write_lawn_experiment(const std::filesystem::path& directory,
                           const LawnExperimentResult& result) {
  for (const auto& [name, image] : result.images) write_png(directory / name, image);
  write_file_atomically(directory / "report.md", result.report_markdown);
  write_report_html(directory, experiment_run_report("experiment lawn", result.metrics,
                                                     {result.images.begin(), result.images.end()},
                                                     result.report_markdown));
  result.metrics.write(directory);
}

}  // namespace laserslam
