// `laserslam demo` and `laserslam headslam` end to end: every promised file written and read
// back, accuracy against the simulator's truth, and bad input (one line naming file and line, a
// non-zero exit, no output left behind).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/metrics.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "support/run_mcap_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::list_files;
using testing::read_text_file;
using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

// The stamp of a CARMEN message: the third field from the end ("... t host logger_t").
double carmen_time(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields.size() >= 3 ? std::stod(fields[fields.size() - 3]) : 0.0;
}

// A simulated corridor-open walk cut after `end_s`: laser.log, imu.log, markers.txt.
struct WalkFiles {
  TemporaryDirectory dir;
  std::filesystem::path laser, imu, markers;
  std::size_t scans = 0;
  std::size_t marker_count = 0;
};

void write_short_walk(WalkFiles& walk, double end_s) {
  const auto sim = run_cli(
      {"sim", "--scenario", "corridor-open", "--out", (walk.dir / "sim").string(), "--quiet"});
  ASSERT_EQ(sim.exit_code, 0) << sim.error;
  const auto cut = [&](const std::string& name, bool count_scans) {
    std::vector<std::string> kept;
    for (const auto& line : lines_of(read_text_file(walk.dir / "sim" / name))) {
      const bool message = !line.empty() && line[0] != '#' && line.rfind("PARAM", 0) != 0;
      if (message && carmen_time(line) > end_s) continue;
      if (count_scans && line.rfind("ROBOTLASER1", 0) == 0) ++walk.scans;
      kept.push_back(line);
    }
    write_text_file(walk.dir / name, join(kept));
    return walk.dir / name;
  };
  walk.laser = cut("laser.log", true);
  walk.imu = cut("imu.log", false);
  std::vector<std::string> markers;
  for (const auto& line : lines_of(read_text_file(walk.dir / "sim" / "markers.txt"))) {
    std::istringstream in(line);
    std::string id;
    double x = 0.0, y = 0.0, t = 0.0;
    if (line.empty() || line[0] == '#' || !(in >> id >> x >> y >> t) || t < end_s - 0.5) {
      markers.push_back(line);
      if (!line.empty() && line[0] != '#') ++walk.marker_count;
    }
  }
  write_text_file(walk.dir / "markers.txt", join(markers));
  walk.markers = walk.dir / "markers.txt";
}

// What laserslam's settings may err by on a short corridor walk written to `out`: along the
// featureless corridor the scans cannot correct the step odometry's length error, and SLAM must
// not add more than its motion noise lets a particle wander, 3σ of a random walk of srr per
// metre over updates every linear_update_m (as in tests/pipelines/helmet/headslam_job_test.cc).
double slam_error_allowance_m(const std::filesystem::path& out, const Metrics& metrics) {
  const Trajectory truth = read_tum(out / "truth.tum");
  const Trajectory odometry = read_tum(out / "odometry.tum");
  double odometry_error = 0.0;
  for (std::size_t i = 0; i < truth.size() && i < odometry.size(); ++i) {
    odometry_error = std::max(
        odometry_error, (odometry[i].pose.translation() - truth[i].pose.translation()).norm());
  }
  const HeadSlamOptions ours = headslam_laserslam_options();
  return odometry_error +
         3.0 * ours.slam.motion.translation_per_translation *
             std::sqrt(metrics.number("true_path_length_m") * ours.slam.update.linear_update_m);
}

TEST(DemoCommand, WritesEveryPromisedFileAndMetricsReadBack) {
  TemporaryDirectory dir;
  const auto out = dir / "demo";
  const auto result =
      run_cli({"demo", "--out", out.string(), "--max-duration-s", "12", "--particles", "5"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_EQ(result.error, "") << "no progress output when stderr is not a terminal";
  EXPECT_NE(result.output.find("max marker error"), std::string::npos) << result.output;

  for (const char* file :
       {"map.pgm", "map.yaml", "map.png", "map_paper_settings.png", "trajectory.tum", "truth.tum",
        "odometry.tum", "markers.csv", "marker_errors.png", "position_error.png", "report.md",
        "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  const Metrics metrics = Metrics::read(out / "metrics.json");
  for (const char* key :
       {"max_marker_error_m", "mean_marker_error_m", "final_marker_error_m",
        "cumulative_marker_error_m", "paper_settings_max_marker_error_m",
        "paper_settings_mean_marker_error_m", "paper_reported_max_marker_error_m", "markers",
        "scans", "wall_time_s", "time_per_scan_ms", "max_position_error_m"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(metrics.number("paper_reported_max_marker_error_m"), 12.0);
  EXPECT_DOUBLE_EQ(metrics.number("particles"), 5.0);
  // 12 s at 10 Hz, 3 markers passed; error against the simulator's survey.
  EXPECT_NEAR(metrics.number("scans"), 120.0, 2.0);
  EXPECT_EQ(metrics.number("markers"), 3.0);
  EXPECT_LT(metrics.number("max_marker_error_m"), slam_error_allowance_m(out, metrics));
  EXPECT_LE(metrics.number("mean_marker_error_m"), metrics.number("max_marker_error_m"));

  const Trajectory trajectory = read_tum(out / "trajectory.tum");
  const Trajectory truth = read_tum(out / "truth.tum");
  ASSERT_EQ(trajectory.size(), static_cast<std::size_t>(metrics.number("scans")));
  ASSERT_EQ(truth.size(), trajectory.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_LT((trajectory[i].pose.translation() - truth[i].pose.translation()).norm(), 0.5) << i;
  }
  // markers.csv: a header and one row per marker, the error column agreeing with metrics.json.
  const auto rows = lines_of(read_text_file(out / "markers.csv"));
  ASSERT_EQ(rows.size(), 4U);
  EXPECT_EQ(rows[0].rfind("id,timestamp_s,surveyed_x_m,surveyed_y_m,", 0), 0U) << rows[0];
  const MapYaml yaml = read_map_yaml(out / "map.yaml");
  EXPECT_DOUBLE_EQ(yaml.resolution_m, 0.05);
  const GrayImage pgm = read_pgm(out / yaml.image);
  EXPECT_GT(pgm.width * 0.05, 10.0) << "the map spans the walk along the corridor";
  EXPECT_EQ(read_png_rgb(out / "map.png").width > 0, true);
  const std::string report = read_text_file(out / "report.md");
  EXPECT_NE(report.find("about 12"), std::string::npos) << "the paper's figure for comparison";
  EXPECT_NE(report.find("![map](map.png)"), std::string::npos);
}

TEST(DemoCommand, TooShortAWalkIsAnErrorAndLeavesNoFile) {
  TemporaryDirectory dir;
  const auto result = run_cli({"demo", "--out", (dir / "demo").string(), "--max-duration-s", "1",
                               "--particles", "2", "--no-paper"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.error.find("max_duration_s"), std::string::npos) << result.error;
  EXPECT_EQ(std::count(result.error.begin(), result.error.end(), '\n'), 1) << result.error;
  EXPECT_TRUE(list_files(dir.path()).empty());
}

TEST(HeadSlamCommand, MapsASimulatedWalkFromFiles) {
  WalkFiles walk;
  write_short_walk(walk, 12.0);
  ASSERT_GE(walk.marker_count, 3U);
  const auto out = walk.dir / "slam";
  // No --preset: laserslam's settings (the same run as --preset laserslam, not the paper's).
  const auto headslam = [&](const std::filesystem::path& to, std::vector<std::string> extra) {
    std::vector<std::string> command = {"headslam",
                                        "--log",
                                        walk.laser.string(),
                                        "--imu",
                                        walk.imu.string(),
                                        "--markers",
                                        walk.markers.string(),
                                        "--particles",
                                        "5",
                                        "--out",
                                        to.string()};
    command.insert(command.end(), extra.begin(), extra.end());
    return run_cli(command);
  };
  const auto result = headslam(out, {});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_EQ(result.error, "");
  EXPECT_NE(result.output.find("marker error max"), std::string::npos) << result.output;
  ASSERT_EQ(headslam(walk.dir / "ours", {"--preset", "laserslam", "--quiet"}).exit_code, 0);
  ASSERT_EQ(headslam(walk.dir / "paper", {"--preset", "paper", "--quiet"}).exit_code, 0);
  EXPECT_EQ(read_text_file(out / "trajectory.tum"),
            read_text_file(walk.dir / "ours" / "trajectory.tum"));
  EXPECT_NE(read_text_file(out / "trajectory.tum"),
            read_text_file(walk.dir / "paper" / "trajectory.tum"));
  const Metrics metrics = Metrics::read(out / "metrics.json");
  EXPECT_EQ(metrics.number("scans"), static_cast<double>(walk.scans));
  EXPECT_EQ(metrics.number("markers"), static_cast<double>(walk.marker_count));
  EXPECT_LT(metrics.number("max_marker_error_m"), slam_error_allowance_m(out, metrics));
  EXPECT_GT(metrics.number("steps"), 5.0);
  EXPECT_TRUE(metrics.contains("peak_rss_mib"));
  for (const char* file :
       {"map.pgm", "map.yaml", "map.png", "trajectory.tum", "markers.csv", "marker_errors.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
  EXPECT_EQ(read_tum(out / "trajectory.tum").size(), walk.scans);
  // run.mcap: the laser and IMU logs merged, the trajectory, the final map.
  const testing::DecodedRun run = testing::read_run_mcap(out / "run.mcap");
  EXPECT_EQ(run.messages.at("/scan"), walk.scans);
  EXPECT_GT(run.messages.at("/imu"), walk.scans);
  testing::expect_path_matches_tum(run, out / "trajectory.tum");
  ASSERT_EQ(run.maps.size(), 1U);
  testing::expect_grid_matches_map_files(run.maps.back(), out);
}

// Runs headslam on the walk with one input replaced; expects a one-line error containing
// `expected` and no output folder content.
void expect_bad_input(const WalkFiles& walk, const std::vector<std::string>& arguments,
                      const std::string& expected) {
  const auto out = walk.dir / "bad-out";
  std::vector<std::string> command = {"headslam", "--preset", "laserslam", "--particles",
                                      "2",        "--out",    out.string()};
  command.insert(command.end(), arguments.begin(), arguments.end());
  const auto result = run_cli(command);
  EXPECT_NE(result.exit_code, 0) << expected;
  EXPECT_NE(result.error.find(expected), std::string::npos) << result.error;
  EXPECT_EQ(std::count(result.error.begin(), result.error.end(), '\n'), 1) << result.error;
  EXPECT_EQ(result.error.rfind("laserslam: error: ", 0), 0U) << result.error;
  EXPECT_TRUE(!std::filesystem::exists(out) || list_files(out).empty()) << expected;
  std::filesystem::remove_all(out);
}

TEST(HeadSlamCommand, BadInputGivesOneLineNamingFileAndLine) {
  WalkFiles walk;
  write_short_walk(walk, 4.0);
  const std::string laser = walk.laser.string();
  const std::string imu = walk.imu.string();
  const auto imu_lines = lines_of(read_text_file(walk.imu));
  // The first IMU message line (1-based number) and a copy of the log to break.
  std::size_t first = 0;
  while (imu_lines[first].rfind("IMU ", 0) != 0) ++first;
  const auto broken = [&](const std::function<void(std::vector<std::string>&)>& edit) {
    std::vector<std::string> lines = imu_lines;
    edit(lines);
    write_text_file(walk.dir / "broken_imu.log", join(lines));
    return (walk.dir / "broken_imu.log").string();
  };

  expect_bad_input(walk, {"--log", laser, "--imu", (walk.dir / "none.log").string()},
                   (walk.dir / "none.log").string() + ": no such file");
  expect_bad_input(walk, {"--log", laser, "--imu", broken([&](auto& lines) {
                            lines[first + 10] = "IMU 0.1 0.2 abc";
                          })},
                   "broken_imu.log:" + std::to_string(first + 11) + ": IMU");
  expect_bad_input(
      walk, {"--log", laser, "--imu", broken([&](auto& lines) {
               std::swap(lines[first + 20], lines[first + 21]);
             })},
      "broken_imu.log:" + std::to_string(first + 22) + ": IMU: IMU stream out of time order");
  // The IMU log ends at 2 s while the laser runs to 4 s: no orientation for the later scans.
  expect_bad_input(walk, {"--log", laser, "--imu", broken([&](auto& lines) {
                            std::erase_if(lines, [](const std::string& line) {
                              return line.rfind("IMU ", 0) == 0 && carmen_time(line) > 2.0;
                            });
                          })},
                   "no IMU orientation for the scan at t = ");
  write_text_file(walk.dir / "unknown_markers.txt", "M01 3 6 4.2\nM99 0.5\n");
  expect_bad_input(
      walk,
      {"--log", laser, "--imu", imu, "--markers", (walk.dir / "unknown_markers.txt").string()},
      "unknown_markers.txt:2");
  expect_bad_input(walk, {"--log", laser, "--imu", imu, "--set", "slam.particles=0"},
                   "slam.particles");
}

}  // namespace
}  // namespace laserslam
