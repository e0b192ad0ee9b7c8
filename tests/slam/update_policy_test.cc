#include "laserslam/slam/update_policy.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

TEST(UpdatePolicy, FirstScanThenAfterTheLinearThreshold) {
  UpdatePolicyOptions options;
  options.linear_update_m = 0.5;
  options.angular_update_rad = 0.0;
  UpdatePolicy policy(options);
  EXPECT_TRUE(policy.should_update(Pose2(), 0.0));
  EXPECT_FALSE(policy.should_update(Pose2(0.2, 0.0, 0.0), 0.1));
  EXPECT_FALSE(policy.should_update(Pose2(0.2, 0.0, 0.0), 0.2));
  EXPECT_TRUE(policy.should_update(Pose2(0.2, 0.0, 0.0), 0.3)) << "path length 0.6 m";
  EXPECT_FALSE(policy.should_update(Pose2(0.2, 0.0, 0.0), 0.4)) << "the sum restarts";
}

TEST(UpdatePolicy, AngularThresholdSumsTurnsBothWays) {
  UpdatePolicyOptions options;
  options.linear_update_m = 0.0;
  options.angular_update_rad = 0.25;
  UpdatePolicy policy(options);
  policy.should_update(Pose2(), 0.0);
  EXPECT_FALSE(policy.should_update(Pose2(0.0, 0.0, 0.15), 1.0));
  EXPECT_TRUE(policy.should_update(Pose2(0.0, 0.0, -0.15), 2.0)) << "|0.15| + |-0.15| = 0.3";
}

TEST(UpdatePolicy, EveryNthScanAndTime) {
  UpdatePolicyOptions every;
  every.linear_update_m = 0.0;
  every.angular_update_rad = 0.0;
  every.every_nth_scan = 3;
  UpdatePolicy by_count(every);
  by_count.should_update(Pose2(), 0.0);
  EXPECT_FALSE(by_count.should_update(Pose2(), 0.1));
  EXPECT_FALSE(by_count.should_update(Pose2(), 0.2));
  EXPECT_TRUE(by_count.should_update(Pose2(), 0.3));

  UpdatePolicyOptions timed;
  timed.linear_update_m = 0.0;
  timed.angular_update_rad = 0.0;
  timed.temporal_update_s = 1.0;
  UpdatePolicy by_time(timed);
  by_time.should_update(Pose2(), 100.0);
  EXPECT_FALSE(by_time.should_update(Pose2(), 100.6));
  EXPECT_FALSE(by_time.should_update(Pose2(), 99.9)) << "a clock step back adds no time";
  EXPECT_FALSE(by_time.should_update(Pose2(), 100.2));
  EXPECT_TRUE(by_time.should_update(Pose2(), 100.6)) << "0.6 + 0.3 + 0.4 s forward";
}

TEST(UpdatePolicy, NeedsACriterion) {
  UpdatePolicyOptions options;
  options.linear_update_m = 0.0;
  options.angular_update_rad = 0.0;
  EXPECT_THROW(UpdatePolicy{options}, ConfigError);
  options.linear_update_m = -1.0;
  EXPECT_THROW(UpdatePolicy{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam
