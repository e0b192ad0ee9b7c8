#include "laserslam/sensors/imu_track.h"

#include <gtest/gtest.h>

namespace laserslam {
namespace {

ImuSample at(double t, double yaw) {
  ImuSample s;
  s.timestamp_s = t;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return s;
}

TEST(ImuTrack, InterpolatesOrientationBetweenSamples) {
  ImuTrack track;
  ASSERT_TRUE(track.add(at(1.0, 0.0)));
  ASSERT_TRUE(track.add(at(2.0, 1.0)));
  const auto q = track.orientation_at(1.25);
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR(Eigen::AngleAxisd(*q).angle(), 0.25, 1e-9);
}

TEST(ImuTrack, RejectsSamplesOutOfTimeOrder) {
  ImuTrack track;
  ASSERT_TRUE(track.add(at(1.0, 0.0)));
  EXPECT_FALSE(track.add(at(0.5, 0.0)));
  EXPECT_FALSE(track.add(at(1.0, 0.0)));
  EXPECT_EQ(track.samples().size(), 1U);
}

TEST(ImuTrack, NoOrientationOutsideTheStream) {
  ImuTrack track;
  track.add(at(1.0, 0.0));
  track.add(at(2.0, 0.0));
  EXPECT_FALSE(track.orientation_at(0.5).has_value());
  EXPECT_FALSE(track.orientation_at(2.5).has_value());
  EXPECT_TRUE(track.orientation_at(2.01).has_value()) << "within the tolerance";
}

}  // namespace
}  // namespace laserslam
