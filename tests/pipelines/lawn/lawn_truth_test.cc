// Station poses against the truth: a common shift of every station is no error of the map's
// shape, the spread about it is.
#include "laserslam/pipelines/lawn/lawn_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace laserslam {
namespace {

const std::vector<Eigen::Vector2d> kTruth = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}, {0.0, 3.0}};

TEST(StationPoseError, ACommonShiftIsNoError) {
  std::vector<Eigen::Vector2d> estimated = kTruth;
  for (auto& p : estimated) p += Eigen::Vector2d(0.3, -0.2);
  const StationPoseError error = station_pose_error(estimated, kTruth);
  EXPECT_NEAR(error.common_offset_m.x(), 0.3, 1e-12);
  EXPECT_NEAR(error.common_offset_m.y(), -0.2, 1e-12);
  EXPECT_NEAR(error.rms_m, 0.0, 1e-12);
  EXPECT_NEAR(error.worst_m, 0.0, 1e-12);
}

TEST(StationPoseError, OneStationOffIsTheSpreadAboutTheMeanOffset) {
  std::vector<Eigen::Vector2d> estimated = kTruth;
  estimated[2].y() += 0.4;  // mean offset (0, 0.1); errors about it 0.3 once, 0.1 three times
  const StationPoseError error = station_pose_error(estimated, kTruth);
  EXPECT_NEAR(error.common_offset_m.y(), 0.1, 1e-12);
  EXPECT_NEAR(error.worst_m, 0.3, 1e-12);
  EXPECT_NEAR(error.rms_m, std::sqrt((0.09 + 3 * 0.01) / 4.0), 1e-12);
}

TEST(StationPoseError, CountsMustAgree) {
  EXPECT_THROW(station_pose_error({{0.0, 0.0}}, kTruth), std::invalid_argument);
  EXPECT_EQ(station_pose_error({}, {}).worst_m, 0.0);
}

}  // namespace
}  // namespace laserslam
