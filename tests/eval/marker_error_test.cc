#include "laserslam/eval/marker_error.h"

#include <gtest/gtest.h>

#include <numbers>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

TEST(MarkerError, HandComputedErrorsOnAKnownTrajectory) {
  // The estimate walks along +x at 1 m/s; it starts at the surveyed start pose (10, 5) facing
  // +y, so in the survey frame it walks along +y.
  const Trajectory estimate{{0.0, Pose2(0, 0, 0)}, {10.0, Pose2(10, 0, 0)}};
  const Pose2 start(10.0, 5.0, std::numbers::pi / 2);
  const std::vector<ReferenceMarker> markers{
      {"B", {10.0, 9.0}, 4.0},   // estimate at t=4: (10, 9): error 0
      {"A", {10.3, 7.0}, 2.0},   // estimate at t=2: (10, 7): error 0.3
      {"C", {9.0, 15.0}, 10.0},  // estimate at t=10: (10, 15): error 1
  };
  const MarkerErrorReport report = evaluate_markers(estimate, markers, start, "markers.txt");
  ASSERT_EQ(report.markers.size(), 3U);
  EXPECT_EQ(report.markers[0].id, "A") << "sorted by time";
  EXPECT_NEAR(report.markers[0].error_m, 0.3, 1e-9);
  EXPECT_NEAR(report.markers[1].error_m, 0.0, 1e-9);
  EXPECT_NEAR(report.markers[2].error_m, 1.0, 1e-9);
  EXPECT_NEAR(report.max_error_m, 1.0, 1e-9);
  EXPECT_NEAR(report.mean_error_m, 1.3 / 3.0, 1e-9);
  EXPECT_NEAR(report.cumulative_error_m, 1.3, 1e-9);
  EXPECT_NEAR(report.markers[1].cumulative_error_m, 0.3, 1e-9);
  EXPECT_NEAR(report.final_error_m, 1.0, 1e-9);
}

TEST(MarkerError, MarkerOutsideTheTrajectoryIsAnError) {
  const Trajectory estimate{{0.0, Pose2()}, {10.0, Pose2(10, 0, 0)}};
  const std::vector<ReferenceMarker> markers{{"M7", {0, 0}, 30.0}};
  try {
    evaluate_markers(estimate, markers, Pose2(), "m.txt");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "m.txt: M7: time 30.000000 s lies outside the estimated trajectory");
  }
}

}  // namespace
}  // namespace laserslam
