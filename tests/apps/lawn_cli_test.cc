// laserslam lawn / laserslam experiment lawn: outputs from a simulated lawn folder, and the
// gimbal input it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/run_mcap_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::read_text_file;
using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

// The simulator's lawn folder (laser.log with GIMBAL lines, gps.log, imu.log).
void simulate_lawn(const std::filesystem::path& folder) {
  const auto sim = run_cli({"sim", "--scenario", "lawn", "--out", folder.string(), "--quiet"});
  ASSERT_EQ(sim.exit_code, 0) << sim.error;
}

// `text` with its first line starting with `prefix` replaced by `replacement` (may be empty).
std::string replace_line(const std::string& text, const std::string& prefix,
                         const std::string& replacement) {
  const std::size_t at = text.find("\n" + prefix);
  EXPECT_NE(at, std::string::npos) << prefix;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + replacement + text.substr(end + (replacement.empty() ? 1 : 0));
}

TEST(LawnCli, MapsTheSimulatedLawnWithLayersObjectsAndMetrics) {
  TemporaryDirectory dir;
  simulate_lawn(dir / "sim");
  const auto result =
      run_cli({"lawn", "--input", (dir / "sim").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("126 scans at 18 scan points"), std::string::npos) << result.output;
  for (const char* file : {"map.pgm", "map.yaml", "map.png", "layers.png", "objects.json",
                           "stations.tum", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  const std::string objects = read_text_file(dir / "out" / "objects.json");
  for (const char* key : {"\"low_object\"", "\"obstacle\"", "\"outline_m\"", "\"corners_m\"",
                          "\"length_m\"", "\"width_m\"", "\"center_m\""}) {
    EXPECT_NE(objects.find(key), std::string::npos) << key;
  }
  const std::string metrics = read_text_file(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"tilted_scans\": 108"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"level_scans\": 18"), std::string::npos) << metrics;
  // run.mcap: every scan, GPS fix and IMU sample, the stations as the trajectory, the level map.
  const testing::DecodedRun run = testing::read_run_mcap(dir / "out" / "run.mcap");
  EXPECT_EQ(run.messages.at("/scan"), 126U);
  EXPECT_GT(run.messages.at("/gps/fix"), 0U);
  EXPECT_GT(run.messages.at("/imu"), 0U);
  testing::expect_path_matches_tum(run, dir / "out" / "stations.tum");
  ASSERT_EQ(run.maps.size(), 1U);
  testing::expect_grid_matches_map_files(run.maps.back(), dir / "out");
}

// metrics.json's number under `key` (the flat file, one key a line).
double metric(const std::string& metrics, const std::string& key) {
  const std::size_t at = metrics.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << key << " in " << metrics;
  if (at == std::string::npos) return 0.0;
  return std::stod(metrics.substr(at + key.size() + 4));
}

TEST(LawnCli, ObjectsAreInTheScenariosDatumFrameAndMeasuredAgainstItsTruth) {
  TemporaryDirectory dir;
  simulate_lawn(dir / "sim");
  const auto result = run_cli(
      {"lawn", "--input", (dir / "sim").string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const std::string metrics = read_text_file(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"map_frame\": \"enu_scenario_datum\""), std::string::npos) << metrics;
  EXPECT_DOUBLE_EQ(metric(metrics, "origin_latitude_deg"), 48.137);
  // The scenario as shipped: table and flower bed found where the world has them, at size.
  EXPECT_NE(metrics.find("\"truth_table_found\": true"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"truth_flower_bed_found\": true"), std::string::npos) << metrics;
  EXPECT_LT(std::abs(metric(metrics, "truth_table_length_error_mm")), 10.0);
  EXPECT_LT(std::abs(metric(metrics, "truth_table_width_error_mm")), 10.0);
  EXPECT_LT(std::abs(metric(metrics, "truth_flower_bed_length_error_mm")), 15.0);
  EXPECT_LT(std::abs(metric(metrics, "truth_flower_bed_width_error_mm")), 15.0);
  EXPECT_LT(metric(metrics, "truth_table_center_error_mm"), 30.0);
  EXPECT_LT(metric(metrics, "truth_flower_bed_center_error_mm"), 30.0);

  // Without the scenario file: the first fix's frame, said so, and no truth to compare with.
  std::filesystem::remove(dir / "sim" / "scenario.yaml");
  const auto bare = run_cli(
      {"lawn", "--input", (dir / "sim").string(), "--out", (dir / "bare").string(), "--quiet"});
  ASSERT_EQ(bare.exit_code, 0) << bare.error;
  EXPECT_NE(bare.error.find("first GPS fix"), std::string::npos) << bare.error;
  const std::string bare_metrics = read_text_file(dir / "bare" / "metrics.json");
  EXPECT_NE(bare_metrics.find("\"map_frame\": \"enu_first_fix\""), std::string::npos);
  EXPECT_EQ(bare_metrics.find("truth_table"), std::string::npos);
  EXPECT_NE(metric(bare_metrics, "origin_latitude_deg"), 48.137);

  // A configured datum wins over the scenario's.
  const auto configured =
      run_cli({"lawn", "--input", (dir / "sim").string(), "--out", (dir / "configured").string(),
               "--quiet", "--set", "job.poses.origin_lat_lon_alt=[48.137,11.575,520]"});
  ASSERT_EQ(configured.exit_code, 0) << configured.error;
  const std::string configured_metrics = read_text_file(dir / "configured" / "metrics.json");
  EXPECT_NE(configured_metrics.find("\"map_frame\": \"enu_configured_datum\""), std::string::npos);
  EXPECT_DOUBLE_EQ(metric(configured_metrics, "origin_latitude_deg"), 48.137);
}

TEST(LawnCli, MalformedScenarioDatumFailsNamingTheFileAndKey) {
  TemporaryDirectory dir;
  simulate_lawn(dir / "sim");
  const std::string scenario = read_text_file(dir / "sim" / "scenario.yaml");
  write_text_file(
      dir / "sim" / "scenario.yaml",
      replace_line(scenario, "    origin_lat_lon_alt:", "    origin_lat_lon_alt: [48.1]"));
  const auto result =
      run_cli({"lawn", "--input", (dir / "sim").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 3) << result.error;
  EXPECT_NE(result.error.find("scenario.yaml"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("origin_lat_lon_alt"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json"));
}

TEST(LawnCli, ScanWithoutGimbalAngleFailsNamingTheScansLine) {
  TemporaryDirectory dir;
  simulate_lawn(dir / "sim");
  const auto log = dir / "sim" / "laser.log";
  // The first GIMBAL line (line 6) goes: the scan on line 7 has no angle.
  write_text_file(log, replace_line(read_text_file(log), "GIMBAL 0 ", ""));
  const auto result =
      run_cli({"lawn", "--input", (dir / "sim").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 3) << result.error;
  EXPECT_NE(result.error.find("laser.log:7: ROBOTLASER1: scan at t="), std::string::npos)
      << result.error;
  EXPECT_NE(result.error.find("no gimbal angle"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json"));
}

TEST(LawnCli, GimbalAngleOutOfRangeFailsNamingTheScansLine) {
  TemporaryDirectory dir;
  simulate_lawn(dir / "sim");
  const auto log = dir / "sim" / "laser.log";
  // Line 9: the second scan's gimbal at 1.5 rad (86°), beyond rig.max_tilt_rad.
  write_text_file(
      log, replace_line(read_text_file(log), "GIMBAL 0.0872", "GIMBAL 1.5 3.175 laserslam 3.175"));
  const auto result =
      run_cli({"lawn", "--input", (dir / "sim").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 3) << result.error;
  EXPECT_NE(result.error.find("laser.log:11: ROBOTLASER1:"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("gimbal tilt 1.5000 rad"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json"));
}

TEST(LawnCli, ExperimentLawnWritesTheReportBesideTheThesis) {
  TemporaryDirectory dir;
  const auto result = run_cli({"experiment", "lawn", "--out", (dir / "exp").string(), "--seeds",
                               "1", "--quiet", "--set", "gps_noise_m=[0.02]", "--set",
                               "refinement_runs=false", "--set", "moved_bed_pass=false"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const std::string report = read_text_file(dir / "exp" / "report.md");
  EXPECT_NE(report.find("| 1050 × 350 | 1043 × 350 |"), std::string::npos) << report;
  const std::string metrics = read_text_file(dir / "exp" / "metrics.json");
  EXPECT_NE(metrics.find("\"gps_2cm_table_worst_error_mm\""), std::string::npos);
  EXPECT_NE(metrics.find("\"gps_2cm_bed_worst_error_mm\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "exp" / "gps_2cm_tilted.png"));
  const auto bad =
      run_cli({"experiment", "lawn", "--out", (dir / "bad").string(), "--set", "gps_noise_m=[-1]"});
  EXPECT_EQ(bad.exit_code, 2) << bad.error;
  EXPECT_NE(bad.error.find("gps_noise_m"), std::string::npos) << bad.error;
}

}  // namespace
}  // namespace laserslam
