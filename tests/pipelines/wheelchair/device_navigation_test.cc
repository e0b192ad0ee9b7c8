// The wheelchair's closed loop against devices: the scans from the LMS1xx emulator over TCP
// (CoLa-B), the velocity commands to the emulated platform and its odometry back over the
// platform channel, the emulator moving the simulated chair by those commands. In lock-step the
// run is the in-process run: the same cycles, poses and plans, bit for bit.
#include <gtest/gtest.h>

#include <thread>

#include "laserslam/devices/device_source.h"
#include "laserslam/pipelines/live/device_emulation.h"
#include "laserslam/pipelines/wheelchair/device_platform.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

// `laserslam sim --serve lms1xx --platform-port 0` in a thread of its own.
class ServedChair {
 public:
  ServedChair(const ScenarioOptions& scenario, const DeviceEmulationOptions& options)
      : thread_([this, scenario, options] {
          serve_scenario(scenario, options, stop_, [this](const ServedEndpoints& e) {
            std::lock_guard lock(mutex_);
            endpoints_ = e;
          });
        }) {
    for (int i = 0; i < 3000 && endpoints().platform_uri.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~ServedChair() {
    stop_ = true;
    thread_.join();
  }
  ServedChair(const ServedChair&) = delete;
  ServedChair& operator=(const ServedChair&) = delete;
  ServedEndpoints endpoints() {
    std::lock_guard lock(mutex_);
    return endpoints_;
  }

 private:
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  ServedEndpoints endpoints_;
  std::thread thread_;
};

struct DeviceRun {
  NavigationRunResult result;
  LiveStatistics live;
};

DeviceRun navigate_through_devices(const ScenarioOptions& scenario, const NavigationSite& site,
                                   const NavigationTask& task, const NavigationRunOptions& options,
                                   const std::filesystem::path& recording) {
  DeviceEmulationOptions serve;
  serve.device = "lms1xx";
  serve.port = 0;
  serve.platform_port = 0;
  serve.lock_step = true;
  serve.start = task.start;
  ServedChair chair(scenario, serve);
  const ServedEndpoints endpoints = chair.endpoints();
  PlatformLink link(endpoints.platform_uri, 5.0);
  DeviceOptions device;
  device.clock = link.hello().clock;
  device.lms1xx.range_max_m = scenario.laser.range_max_m;  // the chair's LMS100 (18 m)
  DeviceSource source(open_device(parse_sensor_uri(endpoints.device_uri), device),
                      device.reconnect);
  LiveScanFeed feed(source, recording, 1000, 0.5);
  DevicePlatform platform(feed, link, {scenario.laser_mount.planar(), 5.0}, nullptr);
  DeviceRun run{run_navigation(platform, site, task, options), {}};
  feed.stop();
  feed.finish();
  run.live = platform.statistics();
  return run;
}

void expect_same(const Trajectory& a, const Trajectory& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // The LMS1xx's telegram carries its time in whole µs.
    ASSERT_NEAR(a[i].timestamp_s, b[i].timestamp_s, 0.5e-6) << what << " " << i;
    ASSERT_EQ(a[i].pose.x(), b[i].pose.x()) << what << " " << i;
    ASSERT_EQ(a[i].pose.y(), b[i].pose.y()) << what << " " << i;
    ASSERT_EQ(a[i].pose.theta(), b[i].pose.theta()) << what << " " << i;
  }
}

TEST(DeviceNavigation, LockStepLoopThroughTheEmulatorIsTheInProcessRun) {
  ScenarioOptions scenario = scenario_defaults("wheelchair-outdoor");
  scenario.seed = 2;
  NavigationRunOptions options;
  options.fastslam.seed = 2;
  options.min_task_distance_m = 8.0;  // a short task: the test runs it twice
  options.max_task_distance_m = 12.0;
  const NavigationSite site = make_navigation_site(scenario, options);
  const auto task = random_task(site, options, 2);
  ASSERT_TRUE(task);
  const NavigationRunResult in_process = run_navigation(scenario, site, *task, options);
  ASSERT_TRUE(in_process.reached) << in_process.summary();

  testing::TemporaryDirectory dir;
  const DeviceRun device =
      navigate_through_devices(scenario, site, *task, options, dir / "input.clf");
  // The emulator moved the chair by the commands: its truth reaches the goal, as in-process.
  EXPECT_TRUE(device.result.reached) << device.result.summary();
  EXPECT_EQ(device.result.collisions, 0u);
  EXPECT_EQ(device.result.summary(), in_process.summary());
  expect_same(device.result.truth, in_process.truth, "truth");
  expect_same(device.result.estimate, in_process.estimate, "estimate");
  expect_same(device.result.odometry, in_process.odometry, "odometry");
  EXPECT_EQ(device.result.planned_paths, in_process.planned_paths);
  EXPECT_DOUBLE_EQ(device.result.metrics.number("localization_rmse_m"),
                   in_process.metrics.number("localization_rmse_m"));
  // Lock-step: every scan is a control cycle, none dropped; the first is the observation.
  EXPECT_EQ(device.live.dropped, 0u);
  EXPECT_EQ(device.live.processed, in_process.truth.size());
  EXPECT_EQ(device.live.latencies_s.size(), in_process.truth.size() - 1);
}

// Real time: the scans that came while the loop was busy (here: asleep for six scan periods)
// wait; step() returns the oldest and arrived() every other one that had come by the command,
// in order, none dropped, then nothing (it does not wait for the next).
TEST(DeviceNavigation, RealTimeScansThatCameDuringASlowCycleAreAllTakenInOrder) {
  const ScenarioOptions scenario =
      scenario_for_device(scenario_defaults("wheelchair-outdoor"), "lms1xx");  // 50 Hz
  DeviceEmulationOptions serve;
  serve.device = "lms1xx";
  serve.port = 0;
  serve.platform_port = 0;
  ServedChair chair(scenario, serve);
  const ServedEndpoints endpoints = chair.endpoints();
  PlatformLink link(endpoints.platform_uri, 5.0);
  ASSERT_FALSE(link.hello().lock_step);
  DeviceOptions device;
  device.lms1xx.range_max_m = scenario.laser.range_max_m;
  DeviceSource source(open_device(parse_sensor_uri(endpoints.device_uri), device),
                      device.reconnect);
  testing::TemporaryDirectory dir;
  LiveScanFeed feed(source, dir / "input.clf", kNavigationQueueScans, 0.5);
  DevicePlatform platform(feed, link, {scenario.laser_mount.planar(), 5.0}, nullptr);

  const auto first = platform.observe();
  ASSERT_TRUE(first) << platform.end_reason();
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // a slow cycle
  std::vector<RobotStep> taken;
  if (auto reading = platform.step(0.0, 0.0)) taken.push_back(*reading);
  while (auto reading = platform.arrived()) taken.push_back(*reading);
  ASSERT_GE(taken.size(), 2u) << "no backlog after six scan periods";
  double previous_s = first->timestamp_s;
  for (const RobotStep& reading : taken) {
    EXPECT_GT(reading.timestamp_s, previous_s);
    previous_s = reading.timestamp_s;
  }
  const LiveStatistics statistics = platform.statistics();
  EXPECT_EQ(statistics.processed, 1 + taken.size());
  EXPECT_EQ(statistics.dropped, 0u);
  ASSERT_EQ(statistics.command_ages_s.size(), 1u);
  EXPECT_GE(statistics.command_ages_s[0], 0.1);  // the command came after the sleep
  feed.stop();
  feed.finish();
}

}  // namespace
}  // namespace laserslam
