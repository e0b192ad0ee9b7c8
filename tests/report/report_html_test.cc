#include "laserslam/report/report_html.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/report/report_json.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

RunReport small_run() {
  RunReport run;
  run.title = "slam </script><!-- a title";
  run.command = "slam";
  run.frame = "log t0=1.0";
  Trajectory poses;
  for (int i = 0; i < 5; ++i) poses.push_back({1.0 + i, Pose2(0.1 * i, 0.0, 0.0)});
  run.trajectories.push_back({"estimate", TrajectoryRole::kEstimate, poses});
  run.metrics.set("ate_rmse_m", 0.25);
  run.metrics.set("scans", 5);
  run.events.push_back(
      {"loop_closure", 3.0, Pose2(1, 2, 0), Pose2(1.1, 2, 0), "node 3", 0.9, true});
  return run;
}

TEST(ReportPage, IsSelfContainedAndItsDataReadsBack) {
  const std::string page = report_page("t", {report_json(small_run())});
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  // The title's "</script>" cannot end the data block early.
  EXPECT_EQ(page.find("</script><!--"), std::string::npos);

  const testing::TemporaryDirectory directory;
  write_report_html(directory.path(), small_run());
  const std::vector<nlohmann::json> runs = read_report_runs(directory / "report.html");
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_EQ(runs[0].at("title"), "slam </script><!-- a title");
  EXPECT_EQ(runs[0].at("trajectories")[0].at("x").size(), 5U);
  EXPECT_EQ(runs[0].at("events")[0].at("matched")[0], 1.1);
  bool found = false;
  for (const auto& row : runs[0].at("metrics")) {
    if (row.at("key") == "ate_rmse_m") {
      EXPECT_EQ(row.at("unit"), "m");
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(ReadReportRuns, RejectsAPageWithoutData) {
  const testing::TemporaryDirectory directory;
  testing::write_text_file(directory / "x.html", "<html>not ours</html>");
  EXPECT_THROW(read_report_runs(directory / "x.html"), InputError);
}

TEST(MetricUnit, NamesTheUnitOfTheKeysSuffix) {
  EXPECT_EQ(metric_unit("ate_rmse_m"), "m");
  EXPECT_EQ(metric_unit("relation_translation_error_squared_mean_m2"), "m²");
  EXPECT_EQ(metric_unit("relation_rotation_error_mean_deg"), "deg");
  EXPECT_EQ(metric_unit("wall_time_s"), "s");
  EXPECT_EQ(metric_unit("scans_per_second"), "1/s");
  EXPECT_EQ(metric_unit("peak_rss_mib"), "MiB");
  EXPECT_EQ(metric_unit("scans"), "");
  EXPECT_EQ(metric_unit("tracked_fraction"), "–");
}

}  // namespace
}  // namespace laserslam
