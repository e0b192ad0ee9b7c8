// A simulation is a MeasurementSource: time-ordered, deterministic, consistent across sensors,
// and its files read back as what it yielded.
#include "laserslam/sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "laserslam/geometry/attitude.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/marker_file.h"
#include "laserslam/io/metrics.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/sim/scenario_writer.h"
#include "laserslam/sim/scenarios.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::list_files;
using testing::read_text_file;
using testing::TemporaryDirectory;

ScenarioOptions with(const std::string& name, const std::vector<std::string>& overrides = {}) {
  ScenarioOptions options = scenario_defaults(name);
  for (const auto& o : overrides) set_option(options, o);
  return options;
}

std::vector<Measurement> run_all(Simulation& sim) {
  std::vector<Measurement> all;
  while (auto m = sim.next()) all.push_back(std::move(*m));
  return all;
}

std::string kind(const Measurement& m) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, LaserScan>) return "scan";
        if constexpr (std::is_same_v<T, Odometry>) return "odom";
        if constexpr (std::is_same_v<T, ImuSample>) return "imu";
        if constexpr (std::is_same_v<T, GpsFix>) return "gps";
        if constexpr (std::is_same_v<T, TruePose>) return "truth";
        return "gimbal";
      },
      m);
}

TEST(Simulation, YieldsTimeOrderedMeasurementsAtTheirRates) {
  ScenarioRun run = make_scenario(with("lawn", {"mower.tilt_steps_deg=[10, 20]"}));
  const auto all = run_all(*run.simulation);
  std::map<std::string, int> counts;
  double last = -1.0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double t = timestamp_of(all[i]);
    EXPECT_GE(t, last);
    last = t;
    ++counts[kind(all[i])];
    // Every scan comes right after its GIMBAL state and TRUEPOS, with the same stamp.
    if (kind(all[i]) == "scan") {
      ASSERT_GE(i, 2U);
      EXPECT_EQ(kind(all[i - 1]), "truth");
      EXPECT_EQ(kind(all[i - 2]), "gimbal");
      EXPECT_EQ(timestamp_of(all[i - 2]), t);
    }
  }
  const double duration = run.simulation->end_time_s() - run.simulation->start_time_s();
  EXPECT_EQ(counts["scan"], 18 * 3);
  EXPECT_NEAR(counts["imu"], 100.0 * duration, 1.5);
  EXPECT_NEAR(counts["gps"], 5.0 * duration, 1.5);
  EXPECT_EQ(counts["odom"], 0);
  EXPECT_DOUBLE_EQ(run.simulation->fraction_consumed(), 1.0);
}

TEST(Simulation, ImuOrientationIsTheLaserAttitudeOfTheHelmet) {
  // With a noiseless IMU on the same head frame as the laser, the fused orientation at a scan
  // time is exactly the attitude the ray caster used, and gravity removed in the world frame
  // leaves the head's vertical acceleration.
  ScenarioOptions options = with("corridor-head-motion");
  options.imu = options.imu.noiseless();
  ScenarioRun run = make_scenario(options);
  const auto all = run_all(*run.simulation);
  std::map<double, Eigen::Matrix3d> laser_attitude;
  for (const ScanTruth& truth : run.simulation->scan_truth())
    laser_attitude[truth.timestamp_s] = truth.laser_pose.linear();
  int compared = 0;
  for (const auto& m : all) {
    const auto* imu = std::get_if<ImuSample>(&m);
    if (imu == nullptr) continue;
    const auto it = laser_attitude.find(imu->timestamp_s);
    if (it == laser_attitude.end()) continue;
    EXPECT_TRUE(imu->orientation->toRotationMatrix().isApprox(it->second, 1e-9));
    const Eigen::Vector3d world_acceleration =
        imu->orientation->toRotationMatrix() * imu->linear_acceleration_mps2 -
        Eigen::Vector3d(0, 0, 9.80665);
    const double h = 1e-3;
    const auto z = [&](double t) { return run.simulation->laser_pose(t).translation().z(); };
    const double expected =
        (z(imu->timestamp_s + h) - 2 * z(imu->timestamp_s) + z(imu->timestamp_s - h)) / (h * h);
    EXPECT_NEAR(world_acceleration.z(), expected, 1e-3);
    ++compared;
  }
  EXPECT_GT(compared, 400);  // the IMU at 100 Hz meets every 10 Hz scan
}

std::map<Surface, int> surfaces_seen(ScenarioRun& run) {
  run_all(*run.simulation);
  std::map<Surface, int> surfaces;
  for (const ScanTruth& truth : run.simulation->scan_truth()) {
    for (std::size_t i = 0; i < run.simulation->laser().beams(); i += 4) {
      ++surfaces[run.simulation->laser().beam_hit(*run.world, truth.laser_pose, i).surface];
    }
  }
  return surfaces;
}

TEST(Simulation, HeadMotionTiltsBeamsOntoTheCeilingAndANodOntoTheFloor) {
  // Strong head motion: looking up more than 13° puts the ceiling (0.9 m above the laser)
  // within the URG's 4 m.
  ScenarioRun strong = make_scenario(with("corridor-head-motion"));
  auto surfaces = surfaces_seen(strong);
  EXPECT_GT(surfaces[Surface::kCeiling], 300);
  EXPECT_EQ(surfaces[Surface::kFloor], 0);  // the floor needs a nod of 23°
  ScenarioRun calm = make_scenario(with("corridor-open"));
  EXPECT_EQ(surfaces_seen(calm)[Surface::kCeiling], 0);
  ScenarioRun nodding = make_scenario(with("room", {"walker.head_pitch_offset_deg=30"}));
  surfaces = surfaces_seen(nodding);
  EXPECT_GT(surfaces[Surface::kFloor], 5000);
}

TEST(Simulation, SameSeedSameStreamOtherSeedOtherNoise) {
  const auto scans = [](std::uint64_t seed) {
    ScenarioRun run = make_scenario(with("room", {"seed=" + std::to_string(seed)}));
    std::vector<float> ranges;
    while (auto m = run.simulation->next()) {
      if (const auto* scan = std::get_if<LaserScan>(&*m))
        ranges.insert(ranges.end(), scan->ranges_m.begin(), scan->ranges_m.end());
    }
    return ranges;
  };
  const auto a = scans(3);
  EXPECT_EQ(a, scans(3));
  EXPECT_NE(a, scans(4));
}

TEST(ScenarioWriter, FilesReadBackAsTheSimulatedStream) {
  TemporaryDirectory dir;
  ScenarioRun run = make_scenario(with("room"));
  const ScenarioOutput output = write_scenario(run, dir.path());
  const std::vector<std::string> expected = {
      "imu.log",   "laser.log",       "markers.txt", "metrics.json",  "scenario.yaml",
      "truth.tum", "truth_laser.tum", "world.yaml",  "world_map.pgm", "world_map.yaml"};
  EXPECT_EQ(output.files, expected);
  EXPECT_EQ(list_files(dir.path()).size(), expected.size());
  CarmenReader laser((dir / "laser.log").string());
  std::size_t scans = 0;
  std::size_t truths = 0;
  while (auto m = laser.next()) {
    if (const auto* scan = std::get_if<LaserScan>(&*m)) {
      EXPECT_EQ(scan->size(), 682U);
      EXPECT_DOUBLE_EQ(scan->range_max_m, 4.0);
      EXPECT_NEAR(scan->angle_increment_rad, 0.3515625 * M_PI / 180.0, 1e-15);
      ++scans;
    }
    if (const auto* truth = std::get_if<TruePose>(&*m)) {
      const ScanTruth& t = run.simulation->scan_truth()[truths++];
      EXPECT_TRUE(truth->pose.is_approx(t.base, 1e-12));
    }
  }
  EXPECT_EQ(scans, run.simulation->statistics().scans);
  EXPECT_EQ(truths, scans);
  CarmenReader imu((dir / "imu.log").string());
  std::size_t imu_samples = 0;
  while (auto m = imu.next()) imu_samples += std::holds_alternative<ImuSample>(*m) ? 1 : 0;
  EXPECT_EQ(imu_samples, run.simulation->statistics().imu_samples);
  const Trajectory truth = read_tum(dir / "truth.tum");
  EXPECT_EQ(truth.size(), scans);
  const auto markers = read_markers(dir / "markers.txt");
  ASSERT_EQ(markers.size(), 8U);
  EXPECT_EQ(markers[0].id, run.markers[0].id);
  EXPECT_DOUBLE_EQ(markers[0].timestamp_s, run.markers[0].timestamp_s);
  const Metrics metrics = Metrics::read(dir / "metrics.json");
  EXPECT_EQ(metrics.number("scans"), static_cast<double>(scans));
  EXPECT_NEAR(metrics.number("path_length_m"), run.path_length_m, 1e-9);
  EXPECT_GT(metrics.number("beams_per_second"), 0.0);
  // scenario.yaml is a config file for the same run.
  const std::string yaml = read_text_file(dir / "scenario.yaml");
  EXPECT_NE(yaml.find("room_size_m: [7, 8]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("model: hokuyo-urg-04lx"), std::string::npos);
}

TEST(ScenarioWriter, SameSeedGivesByteIdenticalFiles) {
  TemporaryDirectory dir;
  for (const char* out : {"a", "b", "c"}) {
    ScenarioRun run =
        make_scenario(with("lawn", {"mower.tilt_steps_deg=[10, 30]",
                                    std::string("seed=") + (out[0] == 'c' ? "8" : "7")}));
    std::filesystem::create_directories(dir / out);
    write_scenario(run, dir / out);
  }
  for (const auto& file : list_files(dir / "a")) {
    const std::string name = file.filename().string();
    if (name == "metrics.json") continue;  // holds wall times
    EXPECT_EQ(read_text_file(file), read_text_file(dir / "b" / name)) << name;
  }
  EXPECT_NE(read_text_file(dir / "a" / "laser.log"), read_text_file(dir / "c" / "laser.log"));
  EXPECT_NE(read_text_file(dir / "a" / "gps.log"), read_text_file(dir / "c" / "gps.log"));
}

TEST(ScenarioWriter, WheelchairLogCarriesOdometryThatDriftsFromTheTruth) {
  TemporaryDirectory dir;
  ScenarioRun run =
      make_scenario(with("wheelchair-outdoor", {"laser.beams=91", "laser.angle_increment_deg=3"}));
  write_scenario(run, dir.path());
  CarmenReader reader((dir / "laser.log").string());
  Pose2 last_truth;
  Pose2 last_odometry;
  std::size_t odometry = 0;
  while (auto m = reader.next()) {
    if (const auto* truth = std::get_if<TruePose>(&*m)) {
      last_truth = truth->pose;
      last_odometry = truth->odometry_pose;
    }
    if (const auto* scan = std::get_if<LaserScan>(&*m)) {
      EXPECT_TRUE(scan->laser_offset.is_approx(Pose2(0.35, 0, 0), 1e-9));
    }
    odometry += std::holds_alternative<Odometry>(*m) ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(odometry),
              20.0 * (run.simulation->end_time_s() - run.simulation->start_time_s()), 2.0);
  // Odometry starts at the identity; the start pose maps it into the world.
  const Pose2 start = run.simulation->scan_truth().front().base;
  const double drift = ((start * last_odometry).translation() - last_truth.translation()).norm();
  EXPECT_GT(drift, 0.1);   // noisy ...
  EXPECT_LT(drift, 15.0);  // ... but odometry
}

}  // namespace
}  // namespace laserslam
