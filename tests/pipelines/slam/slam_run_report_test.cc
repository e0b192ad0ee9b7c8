// The slam job's report: what a SlamJobResult puts on the page's time line and map (the loop
// closures the back end fills in, docs/report.md "Data").
#include <gtest/gtest.h>

#include "laserslam/pipelines/slam/slam_job_report.h"
#include "laserslam/report/report_json.h"

namespace laserslam {
namespace {

SlamJobResult result_with_closures(bool with_filter) {
  SlamJobResult result;
  for (int i = 0; i < 10; ++i) {
    result.trajectory.push_back({100.0 + i, Pose2(0.5 * i, 0.0, 0.0)});
    if (with_filter) {
      result.statistics.neff.push_back({static_cast<std::size_t>(i), 100.0 + i, 30.0 - i, i == 4});
    }
  }
  // Node 8 matched where node 1 was (accepted); node 9 matched 2 m off and down-weighted.
  result.loop_closure_marks.push_back(
      {108.0, Pose2(4.0, 0.0, 0.0), Pose2(4.05, 0.1, 0.01), 1.0, 0.71});
  result.loop_closure_marks.push_back(
      {109.0, Pose2(4.5, 0.0, 0.0), Pose2(6.5, 0.0, 0.0), 0.02, 0.40});
  return result;
}

std::vector<ReportEvent> events_of_kind(const RunReport& run, const std::string& kind) {
  std::vector<ReportEvent> events;
  for (const ReportEvent& event : run.events) {
    if (event.kind == kind) events.push_back(event);
  }
  return events;
}

TEST(SlamRunReport, PutsEveryLoopClosureOnTheTimeLineWithItsPosesAndStatus) {
  const RunReport run = slam_run_report(result_with_closures(true), SlamJobOptions{});
  const std::vector<ReportEvent> closures = events_of_kind(run, "loop_closure");
  ASSERT_EQ(closures.size(), 2U);
  EXPECT_EQ(closures[0].timestamp_s, 108.0);
  ASSERT_TRUE(closures[0].pose && closures[0].matched_pose);
  EXPECT_EQ(closures[0].pose->x(), 4.0);
  EXPECT_EQ(closures[0].matched_pose->y(), 0.1);
  EXPECT_TRUE(closures[0].accepted);
  EXPECT_FALSE(closures[1].accepted);  // weight 0.02 < LoopClosureMark::kDownWeightedBelow
  EXPECT_EQ(closures[1].weight, 0.02);
  EXPECT_EQ(events_of_kind(run, "resampling").size(), 1U);  // the filter's, kept beside them
  ASSERT_FALSE(run.series.empty());
  EXPECT_EQ(run.series[0].lines[0].name, "N_eff");

  const nlohmann::json json = report_json(run);
  int down_weighted = 0;
  for (const auto& event : json.at("events")) {
    if (event.at("kind") == "loop_closure" && !event.at("accepted").get<bool>()) {
      ++down_weighted;
      EXPECT_EQ(event.at("matched")[0], 6.5);
      EXPECT_EQ(event.at("weight"), 0.02);
    }
  }
  EXPECT_EQ(down_weighted, 1);
}

TEST(SlamRunReport, WithoutAFilterTheTimeLineIsTheLoopClosures) {
  const RunReport run = slam_run_report(result_with_closures(false), SlamJobOptions{});
  ASSERT_EQ(run.series.size(), 1U);
  EXPECT_TRUE(run.series[0].timeline);
  EXPECT_EQ(run.series[0].lines[0].x, (std::vector<double>{108.0, 109.0}));
  EXPECT_EQ(events_of_kind(run, "loop_closure").size(), 2U);
  EXPECT_TRUE(events_of_kind(run, "resampling").empty());
}

TEST(SlamRunReport, WithoutClosuresShowsTheFiltersTimeLineOnly) {
  SlamJobResult result = result_with_closures(true);
  result.loop_closure_marks.clear();
  const RunReport run = slam_run_report(result, SlamJobOptions{});
  EXPECT_TRUE(events_of_kind(run, "loop_closure").empty());
  ASSERT_EQ(run.series.size(), 1U);
  EXPECT_EQ(run.series[0].lines[0].y.size(), 10U);
}

}  // namespace
}  // namespace laserslam
