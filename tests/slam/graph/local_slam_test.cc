#include "laserslam/slam/graph/local_slam.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/geometry/angle.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::DriveOptions;
using testing::SyntheticLog;

// The office loop's first corner, turned at 0.05 rad per scan, with the odometry stalled for
// sixteen scans in the middle of the turn (the matcher follows the turn meanwhile) and
// catching up in one jump of 0.85 rad at the seventeenth (a wheel that
// slips in a fast turn; MIT CSAIL's raw log does this at 338 s).
SyntheticLog stalled_turn() {
  DriveOptions drive;
  drive.step_m = 0.2;
  drive.rotation_step_rad = 0.05;
  SyntheticLog log = testing::office_loop_log(drive, 0.0);
  std::size_t turn = 0;  // the first scan that turns
  while (turn + 1 < log.truth.size() &&
         std::abs(Pose2::between(log.truth[turn].pose, log.truth[turn + 1].pose).theta()) < 0.05) {
    ++turn;
  }
  const std::size_t stall = turn + 4;
  for (std::size_t i = stall + 1; i <= stall + 16; ++i) {
    log.scans[i].odometry_pose = log.scans[stall].odometry_pose;
  }
  log.scans.resize(stall + 40);
  log.truth.resize(stall + 40);
  return log;
}

// Heading error of the front end at the last scan, the first scan's pose aligned with truth.
double final_heading_error_rad(const SyntheticLog& log, const LocalSlamOptions& options) {
  LocalSlam front_end(options, ScanMapOptions{}, MotionSource::kOdometry);
  Pose2 first;
  Pose2 last;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    const LocalScan local = front_end.add_scan(log.scans[i], log.scans[i].odometry_pose);
    if (i == 0) first = local.local_pose;
    last = local.local_pose;
  }
  const Pose2 estimate = Pose2::between(first, last);
  const Pose2 truth = Pose2::between(log.truth.front().pose, log.truth.back().pose);
  return std::abs(normalize_angle(estimate.theta() - truth.theta()));
}

TEST(LocalSlam, OdometryThatStallsInATurnAndJumpsIsCaughtByTheConstantVelocityHypothesis) {
  const SyntheticLog log = stalled_turn();
  LocalSlamOptions options;
  EXPECT_LT(final_heading_error_rad(log, options), 0.02) << "about a degree";
  options.second_hypothesis = false;
  EXPECT_GT(final_heading_error_rad(log, options), 0.2)
      << "the jump counted on top of the turn the matcher already followed";
}

TEST(LocalSlam, TracksTheOfficeLoopWithinACellPerTenMetres) {
  // Odometry 2 % long and turning 3 % too far: the front end alone (no loop closure) follows
  // the truth far better than the odometry.
  DriveOptions drive;
  drive.step_m = 0.2;
  drive.rotation_step_rad = 0.1;
  const SyntheticLog log = testing::office_loop_log(drive);
  LocalSlam front_end(LocalSlamOptions{}, ScanMapOptions{}, MotionSource::kOdometry);
  Trajectory estimate;
  for (const LaserScan& scan : log.scans) {
    estimate.push_back({scan.timestamp_s, front_end.add_scan(scan, scan.odometry_pose).local_pose});
  }
  const double error_m = testing::aligned_rms_error_m(estimate, log.truth);
  EXPECT_LT(error_m, 0.3) << "60 m of path";
  EXPECT_LT(error_m, testing::aligned_rms_error_m(log.odometry, log.truth) / 3.0);
  EXPECT_GT(front_end.matched_scans(), 9 * log.scans.size() / 10);
  EXPECT_LT(front_end.nodes(), log.scans.size() / 1.5) << "nodes only every 0.4 m or 0.2 rad";
}

// Behind the particle filter the front end takes the filter's path for its odometry. A filter
// that snaps onto a misaligned part of its own map turns its path in one step (0.6 rad on noisy
// ACES); the front end's match against its own submap takes the turn out, where keeping the
// filter's poses (the back end until stop 22) kept it.
TEST(LocalSlam, AnEstimatorsPathTakenForOdometryLosesTheJumpItMade) {
  DriveOptions drive;
  drive.step_m = 0.2;
  drive.rotation_step_rad = 0.1;
  SyntheticLog log = testing::office_loop_log(drive, 0.0);
  log.scans.resize(80);
  log.truth.resize(80);
  const Pose2 jump(0.0, 0.0, 0.3);
  for (std::size_t i = 40; i < log.scans.size(); ++i) {
    log.scans[i].odometry_pose =
        log.truth[39].pose * jump * Pose2::between(log.truth[39].pose, log.truth[i].pose);
  }
  for (std::size_t i = 0; i < 40; ++i) log.scans[i].odometry_pose = log.truth[i].pose;
  const Pose2 path =
      Pose2::between(*log.scans.front().odometry_pose, *log.scans.back().odometry_pose);
  const Pose2 truth = Pose2::between(log.truth.front().pose, log.truth.back().pose);
  ASSERT_NEAR(std::abs(normalize_angle(path.theta() - truth.theta())), 0.3, 1e-9);
  EXPECT_LT(final_heading_error_rad(log, LocalSlamOptions{}), 0.02);
}

}  // namespace
}  // namespace laserslam
