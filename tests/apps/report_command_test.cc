// laserslam report: several runs' pages in one.
#include <gtest/gtest.h>

#include "laserslam/report/report_html.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

void write_run(const std::filesystem::path& directory, const std::string& frame) {
  std::filesystem::create_directories(directory);
  RunReport run;
  run.title = "slam";
  run.command = "slam";
  run.frame = frame;
  run.trajectories.push_back({"estimate", TrajectoryRole::kEstimate, {{1.0, Pose2()}}});
  run.metrics.set("scans", 1);
  write_report_html(directory, run);
}

TEST(ReportCommand, PutsTheRunsInOnePageNamedByTheirFolders) {
  const testing::TemporaryDirectory dir;
  write_run(dir / "seed1", "log t0=1.0");
  write_run(dir / "seed2", "log t0=1.0");
  const auto result =
      testing::run_cli({"report", (dir / "seed1").string(), (dir / "seed2").string(), "--out",
                        (dir / "both.html").string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  const std::vector<nlohmann::json> runs = read_report_runs(dir / "both.html");
  ASSERT_EQ(runs.size(), 2U);
  EXPECT_EQ(runs[0].at("title"), "seed1 (slam)");
  EXPECT_EQ(runs[1].at("title"), "seed2 (slam)");
  EXPECT_EQ(runs[0].at("frame"), runs[1].at("frame"));  // one map view

  const auto apart = testing::run_cli({"report", (dir / "seed1").string(),
                                       (dir / "seed2" / "report.html").string(), "--out",
                                       (dir / "apart.html").string(), "--side-by-side", "--quiet"});
  ASSERT_EQ(apart.exit_code, 0) << apart.error;
  for (const nlohmann::json& run : read_report_runs(dir / "apart.html")) {
    EXPECT_EQ(run.at("frame"), "");
  }
}

TEST(ReportCommand, NamesAFolderWithoutAReport) {
  const testing::TemporaryDirectory dir;
  const auto result =
      testing::run_cli({"report", dir.path().string(), "--out", (dir / "x.html").string()});
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.error.find("report.html"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.html"));
}

}  // namespace
}  // namespace laserslam
