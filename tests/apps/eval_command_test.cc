// `laserslam eval`: scores a trajectory file (TUM or log) against relations and/or a reference,
// writes metrics.json and per-pose error files, and fails on bad input with one clear line.
#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/io/metrics.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::read_text_file;
using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

// Poses (0,0,0) (1,0,0) (1,1,π/2) at t = 1, 2, 3 as TUM, and the same poses as a CARMEN log.
const char* kTum =
    "# t x y z qx qy qz qw\n"
    "1 0 0 0 0 0 0 1\n"
    "2 1 0 0 0 0 0 1\n"
    "3 1 1 0 0 0 0.7071067811865476 0.7071067811865476\n";
std::string carmen_log() {
  std::string text = "PARAM robot_front_laser_max 50 nohost 0\n";
  const char* poses[] = {"0 0 0", "1 0 0", "1 1 1.5707963267948966"};
  for (int i = 0; i < 3; ++i) {
    const std::string t = std::to_string(i + 1);
    text +=
        "FLASER 2 1.0 1.5 " + std::string(poses[i]) + " " + poses[i] + " " + t + " h " + t + "\n";
  }
  return text;
}
// Relation 1 holds exactly, relation 2 is off by (0.1, 0.1) m and 0.1 rad, relation 3 by 0.3 m
// and 0.2 rad (tests/eval/relation_error_test.cc works the figures out).
const char* kRelations =
    "1 2 1 0 0 0 0 0\n"
    "2 3 0.1 0.9 0 0 0 1.4707963267948966\n"
    "1 3 1 1.3 0 0 0 1.7707963267948966\n";

TEST(EvalCommand, ScoresATumTrajectoryAgainstRelations) {
  TemporaryDirectory dir;
  write_text_file(dir / "est.tum", kTum);
  write_text_file(dir / "r.relations", kRelations);
  const auto result = run_cli({"eval", "--trajectory", (dir / "est.tum").string(), "--relations",
                               (dir / "r.relations").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("abs translational error"), std::string::npos) << result.output;
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_EQ(metrics.number("relation_count"), 3.0);
  EXPECT_EQ(metrics.number("trajectory_poses"), 3.0);
  EXPECT_NEAR(metrics.number("relation_translation_error_mean_m"), 0.1471404521, 1e-9);
  EXPECT_NEAR(metrics.number("relation_translation_error_std_m"), 0.1500817479, 1e-9);
  EXPECT_NEAR(metrics.number("relation_rotation_error_mean_deg"), 5.7295779513, 1e-9);
  EXPECT_NEAR(metrics.number("relation_translation_error_squared_mean_m2"), 0.0366666667, 1e-9);
  EXPECT_NEAR(metrics.number("relation_rotation_error_squared_mean_deg2"), 54.7134391669, 1e-8);
  const std::string errors = read_text_file(dir / "out" / "relation_errors.txt");
  EXPECT_NE(errors.find("\n3 1.000000 3.000000 0.300000 11.459156\n"), std::string::npos) << errors;
}

TEST(EvalCommand, ACarmenLogScoresLikeTheSameTrajectoryAsTum) {
  TemporaryDirectory dir;
  write_text_file(dir / "est.log", carmen_log());
  write_text_file(dir / "r.relations", kRelations);
  const auto result =
      run_cli({"eval", "--trajectory", (dir / "est.log").string(), "--relations",
               (dir / "r.relations").string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_EQ(result.output, "");
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_NEAR(metrics.number("relation_translation_error_mean_m"), 0.1471404521, 1e-9);
  EXPECT_NEAR(metrics.number("relation_rotation_error_std_deg"), 5.7295779513, 1e-9);
}

TEST(EvalCommand, AbsoluteTrajectoryErrorAfterAlignment) {
  TemporaryDirectory dir;
  write_text_file(dir / "est.tum", kTum);
  // The reference is the estimate turned by 90 degrees and shifted by (5, 0): ATE 0.
  write_text_file(dir / "ref.tum",
                  "1 5 0 0 0 0 0.7071067811865476 0.7071067811865476\n"
                  "2 5 1 0 0 0 0.7071067811865476 0.7071067811865476\n"
                  "3 4 1 0 0 0 1 0\n");
  const auto result = run_cli({"eval", "--trajectory", (dir / "est.tum").string(), "--reference",
                               (dir / "ref.tum").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_LT(metrics.number("ate_rmse_m"), 1e-6);
  EXPECT_LT(metrics.number("ate_rotation_rmse_deg"), 1e-5);
  EXPECT_EQ(metrics.number("ate_matched_poses"), 3.0);
  EXPECT_NEAR(metrics.number("ate_alignment_theta_deg"), 90.0, 1e-6);
  EXPECT_NEAR(metrics.number("ate_alignment_x_m"), 5.0, 1e-6);
  EXPECT_FALSE(metrics.contains("relation_count"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "aligned_trajectory.tum"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "ate_errors.txt"));
}

struct BadEvalCase {
  std::string name;
  std::string trajectory;
  std::string relations;
  std::vector<std::string> extra;
  int exit_code;
  std::string message;  // "{dir}" stands for the input folder
};

TEST(EvalCommand, BadInputGivesOneClearLineAndNoOutput) {
  const std::vector<BadEvalCase> cases = {
      {"timestamp_not_in_trajectory",
       kTum,
       std::string(kRelations) + "3 4 1 0 0 0 0 0\n",
       {},
       3,
       "{dir}/r.relations:4: t2: timestamp 4.000000 has no pose in {dir}/est.tum (nearest pose "
       "1.000000 s away, tolerance 0.000100 s)"},
      {"malformed_relations_line",
       kTum,
       "1 2 1 0 0 0 0 0\n2 3 0.1 0.9 0 0 0\n",
       {},
       3,
       "{dir}/r.relations:2: relation: expected 8 fields (t1 t2 x y z roll pitch yaw), got 7"},
      {"non_numeric_relation",
       kTum,
       "1 2 1 0 0 0 0 0\n2 3 0.1 0.9x 0 0 0 0\n",
       {},
       3,
       "{dir}/r.relations:2: relation: y: '0.9x' is not a number"},
      {"empty_relations", kTum, "# none\n", {}, 3, "{dir}/r.relations: holds no relations"},
      {"empty_trajectory",
       "# t x y z qx qy qz qw\n",
       kRelations,
       {},
       3,
       "{dir}/est.tum: trajectory holds no poses"},
      {"malformed_trajectory",
       "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 1\n",
       kRelations,
       {},
       3,
       "{dir}/est.tum:2: TUM: expected 8 fields (t x y z qx qy qz qw), got 7"},
      {"neither_relations_nor_reference",
       kTum,
       "",
       {},
       2,
       "option --relations/--reference: give a relations file, a reference, or both"},
      {"negative_tolerance",
       kTum,
       kRelations,
       {"--tolerance", "-1"},
       2,
       "option relations.lookup.timestamp_tolerance_s: must be >= 0, got -1"},
  };
  for (const auto& c : cases) {
    TemporaryDirectory dir;
    write_text_file(dir / "est.tum", c.trajectory);
    std::vector<std::string> arguments = {"eval", "--trajectory", (dir / "est.tum").string(),
                                          "--out", (dir / "out").string()};
    if (!c.relations.empty()) {
      write_text_file(dir / "r.relations", c.relations);
      arguments.insert(arguments.end(), {"--relations", (dir / "r.relations").string()});
    }
    arguments.insert(arguments.end(), c.extra.begin(), c.extra.end());
    const auto before = testing::list_files(dir.path());
    const auto result = run_cli(arguments);
    std::string expected = "laserslam: error: " + c.message + "\n";
    for (auto at = expected.find("{dir}"); at != std::string::npos; at = expected.find("{dir}")) {
      expected.replace(at, 5, dir.path().string());
    }
    EXPECT_EQ(result.exit_code, c.exit_code) << c.name << ": " << result.error;
    EXPECT_EQ(result.error, expected) << c.name;
    EXPECT_EQ(testing::list_files(dir.path()), before) << c.name << ": no output left behind";
  }
}

TEST(EvalCommand, SkipMissingCountsTheRelationsLeftOut) {
  TemporaryDirectory dir;
  write_text_file(dir / "est.tum", kTum);
  write_text_file(dir / "r.relations", std::string(kRelations) + "3 4 1 0 0 0 0 0\n");
  const auto result =
      run_cli({"eval", "--trajectory", (dir / "est.tum").string(), "--relations",
               (dir / "r.relations").string(), "--out", (dir / "out").string(), "--skip-missing"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_EQ(metrics.number("relation_count"), 3.0);
  EXPECT_EQ(metrics.number("relation_skipped"), 1.0);
}

}  // namespace
}  // namespace laserslam
