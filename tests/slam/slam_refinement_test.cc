// The filter's back end (slam/slam_refinement.h): every scan matched against the map, odometry
// between consecutive scans, one pose graph. Given a path that is right on average but wrong
// scan by scan (a filter's best particle), it must pull each pose back onto the truth.
#include "laserslam/slam/slam_refinement.h"

#include <gtest/gtest.h>

#include "laserslam/common/random.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::SyntheticLog;

constexpr double kJitterM = 0.06;  // per scan, per axis: a little more than a cell
constexpr double kJitterRad = 0.015;

SyntheticLog office_loop() {
  testing::DriveOptions drive;
  drive.step_m = 0.2;
  return testing::office_loop_log(drive, 0.0);
}

// The truth with independent noise on every pose.
Trajectory jittered(const Trajectory& truth) {
  Rng rng = make_rng(11, 0);
  Trajectory path = truth;
  for (auto& stamped : path) {
    stamped.pose = Pose2(stamped.pose.x() + kJitterM * standard_normal(rng),
                         stamped.pose.y() + kJitterM * standard_normal(rng),
                         stamped.pose.theta() + kJitterRad * standard_normal(rng));
  }
  return path;
}

RefinementInput input_of(const SyntheticLog& log) {
  RefinementInput input;
  input.trajectory = jittered(log.truth);
  input.odometry = log.odometry;
  for (std::size_t k = 0; k < log.scans.size(); k += 3) input.map_scans.push_back(k);
  input.laser = log.scans.front().sensor;
  return input;
}

TEST(SlamRefinement, PullsAPathThatIsWrongScanByScanBackOntoTheTruth) {
  const SyntheticLog log = office_loop();
  const SourceOpener open = [&] { return std::make_unique<testing::VectorSource>(log.scans); };
  const RefinementInput input = input_of(log);
  const RbpfOptions slam;
  // As the slam job does: the map of the filter's path is the one the scans are matched in.
  const MatchableMap map = build_map_at(open, input, slam);
  const RefinementResult refined =
      refine_trajectory(open, input, map.field, slam, RefinementOptions{});

  ASSERT_EQ(refined.trajectory.size(), log.truth.size());
  EXPECT_EQ(refined.passes, RefinementOptions{}.passes);
  EXPECT_GT(refined.constraints, log.truth.size() / 2);
  EXPECT_LT(refined.chi_squared_after, refined.chi_squared_before);
  const double before_m = testing::aligned_rms_error_m(input.trajectory, log.truth);
  const double after_m = testing::aligned_rms_error_m(refined.trajectory, log.truth);
  EXPECT_GT(before_m, 1.2 * kJitterM);  // the input really is off by more than a cell
  // Matching and odometry together: well inside one grid cell, a third of the input's error.
  EXPECT_LT(after_m, 0.5 * slam.grid.resolution_m);
  EXPECT_LT(after_m, before_m / 3.0);
}

}  // namespace
}  // namespace laserslam
