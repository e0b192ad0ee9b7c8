// `laserslam headslam --sensor` and `laserslam navigate --sensor --platform` end to end against
// `laserslam sim --serve`: the helmet on the emulated UST-10LX with the IMU log the emulator
// writes beside it, the wheelchair's closed loop through the LMS1xx emulator and the platform
// channel (lock-step: the in-process run exactly; real time: SIGINT ends it with its outputs).
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "background_cli.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/live/device_emulation.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"
#include "laserslam/sim/simulation.h"
#include "support/run_mcap_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::BackgroundCli;
using testing::read_scans;
using testing::read_text_file;
using testing::run_cli;
using testing::served_platform_uri;
using testing::served_uri;

nlohmann::json metrics_of(const std::filesystem::path& directory) {
  return nlohmann::json::parse(read_text_file(directory / "metrics.json"));
}

void wait_for_scans(const std::filesystem::path& log, std::size_t count) {
  for (int i = 0; i < 600 && read_scans(log).size() < count; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// The helmet's walk served as a UST-10LX (seed 3, three times faster than real time, on the
// device clock) with the IMU logger writing `imu_log` beside it.
std::vector<std::string> served_walk(const std::filesystem::path& imu_log) {
  return {"sim",
          "--scenario",
          "corridor-open",
          "--laser",
          "hokuyo-ust-10lx",
          "--serve",
          "urg",
          "--port",
          "0",
          "--seed",
          "3",
          "--imu-log",
          imu_log.string(),
          "--clock",
          "device",
          "--time-scale",
          "3"};
}

// The served walk's truth (what `sim --laser hokuyo-ust-10lx --serve urg` walks), scan by scan,
// on the device's clock (s since the first scan).
Trajectory served_walk_truth(std::uint64_t seed, double until_s) {
  ScenarioOptions scenario = scenario_defaults("corridor-open");
  const double rate = scenario.laser.scan_rate_hz;
  scenario.laser = hokuyo_ust_10lx();
  scenario.laser.scan_rate_hz = rate;  // as `sim --laser` does, before the device's own rate
  scenario.seed = seed;
  ScenarioRun run = make_scenario(scenario_for_device(scenario, "urg"));
  Trajectory truth;
  while (auto m = run.simulation->next()) {
    if (const auto* pose = std::get_if<TruePose>(&*m)) {
      if (!truth.empty() && pose->timestamp_s - truth.front().timestamp_s > until_s) break;
      truth.push_back({pose->timestamp_s, pose->pose});
    }
  }
  const double t0 = truth.front().timestamp_s;
  for (auto& stamped : truth) stamped.timestamp_s -= t0;
  return truth;
}

// Largest distance of `trajectory` from the truth at the truth's stamps (the URG's are in ms).
double max_error_m(const Trajectory& trajectory, const Trajectory& truth) {
  double worst = 0.0;
  std::size_t j = 0;
  for (const auto& pose : trajectory) {
    while (j < truth.size() && truth[j].timestamp_s < pose.timestamp_s - 0.6e-3) ++j;
    if (j == truth.size()) break;
    EXPECT_NEAR(truth[j].timestamp_s, pose.timestamp_s, 0.6e-3);
    worst = std::max(worst, (pose.pose.translation() - truth[j].pose.translation()).norm());
  }
  return worst;
}

TEST(LiveDeviceCli, HeadslamOnTheUstAndAGrowingImuLogEndsOnSigintLikeAFileRun) {
  testing::TemporaryDirectory dir;
  const auto served_imu = dir / "imu-served.log";
  BackgroundCli emulator(served_walk(served_imu));
  const std::string uri = served_uri(emulator);
  ASSERT_EQ(uri.rfind("urg://127.0.0.1:", 0), 0u) << emulator.error_output();
  const Trajectory truth = served_walk_truth(3, 20.0);
  const Pose2 start = truth.front().pose;  // the surveyed start: the filter's frame is the truth's
  const std::vector<std::string> settings = {
      "--particles", "10",
      "--set",       "start_x_m=" + number(start.x()),
      "--set",       "start_y_m=" + number(start.y()),
      "--set",       "start_theta_rad=" + number(start.theta())};
  const auto live = dir / "live";
  std::vector<std::string> arguments = {"headslam",   "--sensor",          uri + "?clock=device",
                                        "--imu",      served_imu.string(), "--out",
                                        live.string()};
  arguments.insert(arguments.end(), settings.begin(), settings.end());
  BackgroundCli slam(arguments);
  wait_for_scans(live / "input.clf", 240);  // 6 s of the walk
  slam.signal(SIGINT);
  ASSERT_EQ(slam.wait(120.0), 0) << slam.error_output();

  const std::size_t recorded = read_scans(live / "input.clf").size();
  ASSERT_GE(recorded, 240u);
  const auto m = metrics_of(live);
  EXPECT_EQ(m.at("live_scans_received").get<std::size_t>(), recorded);
  EXPECT_GT(m.at("live_scans_processed").get<std::size_t>(), 0u);
  EXPECT_EQ(m.at("live_scans_processed").get<std::size_t>() +
                m.at("live_scans_dropped").get<std::size_t>(),
            recorded);
  EXPECT_EQ(m.at("scans_without_imu").get<int>(), 0);  // the IMU copy covers every scan
  for (const char* output : {"map.pgm", "map.yaml", "map.png", "trajectory.tum", "odometry.tum"}) {
    EXPECT_TRUE(std::filesystem::exists(live / output)) << output;
  }
  // The IMU copy holds the served samples, line for line, up to where the run stopped.
  const std::string copy = read_text_file(live / "imu.log");
  const std::string first_sample = copy.substr(copy.find("\nIMU ") + 1, 60);
  EXPECT_NE(read_text_file(served_imu).find(first_sample), std::string::npos);

  // The back end is `headslam --log input.clf --imu imu.log`: the same files.
  arguments = {"headslam",
               "--log",
               (live / "input.clf").string(),
               "--imu",
               (live / "imu.log").string(),
               "--out",
               (dir / "file").string()};
  arguments.insert(arguments.end(), settings.begin(), settings.end());
  const auto file = run_cli(arguments);
  ASSERT_EQ(file.exit_code, 0) << file.error;
  for (const char* output : {"trajectory.tum", "odometry.tum", "map.pgm"}) {
    EXPECT_EQ(read_text_file(live / output), read_text_file(dir / "file" / output)) << output;
  }

  // Against the simulator's truth: SLAM may err by the step odometry's own error plus what its
  // motion noise lets a particle wander (3σ of srr per metre over updates every linear_update_m;
  // tests/apps/headslam_command_test.cc).
  const Trajectory trajectory = read_tum(live / "trajectory.tum");
  const Trajectory odometry = read_tum(live / "odometry.tum");
  ASSERT_EQ(trajectory.size(), recorded);
  Trajectory walked;
  for (const auto& pose : truth) {
    if (pose.timestamp_s <= trajectory.back().timestamp_s) walked.push_back(pose);
  }
  const HeadSlamOptions ours = headslam_laserslam_options();
  const double allowance = max_error_m(odometry, truth) +
                           3.0 * ours.slam.motion.translation_per_translation *
                               std::sqrt(path_length_m(walked) * ours.slam.update.linear_update_m);
  EXPECT_GT(path_length_m(walked), 4.0);  // it walked
  EXPECT_LE(max_error_m(trajectory, truth), allowance);
  std::cout << "walked " << path_length_m(walked) << " m, error " << max_error_m(trajectory, truth)
            << " m, allowed " << allowance << " m (odometry's " << max_error_m(odometry, truth)
            << " m)\n";
}

// The lines of a text file that start with `prefix`.
std::vector<std::string> lines_starting(const std::filesystem::path& path,
                                        const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream text(read_text_file(path));
  for (std::string line; std::getline(text, line);) {
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  }
  return lines;
}

TEST(LiveDeviceCli, RecordWithImuMergesTheLoggersSamplesInTimeOrderAndHeadslamReadsTheOneLog) {
  testing::TemporaryDirectory dir;
  const auto served_imu = dir / "imu-served.log";
  BackgroundCli emulator(served_walk(served_imu));
  const std::string uri = served_uri(emulator);
  ASSERT_EQ(uri.rfind("urg://127.0.0.1:", 0), 0u) << emulator.error_output();
  const auto recording = dir / "helmet.clf";
  const auto record =
      run_cli({"record", "--sensor", uri + "?clock=device", "--imu", served_imu.string(), "--out",
               recording.string(), "--max-scans", "80", "--quiet"});
  ASSERT_EQ(record.exit_code, 0) << record.error;

  // Every sample the logger wrote, line for line, from its first up to past the last scan.
  const auto recorded_imu = lines_starting(recording, "IMU ");
  const auto served = lines_starting(served_imu, "IMU ");
  ASSERT_FALSE(recorded_imu.empty());
  ASSERT_LE(recorded_imu.size(), served.size());
  EXPECT_TRUE(std::equal(recorded_imu.begin(), recorded_imu.end(), served.begin()));
  // In time order with the scans: no sample written before a scan is stamped after it, and the
  // last sample covers the last scan.
  auto source = open_log(recording.string());
  std::size_t scans = 0;
  double newest_imu_s = -1e300;
  double last_scan_s = 0.0;
  while (auto m = source->next()) {
    if (const auto* sample = std::get_if<ImuSample>(&*m)) newest_imu_s = sample->timestamp_s;
    if (const auto* scan = std::get_if<LaserScan>(&*m)) {
      EXPECT_LE(newest_imu_s, scan->timestamp_s) << "scan " << scans;
      last_scan_s = scan->timestamp_s;
      ++scans;
    }
  }
  EXPECT_EQ(scans, 80u);
  EXPECT_GE(newest_imu_s, last_scan_s);

  // One log for the helmet: `headslam --log` finds the IMU in it, for every scan.
  const auto out = dir / "headslam";
  const auto slam = run_cli({"headslam", "--log", recording.string(), "--out", out.string(),
                             "--particles", "5", "--quiet"});
  ASSERT_EQ(slam.exit_code, 0) << slam.error;
  const auto m = metrics_of(out);
  EXPECT_EQ(m.at("scans").get<std::size_t>(), 80u);
  EXPECT_EQ(m.at("scans_without_imu").get<int>(), 0);
  EXPECT_EQ(read_tum(out / "trajectory.tum").size(), 80u);
  // run.mcap: the one log read once, so every recorded IMU line is one /imu message.
  const testing::DecodedRun run = testing::read_run_mcap(out / "run.mcap");
  EXPECT_EQ(run.messages.at("/scan"), 80u);
  EXPECT_EQ(run.messages.at("/imu"), recorded_imu.size());
  testing::expect_path_matches_tum(run, out / "trajectory.tum");
}

TEST(LiveDeviceCli, HeadslamAndSlamOnASensorRefuseTheLivePageBeforeConnecting) {
  testing::TemporaryDirectory dir;
  const auto out = dir / "helmet";
  const auto result =
      run_cli({"headslam", "--sensor", "urg://127.0.0.1:1", "--imu", (dir / "imu.log").string(),
               "--serve", "0", "--out", out.string(), "--quiet"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.error.find("--serve: not with --sensor"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto slam = run_cli({"slam", "--sensor", "lms1xx://127.0.0.1:1", "--serve", "0", "--out",
                             (dir / "slam").string(), "--quiet"});
  EXPECT_EQ(slam.exit_code, 2);
  EXPECT_NE(slam.error.find("--serve: not with --sensor"), std::string::npos) << slam.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "slam"));
}

// A short seeded task on wheelchair-outdoor, as --start X,Y,DEG and --goal X,Y.
struct Task {
  std::string start;
  std::string goal;
};

Task short_task(std::uint64_t seed) {
  NavigationRunOptions options;
  options.min_task_distance_m = 8.0;
  options.max_task_distance_m = 12.0;
  const auto task = random_task(
      make_navigation_site(scenario_defaults("wheelchair-outdoor"), options), options, seed);
  EXPECT_TRUE(task);
  return {number(task->start.x()) + "," + number(task->start.y()) + "," +
              number(rad_to_deg(task->start.theta())),
          number(task->goal.x()) + "," + number(task->goal.y())};
}

TEST(LiveDeviceCli, NavigateInLockStepThroughTheEmulatorWritesTheInProcessRun) {
  testing::TemporaryDirectory dir;
  const Task task = short_task(2);
  const auto in_process =
      run_cli({"navigate", "--scenario", "wheelchair-outdoor", "--seed", "2", "--start", task.start,
               "--goal", task.goal, "--out", (dir / "in-process").string()});
  ASSERT_EQ(in_process.exit_code, 0) << in_process.error;

  BackgroundCli emulator({"sim", "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port",
                          "0", "--platform-port", "0", "--lock-step", "--start", task.start,
                          "--seed", "2"});
  const std::string uri = served_uri(emulator);
  const std::string platform = served_platform_uri(emulator);
  ASSERT_EQ(platform.rfind("tcp://127.0.0.1:", 0), 0u) << emulator.error_output();
  const auto out = dir / "device";
  const auto device =
      run_cli({"navigate", "--scenario", "wheelchair-outdoor", "--seed", "2", "--start", task.start,
               "--goal", task.goal, "--sensor", uri + "?range_max_m=18", "--platform", platform,
               "--out", out.string()});
  ASSERT_EQ(device.exit_code, 0) << device.error;
  EXPECT_NE(device.output.find("goal reached"), std::string::npos) << device.output;
  for (const char* output :
       {"trajectory.tum", "truth.tum", "odometry.tum", "plans.json", "landmarks.json"}) {
    EXPECT_EQ(read_text_file(out / output), read_text_file(dir / "in-process" / output)) << output;
  }
  const auto m = metrics_of(out);
  EXPECT_TRUE(m.at("reached").get<bool>());
  EXPECT_EQ(m.at("live_scans_dropped").get<int>(), 0);
  EXPECT_EQ(m.at("live_scans_processed").get<int>(), m.at("cycles").get<int>() + 1);
  // The recording holds every scan with the platform's odometry and truth beside it.
  const std::string recording = read_text_file(out / "input.clf");
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = recording.find("\n" + what); at != std::string::npos;
         at = recording.find("\n" + what, at + 1)) {
      ++n;
    }
    return static_cast<int>(n);
  };
  EXPECT_EQ(count("ROBOTLASER1 "), m.at("live_scans_received").get<int>());
  EXPECT_EQ(count("ODOM "), m.at("live_scans_processed").get<int>());
  EXPECT_EQ(count("TRUEPOS "), m.at("live_scans_processed").get<int>());
}

TEST(LiveDeviceCli, NavigateInRealTimeEndsOnSigintWithItsOutputs) {
  testing::TemporaryDirectory dir;
  const Task task = short_task(2);
  BackgroundCli emulator({"sim", "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port",
                          "0", "--platform-port", "0", "--start", task.start, "--seed", "2"});
  const std::string uri = served_uri(emulator);
  const std::string platform = served_platform_uri(emulator);
  ASSERT_EQ(platform.rfind("tcp://127.0.0.1:", 0), 0u) << emulator.error_output();
  const auto out = dir / "live";
  BackgroundCli navigate({"navigate", "--scenario", "wheelchair-outdoor", "--seed", "2", "--start",
                          task.start, "--goal", task.goal, "--sensor", uri, "--platform", platform,
                          "--out", out.string(), "--quiet"});
  wait_for_scans(out / "input.clf", 50);  // one second of the LMS1xx's 50 Hz
  navigate.signal(SIGINT);
  ASSERT_EQ(navigate.wait(60.0), 0) << navigate.error_output();
  const auto m = metrics_of(out);
  EXPECT_EQ(m.at("stopped_by").get<std::string>(), "interrupted");
  const auto received = m.at("live_scans_received").get<std::size_t>();
  const auto processed = m.at("live_scans_processed").get<std::size_t>();
  EXPECT_GE(received, 50u);
  EXPECT_GT(processed, 0u);
  EXPECT_LE(processed + m.at("live_scans_dropped").get<std::size_t>(), received);
  // One pose per reading localized: the first, one per control cycle, and the readings a slow
  // cycle left waiting (caught up before the next command; how many depends on the machine).
  const std::size_t poses = read_tum(out / "trajectory.tum").size();
  EXPECT_EQ(read_tum(out / "truth.tum").size(), poses);
  EXPECT_GE(poses, m.at("cycles").get<std::size_t>() + 1);
  EXPECT_LE(poses, processed);
  EXPECT_TRUE(std::filesystem::exists(out / "navigation.png"));
  EXPECT_NE(navigate.error_output().find("connected"), std::string::npos);
}

TEST(LiveDeviceCli, NavigateWithoutAPlatformOrWithARefusedOneSaysSoAndWritesNothing) {
  testing::TemporaryDirectory dir;
  const auto out = dir / "nav";
  const Task task = short_task(2);  // a reachable goal: what fails is the device, not the task
  const std::vector<std::string> base = {"navigate", "--scenario", "wheelchair-outdoor",
                                         "--start",  task.start,   "--goal",
                                         task.goal,  "--out",      out.string()};
  auto arguments = base;
  arguments.insert(arguments.end(), {"--sensor", "lms1xx://127.0.0.1:1"});
  const auto alone = run_cli(arguments);
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.error.find("--platform: a device run needs both --sensor and --platform"),
            std::string::npos)
      << alone.error;
  arguments.insert(arguments.end(), {"--platform", "tcp://127.0.0.1:1"});
  const auto refused = run_cli(arguments);
  EXPECT_EQ(refused.exit_code, 5);
  EXPECT_NE(refused.error.find("127.0.0.1:1"), std::string::npos) << refused.error;
  EXPECT_NE(refused.error.find("refused"), std::string::npos) << refused.error;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace laserslam
