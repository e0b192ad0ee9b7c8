// The lawn job end to end on synthetic gardens (tests/support/synthetic_lawn.h): what level and
// tilted scans see, repeated passes, and the input it refuses.
#include "laserslam/pipelines/lawn/lawn_job.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "laserslam/common/error.h"
#include "support/synthetic_lawn.h"

namespace laserslam {
namespace {

using testing::GardenLayout;
using testing::Mission;

constexpr double kBedLength = 2.28;
constexpr double kBedWidth = 1.03;

const LawnObject* object_near(const std::vector<LawnObject>& objects, LawnLayer layer,
                              const Eigen::Vector2d& center, double within_m) {
  const LawnObject* best = nullptr;
  for (const auto& object : objects) {
    if (object.layer != layer) continue;
    const double d = (object.fitted.rectangle.center_m - center).norm();
    if (d < within_m &&
        (best == nullptr || d < (best->fitted.rectangle.center_m - center).norm())) {
      best = &object;
    }
  }
  return best;
}

bool anything_near(const std::vector<LawnObject>& objects, const Eigen::Vector2d& center,
                   double within_m) {
  return object_near(objects, LawnLayer::kLowObject, center, within_m) != nullptr ||
         object_near(objects, LawnLayer::kObstacle, center, within_m) != nullptr;
}

testing::MissionRun garden_run(double gps_noise_m, std::uint64_t seed = 1) {
  const GardenLayout layout;
  Mission mission;
  mission.stations = testing::garden_stations(layout);
  mission.gps_noise_m = gps_noise_m;
  mission.seed = seed;
  return testing::run_mission(testing::garden(layout), mission);
}

std::string error_of(const LawnInput& input, const LawnJobOptions& options) {
  try {
    run_lawn_job(input, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LawnJob, FlowerBedIsInvisibleInLevelScansAloneAndFoundWithTiltedScans) {
  const GardenLayout layout;
  const auto run = garden_run(0.02);
  LawnJobOptions options = testing::lawn_options_for();
  options.use_tilted_scans = false;
  const LawnJobResult level = run_lawn_job(run.input, options);
  // The 0.3 m bed is below the 0.72 m laser: no object of any layer anywhere near it...
  EXPECT_FALSE(anything_near(level.objects, layout.bed, 1.5));
  // ...while the same level scans do find the table top at the laser's height.
  EXPECT_NE(object_near(level.objects, LawnLayer::kObstacle, layout.table, 0.1), nullptr);

  options.use_tilted_scans = true;
  const LawnJobResult tilted = run_lawn_job(run.input, options);
  const LawnObject* bed = object_near(tilted.objects, LawnLayer::kLowObject, layout.bed, 0.05);
  ASSERT_NE(bed, nullptr);
  EXPECT_NEAR(bed->fitted.rectangle.length_m, kBedLength, 0.015);
  EXPECT_NEAR(bed->fitted.rectangle.width_m, kBedWidth, 0.015);
  EXPECT_NEAR(bed->height_m, 0.30, 0.03);
  EXPECT_EQ(tilted.metrics.number("tilted_scans"), 6.0 * level.metrics.number("level_scans"));
}

TEST(LawnJob, ASecondPassShowsAMovedBedOnlyAtItsNewPlace) {
  const GardenLayout before;
  GardenLayout after;
  after.bed = {7.0, 5.6};
  after.bed_yaw_rad = 0.3;
  Mission first;
  first.stations = testing::garden_stations(before);
  auto run = testing::run_mission(testing::garden(before), first);
  Mission second = first;
  second.seed = 2;
  second.start_time_s = run.end_time_s + 300.0;  // a new pass (stations.new_pass_gap_s = 60 s)
  for (const auto& s : testing::garden_stations(after)) second.stations.push_back(s);
  const auto later = testing::run_mission(testing::garden(after), second);
  LawnInput& input = run.input;
  input.scans.insert(input.scans.end(), later.input.scans.begin(), later.input.scans.end());
  input.fixes.insert(input.fixes.end(), later.input.fixes.begin(), later.input.fixes.end());
  input.imu.insert(input.imu.end(), later.input.imu.begin(), later.input.imu.end());

  const LawnJobResult result = run_lawn_job(input, testing::lawn_options_for());
  EXPECT_EQ(result.metrics.number("passes"), 2.0);
  const LawnObject* bed = object_near(result.objects, LawnLayer::kLowObject, after.bed, 0.05);
  ASSERT_NE(bed, nullptr);
  EXPECT_NEAR(bed->fitted.rectangle.length_m, kBedLength, 0.015);
  EXPECT_NEAR(bed->fitted.rectangle.width_m, kBedWidth, 0.015);
  EXPECT_EQ(object_near(result.objects, LawnLayer::kLowObject, before.bed, 1.0), nullptr);
  EXPECT_EQ(result.layers.layer(result.layers.cell_of(before.bed)), LawnLayer::kFree);
}

TEST(LawnJob, ScanWithoutGimbalAngleIsAnErrorNamingIt) {
  auto run = garden_run(0.02);
  run.input.scans[9].tilt_rad.reset();
  const std::string error = error_of(run.input, testing::lawn_options_for());
  EXPECT_NE(error.find("synthetic.log:10"), std::string::npos) << error;
  EXPECT_NE(error.find("no gimbal angle"), std::string::npos) << error;
}

TEST(LawnJob, GimbalAngleOutOfTheRigsRangeIsAnErrorNamingTheScan) {
  auto run = garden_run(0.02);
  run.input.scans[4].tilt_rad = 1.2;
  const std::string error = error_of(run.input, testing::lawn_options_for());
  EXPECT_NE(error.find("synthetic.log:5"), std::string::npos) << error;
  EXPECT_NE(error.find("outside [rig.min_tilt_rad, rig.max_tilt_rad]"), std::string::npos) << error;
}

TEST(LawnJob, GpsGapLongerThanTheLimitIsAnErrorNamingTheFirstScanInIt) {
  auto run = garden_run(0.02);
  // Drop the fixes over 3 s around scan 16 (the limit is poses.max_gps_gap_s = 1 s).
  const double t = run.input.scans[15].scan.timestamp_s;
  std::erase_if(run.input.fixes,
                [&](const GpsFix& f) { return std::abs(f.timestamp_s - t) < 1.5; });
  LawnJobOptions options = testing::lawn_options_for();
  options.stations.average_pose = false;  // every scan's own pose
  const std::string error = error_of(run.input, options);
  EXPECT_NE(error.find("has no pose"), std::string::npos) << error;
  EXPECT_NE(error.find("gap"), std::string::npos) << error;
  for (std::size_t i = 0; i < run.input.scans.size(); ++i) {
    if (std::abs(run.input.scans[i].scan.timestamp_s - t) < 1.5) {
      EXPECT_NE(error.find("synthetic.log:" + std::to_string(run.input.scans[i].line) + ":"),
                std::string::npos)
          << error;
      break;
    }
  }
  // With a limit above the gap the same input maps.
  options.poses.max_gps_gap_s = 4.0;
  EXPECT_EQ(error_of(run.input, options), "");
}

TEST(LawnJob, ScanOutsideThePoseStreamsIsAnErrorNamingIt) {
  auto run = garden_run(0.02);
  LawnScan late = run.input.scans.back();
  late.scan.timestamp_s = run.end_time_s + 60.0;
  late.line = run.input.scans.size() + 1;
  run.input.scans.push_back(late);
  const std::string error = error_of(run.input, testing::lawn_options_for());
  EXPECT_NE(error.find("synthetic.log:" + std::to_string(late.line)), std::string::npos) << error;
  EXPECT_NE(error.find("has no pose"), std::string::npos) << error;
}

}  // namespace
}  // namespace laserslam
