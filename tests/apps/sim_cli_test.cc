// laserslam scenarios / laserslam sim: listing, running, reproducing, and bad input.
#include <gtest/gtest.h>

#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::list_files;
using testing::read_text_file;
using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

TEST(SimCli, ScenariosListsTheTenSeedScenarios) {
  const auto result = run_cli({"scenarios"});
  EXPECT_EQ(result.exit_code, 0) << result.error;
  int lines = 0;
  for (const char c : result.output) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 10);
  EXPECT_NE(result.output.find("corridor-head-motion"), std::string::npos);
  EXPECT_NE(result.output.find("wheelchair-outdoor"), std::string::npos);
}

TEST(SimCli, RunsAScenarioAndReproducesItFromItsScenarioYaml) {
  TemporaryDirectory dir;
  const auto first =
      run_cli({"sim", "--scenario", "lawn", "--out", (dir / "a").string(), "--seed", "5", "--set",
               "mower.tilt_steps_deg=[30]", "--set", "gps.horizontal_noise_m=0.05"});
  ASSERT_EQ(first.exit_code, 0) << first.error;
  EXPECT_NE(first.output.find("lawn (seed 5): 36 scans"), std::string::npos) << first.output;
  EXPECT_EQ(first.error, "");                    // no progress line when stderr is not a terminal
  EXPECT_EQ(list_files(dir / "a").size(), 10U);  // gps.log but no markers.txt
  const auto again = run_cli({"sim", "--scenario", "lawn", "--out", (dir / "b").string(),
                              "--config", (dir / "a" / "scenario.yaml").string(), "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.error;
  EXPECT_EQ(again.output, "");
  for (const char* file : {"laser.log", "gps.log", "imu.log", "truth.tum", "scenario.yaml"}) {
    EXPECT_EQ(read_text_file(dir / "a" / file), read_text_file(dir / "b" / file)) << file;
  }
}

TEST(SimCli, PrintOptionsShowsThePlatformsOptionsOnly) {
  const auto result = run_cli({"sim", "--scenario", "room", "--out", "unused", "--print-options"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("walker:"), std::string::npos);
  EXPECT_EQ(result.output.find("mower:"), std::string::npos);
  EXPECT_EQ(result.output.find("gps:"), std::string::npos);
}

struct BadSimCase {
  std::string name;
  std::vector<std::string> extra;  // after --out DIR/out
  std::string world;               // written to DIR/world.yaml when not empty
  int exit_code;
  std::string message;  // "{dir}" is the folder
};

TEST(SimCli, BadInputGivesOneClearLineAndNoOutput) {
  const std::vector<BadSimCase> cases = {
      {"unknown_scenario",
       {"--scenario", "corridor"},
       "",
       2,
       "laserslam: error: option --scenario: unknown scenario 'corridor' (known: corridor-open, "
       "corridor-closed, corridor-obstacles, corridor-head-motion, room, office-loop-6, "
       "office-loop-7, "
       "office-loop-8, lawn, wheelchair-outdoor)\n"},
      {"absurd_value",
       {"--scenario", "room", "--set", "walker.speed_mps=-1"},
       "",
       2,
       "laserslam: error: option walker.speed_mps: must be > 0, got -1\n"},
      {"option_of_another_platform",
       {"--scenario", "room", "--set", "gps.horizontal_noise_m=0.1"},
       "",
       2,
       "laserslam: error: option gps.horizontal_noise_m: unknown option\n"},
      {"not_a_number",
       {"--scenario", "lawn", "--set", "gps.horizontal_noise_m=two"},
       "",
       2,
       "laserslam: error: option gps.horizontal_noise_m: expected a number, got 'two'\n"},
      {"negative_height",
       {"--scenario", "wheelchair-outdoor", "--set", "world_file={dir}/world.yaml"},
       "objects:\n  - {type: box, center: [0, 0], size: [1, 1], base_m: -1, top_m: 2}\n",
       3,
       "laserslam: error: {dir}/world.yaml:2: objects[0].base_m: must be >= 0, got -1\n"},
      {"self_intersecting",
       {"--scenario", "room", "--set", "world_file={dir}/world.yaml"},
       "objects:\n  - name: bow\n    type: prism\n    footprint: [[0, 0], [1, 1], [1, 0], [0, "
       "1]]\n    top_m: 2\n",
       3,
       "laserslam: error: {dir}/world.yaml:4: objects[0].footprint: self-intersecting: edges 0 and "
       "2 cross\n"},
      {"unknown_world_key",
       {"--scenario", "room", "--set", "world_file={dir}/world.yaml"},
       "objects:\n  - {type: box, center: [0, 0], size: [1, 1], top_m: 2, height: 3}\n",
       3,
       "laserslam: error: {dir}/world.yaml:2: objects[0].height: unknown key\n"},
      {"missing_world",
       {"--scenario", "room", "--set", "world_file={dir}/none.yaml"},
       "",
       3,
       "laserslam: error: {dir}/none.yaml: no such file\n"},
      {"route_through_a_wall",
       {"--scenario", "wheelchair-outdoor", "--set", "world_file={dir}/world.yaml"},
       "objects:\n  - {name: barrier, type: box, center: [30, 7.5], size: [0.5, 3], top_m: 1}\n",
       2,
       "laserslam: error: option world_file: the scripted route hits 'barrier' at t = "},
  };
  for (const auto& c : cases) {
    TemporaryDirectory dir;
    const auto expand = [&](std::string text) {
      for (auto at = text.find("{dir}"); at != std::string::npos; at = text.find("{dir}"))
        text.replace(at, 5, dir.path().string());
      return text;
    };
    if (!c.world.empty()) write_text_file(dir / "world.yaml", c.world);
    std::vector<std::string> args = {"sim", "--out", (dir / "out").string()};
    for (const auto& a : c.extra) args.push_back(expand(a));
    const auto result = run_cli(args);
    EXPECT_EQ(result.exit_code, c.exit_code) << c.name << ": " << result.error;
    EXPECT_EQ(result.error.substr(0, expand(c.message).size()), expand(c.message)) << c.name;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.name;
  }
}

}  // namespace
}  // namespace laserslam
