// laserslam navigate / landmarks / fastslam: outputs read back, and bad input (bad goals, bad
// logs, bad options) as one clear line, a distinct exit code and no output folder.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/run_mcap_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::read_text_file;
using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

nlohmann::json read_metrics(const std::filesystem::path& directory) {
  return nlohmann::json::parse(read_text_file(directory / "metrics.json"));
}

bool is_png(const std::filesystem::path& path) {
  return read_text_file(path).substr(0, 8) == "\x89PNG\r\n\x1a\n";
}

TEST(WheelchairCli, NavigateDrivesASeededTaskAndWritesLogMetricsAndPicture) {
  TemporaryDirectory dir;
  const auto out = dir / "nav";
  const auto result = run_cli(
      {"navigate", "--scenario", "wheelchair-outdoor", "--seed", "4", "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("goal reached"), std::string::npos) << result.output;
  const auto m = read_metrics(out);
  EXPECT_TRUE(m.at("reached").get<bool>());
  EXPECT_EQ(m.at("collisions").get<int>(), 0);
  EXPECT_LE(m.at("path_length_ratio").get<double>(), 1.15);
  EXPECT_LT(m.at("final_distance_to_goal_m").get<double>(), 1.0);
  EXPECT_LT(m.at("localization_rmse_m").get<double>(), 0.3);
  EXPECT_TRUE(is_png(out / "navigation.png"));
  for (const char* file : {"laser.log", "trajectory.tum", "truth.tum", "plans.json"}) {
    EXPECT_FALSE(read_text_file(out / file).empty()) << file;
  }
  EXPECT_NE(read_text_file(out / "laser.log").find("ROBOTLASER1"), std::string::npos);
}

struct BadNavigateCase {
  std::vector<std::string> arguments;  // after navigate --out DIR/out
  int exit_code;
  std::string message;
};

TEST(WheelchairCli, BadGoalsAndOptionsGiveOneLineADistinctExitCodeAndNoOutput) {
  const std::vector<BadNavigateCase> cases = {
      {{"--scenario", "wheelchair-outdoor", "--goal", "1000,1000"}, 5, "goal is outside the map"},
      {{"--scenario", "wheelchair-outdoor", "--goal", "17,22"}, 5, "goal is inside an obstacle"},
      {{"--scenario", "wheelchair-outdoor", "--goal", "nan,1"}, 2, "--goal"},
      {{"--scenario", "wheelchair-outdoor", "--start", "1,1,0"}, 2, "needs --goal"},
      {{"--scenario", "room"}, 2, "not a robot scenario"},
      {{"--scenario", "wheelchair-outdoor", "--set", "max_time_s=-1"}, 2, "max_time_s"},
  };
  for (const auto& c : cases) {
    TemporaryDirectory dir;
    std::vector<std::string> arguments = {"navigate", "--out", (dir / "out").string()};
    arguments.insert(arguments.end(), c.arguments.begin(), c.arguments.end());
    const auto result = run_cli(arguments);
    EXPECT_EQ(result.exit_code, c.exit_code) << c.message << ": " << result.error;
    EXPECT_NE(result.error.find(c.message), std::string::npos) << result.error;
    EXPECT_EQ(std::count(result.error.begin(), result.error.end(), '\n'), 1) << result.error;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.message;
  }
}

TEST(WheelchairCli, LandmarksAndFastSlamOnASimulatedLog) {
  TemporaryDirectory dir;
  const auto sim = run_cli({"sim", "--scenario", "wheelchair-outdoor", "--out",
                            (dir / "sim").string(), "--set", "laser.scan_rate_hz=2.5", "--quiet"});
  ASSERT_EQ(sim.exit_code, 0) << sim.error;
  const std::string log = (dir / "sim" / "laser.log").string();

  const auto landmarks = run_cli({"landmarks", "--log", log, "--out", (dir / "lm").string()});
  ASSERT_EQ(landmarks.exit_code, 0) << landmarks.error;
  const auto lm = read_metrics(dir / "lm");
  const int scans = lm.at("scans").get<int>();
  EXPECT_GT(scans, 400);
  // Around the block a scan sees a building corner or two and a few poles and trees.
  EXPECT_GT(lm.at("corners_per_scan").get<double>(), 0.5);
  EXPECT_GT(lm.at("poles_per_scan").get<double>(), 1.0);
  const std::string csv = read_text_file(dir / "lm" / "landmarks.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'),
            1 + lm.at("corners").get<int>() + lm.at("poles").get<int>());

  for (const char* association : {"location", "maximum_likelihood"}) {
    const auto out = dir / association;
    const auto slam =
        run_cli({"fastslam", "--log", log, "--scenario", "wheelchair-outdoor", "--association",
                 association, "--fastslam2", "--particles", "20", "--out", out.string()});
    ASSERT_EQ(slam.exit_code, 0) << slam.error;
    const auto m = read_metrics(out);
    EXPECT_EQ(m.at("scans").get<int>(), scans);
    EXPECT_EQ(m.at("association").get<std::string>(), association);
    EXPECT_LT(5.0 * m.at("trajectory_rmse_m").get<double>(), m.at("odometry_rmse_m").get<double>())
        << association;
    EXPECT_LT(m.at("landmark_rmse_m").get<double>(), 0.15) << association;
    EXPECT_TRUE(is_png(out / "map.png"));
    const auto landmarks_json = nlohmann::json::parse(read_text_file(out / "landmarks.json"));
    EXPECT_EQ(landmarks_json.at("landmarks").size(), m.at("landmarks_mapped").get<std::size_t>());
    const std::string tum = read_text_file(out / "trajectory.tum");
    EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), scans + 1);  // a header line
    // run.mcap: the scans, the estimate, the grid, and the grid as it grew (one a minute).
    const testing::DecodedRun run = testing::read_run_mcap(out / "run.mcap");
    EXPECT_EQ(run.messages.at("/scan"), static_cast<std::size_t>(scans));
    testing::expect_path_matches_tum(run, out / "trajectory.tum");
    const double duration_s = run.path.back().timestamp_s - run.path.front().timestamp_s;
    ASSERT_EQ(run.maps.size(), static_cast<std::size_t>(std::ceil(duration_s / 60.0)));
    testing::expect_grid_matches_map_files(run.maps.back(), out, "grid");
    for (std::size_t i = 1; i < run.maps.size(); ++i) {
      EXPECT_GE(run.maps[i].known_cells(), run.maps[i - 1].known_cells());
    }
  }
}

TEST(WheelchairCli, BadLogsGiveOneLineAndNoOutput) {
  TemporaryDirectory dir;
  write_text_file(dir / "empty.log", "# nothing but a comment\n");
  const auto before = testing::list_files(dir.path());
  for (const char* command : {"landmarks", "fastslam"}) {
    for (const auto& [log, message] : std::vector<std::pair<std::string, std::string>>{
             {(dir / "missing.log").string(), "no such file"},
             {(dir / "empty.log").string(), "no laser scans"}}) {
      const auto result = run_cli({command, "--log", log, "--out", (dir / "out").string()});
      EXPECT_EQ(result.exit_code, 3) << command << " " << log << ": " << result.error;
      EXPECT_NE(result.error.find(message), std::string::npos) << result.error;
      EXPECT_NE(result.error.find(log), std::string::npos) << "names the file: " << result.error;
      EXPECT_EQ(testing::list_files(dir.path()), before) << "no output file left behind";
    }
  }
  const auto bad_option = run_cli({"fastslam", "--log", (dir / "empty.log").string(), "--out",
                                   (dir / "out").string(), "--set", "fastslam.particles=0"});
  EXPECT_EQ(bad_option.exit_code, 2) << bad_option.error;
  EXPECT_NE(bad_option.error.find("fastslam.particles"), std::string::npos) << bad_option.error;
}

}  // namespace
}  // namespace laserslam
