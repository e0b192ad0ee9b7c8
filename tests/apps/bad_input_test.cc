// The CLI's answer to bad input: one line naming file, line and field, a non-zero exit code, and
// no output file left behind (outputs are written to temp files and renamed only at the end).
#include <gtest/gtest.h>
#include <zlib.h>

#include <functional>

#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

std::string flaser(int beams, const std::string& override_range = "", int at = -1,
                   const std::string& pose = "0 0 0") {
  std::string line = "FLASER " + std::to_string(beams);
  for (int i = 0; i < beams; ++i) line += " " + (i == at ? override_range : std::string("2.5"));
  return line + " " + pose + " 0 0 0 1.5 host 1.5\n";
}

struct BadInputCase {
  std::string name;
  // Writes the input into the folder and returns the command-line arguments.
  std::function<std::vector<std::string>(const TemporaryDirectory&)> setup;
  int exit_code;
  // Expected stderr with "{dir}" standing for the input folder.
  std::string message;
};

std::string with_dir(std::string text, const TemporaryDirectory& dir) {
  const std::string token = "{dir}";
  for (auto at = text.find(token); at != std::string::npos; at = text.find(token)) {
    text.replace(at, token.size(), dir.path().string());
  }
  return text;
}

std::vector<std::string> map_log(const TemporaryDirectory& dir, const std::string& contents) {
  write_text_file(dir / "in.log", contents);
  return {"map", "--log", (dir / "in.log").string(), "--out", (dir / "out").string()};
}

std::string gzip_cut_short() {
  std::string text;
  for (int i = 0; i < 400; ++i) text += flaser(180);
  return text;
}

const std::vector<BadInputCase>& cases() {
  static const std::vector<BadInputCase> table = {
      {"missing_log",
       [](const auto& d) {
         return std::vector<std::string>{"map", "--log", (d / "none.log").string(), "--out",
                                         (d / "out").string()};
       },
       3, "laserslam: error: {dir}/none.log: no such file\n"},
      {"empty_file", [](const auto& d) { return map_log(d, ""); }, 3,
       "laserslam: error: {dir}/in.log: log holds no laser scans\n"},
      {"no_laser_in_log", [](const auto& d) { return map_log(d, "ODOM 0 0 0 0 0 0 1 h 1\n"); }, 3,
       "laserslam: error: {dir}/in.log: log holds no laser scans\n"},
      {"truncated_line",
       [](const auto& d) { return map_log(d, flaser(180) + "FLASER 180 2.5 2.5\n"); }, 3,
       "laserslam: error: {dir}/in.log:2: FLASER: truncated line: expected 191 fields, got 4\n"},
      {"wrong_range_count",
       [](const auto& d) {
         std::string line = flaser(179);
         line.replace(0, 10, "FLASER 180");
         return map_log(d, line);
       },
       3, "laserslam: error: {dir}/in.log:1: FLASER: expected 180 ranges, got 179\n"},
      {"non_numeric_range", [](const auto& d) { return map_log(d, flaser(180, "2.5m", 7)); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: range 7: '2.5m' is not a number\n"},
      {"non_numeric_pose", [](const auto& d) { return map_log(d, flaser(180, "", -1, "0 abc 0")); },
       3, "laserslam: error: {dir}/in.log:1: FLASER: y: 'abc' is not a number\n"},
      {"nan_range", [](const auto& d) { return map_log(d, flaser(180, "nan", 3)); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: range 3: 'nan' is not finite\n"},
      {"inf_range", [](const auto& d) { return map_log(d, flaser(180, "inf", 179)); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: range 179: 'inf' is not finite\n"},
      {"negative_range", [](const auto& d) { return map_log(d, flaser(180, "-1.25", 0)); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: range 0: negative range -1.25\n"},
      {"nan_pose", [](const auto& d) { return map_log(d, flaser(180, "", -1, "nan 0 0")); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: x: 'nan' is not finite\n"},
      {"bad_beam_count", [](const auto& d) { return map_log(d, "FLASER many 1 2 3\n"); }, 3,
       "laserslam: error: {dir}/in.log:1: FLASER: num_readings: 'many' is not an integer\n"},
      {"bad_line_after_good_ones",
       [](const auto& d) {
         std::string text;
         for (int i = 0; i < 50; ++i) text += flaser(180);
         return map_log(d, text + "ODOM 1 2 3 4 5 6 7 h\n");
       },
       3,
       "laserslam: error: {dir}/in.log:51: ODOM: expected 10 fields (x y theta tv rv accel "
       "ipc_timestamp host logger_timestamp), got 9\n"},
      {"gzip_cut_short",
       [](const auto& d) {
         const std::string text = gzip_cut_short();
         const auto full = d / "full.gz";
         gzFile out = gzopen(full.c_str(), "wb");
         gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
         gzclose(out);
         const std::string bytes = testing::read_text_file(full);
         write_text_file(d / "in.log.gz", bytes.substr(0, bytes.size() * 2 / 3));
         std::filesystem::remove(full);
         return std::vector<std::string>{"map", "--log", (d / "in.log.gz").string(), "--out",
                                         (d / "out").string()};
       },
       3, "gzip: compressed data truncated or corrupt (unexpected end of file)\n"},
      {"unwritable_output",
       [](const auto& d) {
         write_text_file(d / "in.log", flaser(180));
         write_text_file(d / "blocker", "a file where a folder should be");
         return std::vector<std::string>{"map", "--log", (d / "in.log").string(), "--out",
                                         (d / "blocker" / "out").string()};
       },
       4, "laserslam: error: {dir}/blocker/out: cannot create output folder: Not a directory\n"},
      {"resolution_zero",
       [](const auto& d) {
         auto args = map_log(d, flaser(180));
         args.insert(args.end(), {"--resolution", "0"});
         return args;
       },
       2, "laserslam: error: option --resolution: must be > 0, got 0\n"},
      {"resolution_negative",
       [](const auto& d) {
         auto args = map_log(d, flaser(180));
         args.insert(args.end(), {"--resolution", "-0.05"});
         return args;
       },
       2, "laserslam: error: option --resolution: must be > 0, got -0.05\n"},
      {"absurd_option_override",
       [](const auto& d) {
         auto args = map_log(d, flaser(180));
         args.insert(args.end(), {"--set", "mapper.sensor_model.hit_probability=1.5"});
         return args;
       },
       2,
       "laserslam: error: option mapper.sensor_model.hit_probability: must be in [0.5, 0.999], "
       "got 1.5\n"},
      {"unknown_option_override",
       [](const auto& d) {
         auto args = map_log(d, flaser(180));
         args.insert(args.end(), {"--set", "mapper.grid.cell_size=0.1"});
         return args;
       },
       2, "laserslam: error: option mapper.grid.cell_size: unknown option\n"},
      {"config_with_unknown_key",
       [](const auto& d) {
         write_text_file(d / "c.yaml", "mapper:\n  grid:\n    resolutoin_m: 0.1\n");
         auto args = map_log(d, flaser(180));
         args.insert(args.end(), {"--config", (d / "c.yaml").string()});
         return args;
       },
       3,
       "laserslam: error: {dir}/c.yaml:3: mapper.grid.resolutoin_m: unknown option (did you "
       "mean 'mapper.grid.resolution_m'?)\n"},
      {"info_missing_file",
       [](const auto& d) {
         return std::vector<std::string>{"info", "--log", (d / "none.log").string()};
       },
       3, "laserslam: error: {dir}/none.log: no such file\n"},
  };
  return table;
}

class BadInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadInput, OneClearLineNonZeroExitNoOutput) {
  const BadInputCase& c = cases()[GetParam()];
  TemporaryDirectory dir;
  const auto arguments = c.setup(dir);
  const auto before = testing::list_files(dir.path());
  const bool out_existed = std::filesystem::exists(dir / "out");
  const auto result = run_cli(arguments);
  EXPECT_EQ(result.exit_code, c.exit_code) << c.name << ": " << result.error;
  const std::string expected = with_dir(c.message, dir);
  if (expected.rfind("laserslam: error: ", 0) == 0) {
    EXPECT_EQ(result.error, expected) << c.name;
  } else {
    EXPECT_TRUE(result.error.starts_with("laserslam: error: " + dir.path().string()));
    EXPECT_TRUE(result.error.ends_with(expected)) << c.name << ": " << result.error;
  }
  EXPECT_EQ(std::count(result.error.begin(), result.error.end(), '\n'), 1) << "one line";
  EXPECT_EQ(testing::list_files(dir.path()), before) << c.name << ": no output file left behind";
  EXPECT_EQ(std::filesystem::exists(dir / "out"), out_existed)
      << c.name << ": no empty output folder left behind";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const auto& param_info) { return cases()[param_info.param].name; });

TEST(BadInput, TableHasAtLeastFifteenCases) { EXPECT_GE(cases().size(), 15U); }

TEST(BadInput, MissingRequiredArgumentIsAUsageError) {
  const auto result = run_cli({"map", "--out", "/tmp/x"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.error.find("--log is required"), std::string::npos) << result.error;
}

TEST(BadInput, SkipBadLinesCountsThemAndStillMaps) {
  TemporaryDirectory dir;
  write_text_file(dir / "in.log",
                  flaser(180) + "FLASER 180 1 2\n" + flaser(180, "nan", 2) + flaser(180));
  const auto result = run_cli({"map", "--log", (dir / "in.log").string(), "--out",
                               (dir / "out").string(), "--skip-bad-lines", "--quiet"});
  EXPECT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.error.find("skipped 2 bad lines"), std::string::npos) << result.error;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "map.pgm"));
  EXPECT_NE(testing::read_text_file(dir / "out" / "metrics.json").find("\"bad_lines\": 2"),
            std::string::npos);
}

}  // namespace
}  // namespace laserslam
