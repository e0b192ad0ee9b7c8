// Live processing on a device stream: scans received / processed / dropped and the latency from
// a telegram's last byte to its pose, for
//   slam      the wheelchair's LMS1xx (50 Hz, CoLa-B over TCP) and a UST-10LX (40 Hz, SCIP 2.0)
//   headslam  the helmet's UST-10LX (40 Hz) with the IMU log the emulator writes beside it
//   navigate  the wheelchair's closed loop on the LMS1xx (50 Hz) and the platform channel in
//             real time (the emulator moves the chair by the navigator's commands)
// served by the emulators from the simulator in this process, the live front end on the other
// side. One line per configuration:
//
//   live_latency_runner [--seconds S] [--particles N] [--queue N] [--max-scan-age S]
//                       [--only slam|headslam|navigate]
//
// --queue: how many scans may wait for the estimator (live.queue_scans, default 25) before the
// oldest is dropped; a queue of 1 drops the scans that arrive during a filter update.
// --max-scan-age: navigate's bound on the age of a scan the loop takes (DevicePlatformOptions::
// max_scan_age_s, default 0.25 s); the scans a slow control cycle leaves waiting are caught up
// before the next command. navigate also prints the loop thread's CPU time per control cycle
// and the age of the newest scan when each command is sent.
//
// On a shared machine the wall-clock latencies and drop counts are "under load" figures; the
// CPU time per processed scan (driver, recording, estimator; the emulator's thread apart) is the
// steadier number.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "laserslam/devices/device_source.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/helmet/live_headslam.h"
#include "laserslam/pipelines/live/device_emulation.h"
#include "laserslam/pipelines/live/live_slam.h"
#include "laserslam/pipelines/wheelchair/device_platform.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/scenarios.h"

namespace {

using namespace laserslam;

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec / 1e9;
}

// The process CPU time between consecutive processed scans (called once per processed scan, from
// the live loop's progress callback): what one scan costs the driver, the recording and the
// filter with its worker threads, independent of how many other processes share the cores (time
// spent waiting costs none). The emulator's thread, in this process too, adds its ~0.5 ms.
class ScanCpuMeter {
 public:
  void scan_done() {
    const double now = cpu_seconds();
    if (last_s_ >= 0.0) costs_s_.push_back(now - last_s_);
    last_s_ = now;
  }
  const std::vector<double>& costs_s() const { return costs_s_; }

 private:
  double last_s_ = -1.0;
  std::vector<double> costs_s_;
};

// The navigation loop's platform, measured: the loop thread's CPU time from one command to the
// next (navigation, steering, localization and mapping of every reading taken, a grid rebuild;
// the waiting for a scan costs none) and the readings caught up after a slow cycle.
class MeteredPlatform : public NavigationPlatform {
 public:
  explicit MeteredPlatform(DevicePlatform& platform) : platform_(&platform) {}
  std::optional<RobotStep> observe() override { return returned(platform_->observe()); }
  std::optional<RobotStep> step(double speed_mps, double turn_rate_radps) override {
    cycle_costs_s_.push_back(thread_cpu_seconds() - cycle_start_s_);
    return returned(platform_->step(speed_mps, turn_rate_radps));
  }
  std::optional<RobotStep> arrived() override {
    auto reading = platform_->arrived();
    if (reading) ++caught_up_;
    return reading;
  }
  void localized(const Pose2& estimate) override { platform_->localized(estimate); }
  double time_s() const override { return platform_->time_s(); }
  double speed_mps() const override { return platform_->speed_mps(); }
  std::size_t collisions() const override { return platform_->collisions(); }
  double path_length_m() const override { return platform_->path_length_m(); }
  bool has_truth() const override { return platform_->has_truth(); }
  std::string end_reason() const override { return platform_->end_reason(); }

  const std::vector<double>& cycle_costs_s() const { return cycle_costs_s_; }
  std::size_t caught_up() const { return caught_up_; }

 private:
  std::optional<RobotStep> returned(std::optional<RobotStep> reading) {
    cycle_start_s_ = thread_cpu_seconds();
    return reading;
  }
  DevicePlatform* platform_;
  double cycle_start_s_ = 0.0;
  std::vector<double> cycle_costs_s_;
  std::size_t caught_up_ = 0;
};

// An emulator in a thread of its own, until stopped.
class Emulator {
 public:
  Emulator(const ScenarioOptions& scenario, const DeviceEmulationOptions& options)
      : thread_([this, scenario, options] {
          serve_scenario(scenario, options, stop_, [this](const ServedEndpoints& e) {
            std::lock_guard lock(mutex_);
            endpoints_ = e;
            ready_ = true;
          });
          cpu_s_ = thread_cpu_seconds();
        }) {
    while (!is_ready()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ~Emulator() { stop(); }
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;
  ServedEndpoints endpoints() {
    std::lock_guard lock(mutex_);
    return endpoints_;
  }
  // Stops it; the CPU time its thread used.
  double stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return cpu_s_;
  }

 private:
  bool is_ready() {
    std::lock_guard lock(mutex_);
    return ready_;
  }
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  ServedEndpoints endpoints_;
  bool ready_ = false;
  double cpu_s_ = 0.0;
  std::thread thread_;
};

ScenarioOptions device_scenario(const std::string& name, const std::string& laser,
                                const std::string& device) {
  ScenarioOptions scenario = scenario_defaults(name);
  if (!laser.empty()) scenario.laser = *laser_model_preset(laser);
  return scenario_for_device(scenario, device);
}

void report(const std::string& label, const LiveStatistics& s, double cpu_s, double emulator_s,
            const ScanCpuMeter* meter = nullptr) {
  std::printf(
      "%-34s received %5zu processed %5zu dropped %4zu  latency median %6.1f ms p99 %6.1f ms  "
      "wall %.1f s  CPU %.1f s (%.2f ms per processed scan; emulator %.1f s apart)\n",
      label.c_str(), s.received, s.processed, s.dropped, 1e3 * percentile(s.latencies_s, 0.5),
      1e3 * percentile(s.latencies_s, 0.99), s.wall_s, cpu_s,
      s.processed ? 1e3 * cpu_s / static_cast<double>(s.processed) : 0.0, emulator_s);
  if (meter != nullptr && !meter->costs_s().empty()) {
    const auto& costs = meter->costs_s();
    std::printf("  CPU per processed scan: median %.1f ms, p99 %.1f ms, max %.1f ms\n",
                1e3 * percentile(costs, 0.5), 1e3 * percentile(costs, 0.99),
                1e3 * *std::max_element(costs.begin(), costs.end()));
  }
  std::fflush(stdout);
}

std::filesystem::path scratch(const std::string& name) {
  auto directory = std::filesystem::temp_directory_path() / ("laserslam-live-bench-" + name);
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

void run_slam(const std::string& label, const ScenarioOptions& scenario, const std::string& device,
              double seconds, std::size_t particles, std::size_t queue) {
  DeviceEmulationOptions serve;
  serve.device = device;
  serve.port = 0;
  Emulator emulator(scenario, serve);
  DeviceOptions options;
  DeviceSource source(open_device(parse_sensor_uri(emulator.endpoints().device_uri), options),
                      options.reconnect);
  source.set_end_time(steady_seconds() + seconds);
  SlamJobOptions slam;
  slam.slam.particles = particles;
  slam.slam.motion_source = MotionSource::kNone;
  LiveSlamOptions live;
  live.snapshot_interval_s = 0.0;
  live.queue_scans = queue;
  const auto directory = scratch(device);
  ScanCpuMeter meter;
  const double cpu_before = cpu_seconds();
  const LiveStatistics statistics =
      run_live_front_end(source, slam, live, directory, directory / "input.clf",
                         [&](const LiveSlamProgress&) { meter.scan_done(); });
  source.close();
  const double emulator_cpu = emulator.stop();
  report(label, statistics, cpu_seconds() - cpu_before - emulator_cpu, emulator_cpu, &meter);
  std::filesystem::remove_all(directory);
}

void run_headslam_live(double seconds, std::size_t particles, std::size_t queue) {
  const auto directory = scratch("headslam");
  DeviceEmulationOptions serve;
  serve.device = "urg";
  serve.port = 0;
  serve.imu_log = (directory / "served-imu.log").string();
  Emulator emulator(device_scenario("corridor-open", "hokuyo-ust-10lx", "urg"), serve);
  DeviceOptions options;
  DeviceSource source(open_device(parse_sensor_uri(emulator.endpoints().device_uri), options),
                      options.reconnect);
  source.set_end_time(steady_seconds() + seconds);
  HeadSlamOptions head = headslam_preset("laserslam");
  head.slam.particles = particles;
  LiveHeadSlamOptions live;
  live.live.snapshot_interval_s = 0.0;
  live.live.queue_scans = queue;
  GrowingLog imu(serve.imu_log);
  ScanCpuMeter meter;
  const double cpu_before = cpu_seconds();
  const LiveHeadSlamStatistics statistics = run_live_headslam(
      source, imu, head, live, directory, directory / "input.clf", directory / "imu.log", {},
      [&](const LiveSlamProgress&) { meter.scan_done(); });
  source.close();
  const double emulator_cpu = emulator.stop();
  report("headslam helmet UST-10LX 40 Hz+IMU", statistics.scans,
         cpu_seconds() - cpu_before - emulator_cpu, emulator_cpu, &meter);
  std::printf("  (of the dropped: %zu without an IMU sample in time; %zu IMU samples read)\n",
              statistics.scans_without_imu, statistics.imu_samples);
  std::filesystem::remove_all(directory);
}

void run_navigate_live(double seconds, std::size_t particles, double max_scan_age_s) {
  ScenarioOptions scenario = device_scenario("wheelchair-outdoor", "", "lms1xx");  // 50 Hz
  NavigationRunOptions options;
  options.fastslam.particles = particles;
  const NavigationSite site = make_navigation_site(scenario, options);
  const NavigationTask task = *random_task(site, options, 1);
  DeviceEmulationOptions serve;
  serve.device = "lms1xx";
  serve.port = 0;
  serve.platform_port = 0;
  serve.start = task.start;
  Emulator emulator(scenario, serve);
  const ServedEndpoints endpoints = emulator.endpoints();
  PlatformLink link(endpoints.platform_uri, 5.0);
  DeviceOptions device_options;  // host clock, as the platform's
  device_options.lms1xx.range_max_m = scenario.laser.range_max_m;
  DeviceSource source(open_device(parse_sensor_uri(endpoints.device_uri), device_options),
                      device_options.reconnect);
  source.set_end_time(steady_seconds() + seconds);
  const auto directory = scratch("navigate");
  const double cpu_before = cpu_seconds();
  LiveScanFeed feed(source, directory / "input.clf", kNavigationQueueScans, 0.5);
  DevicePlatformOptions platform_options;
  platform_options.laser_mount = scenario.laser_mount.planar();
  if (max_scan_age_s > 0.0) platform_options.max_scan_age_s = max_scan_age_s;
  DevicePlatform platform(feed, link, platform_options, nullptr);
  MeteredPlatform metered(platform);
  const NavigationRunResult result = run_navigation(metered, site, task, options);
  feed.stop();
  feed.finish();
  source.close();
  const double emulator_cpu = emulator.stop();
  const LiveStatistics statistics = platform.statistics();
  report("navigate wheelchair LMS1xx 50 Hz", statistics, cpu_seconds() - cpu_before - emulator_cpu,
         emulator_cpu);
  const auto& costs = metered.cycle_costs_s();
  const auto& ages = statistics.command_ages_s;
  const auto slow = std::count_if(costs.begin(), costs.end(), [](double c) { return c > 0.02; });
  std::printf(
      "  loop thread CPU per control cycle: median %.1f ms, p99 %.1f ms, max %.1f ms, %zd of %zu "
      "over 20 ms; %zu scans caught up after a slow cycle\n"
      "  command age (newest scan's arrival to the command): median %.1f ms, p99 %.1f ms, max "
      "%.1f ms (bound on a scan taken: %.0f ms)\n",
      1e3 * percentile(costs, 0.5), 1e3 * percentile(costs, 0.99),
      costs.empty() ? 0.0 : 1e3 * *std::max_element(costs.begin(), costs.end()), slow, costs.size(),
      metered.caught_up(), 1e3 * percentile(ages, 0.5), 1e3 * percentile(ages, 0.99),
      ages.empty() ? 0.0 : 1e3 * *std::max_element(ages.begin(), ages.end()),
      1e3 * platform_options.max_scan_age_s);
  std::printf("  (%s)\n", result.summary().c_str());
  std::filesystem::remove_all(directory);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  std::size_t particles = 30;
  std::size_t queue = LiveSlamOptions{}.queue_scans;
  double max_scan_age_s = 0.0;  // 0: DevicePlatformOptions' default
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seconds") == 0) seconds = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--particles") == 0) particles = std::stoul(argv[i + 1]);
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
    if (std::strcmp(argv[i], "--queue") == 0) queue = std::stoul(argv[i + 1]);
    if (std::strcmp(argv[i], "--max-scan-age") == 0) max_scan_age_s = std::atof(argv[i + 1]);
  }
  std::printf(
      "live processing on device streams, %zu particles, queue %zu, %.0f s per configuration\n",
      particles, queue, seconds);
  if (only.empty() || only == "slam") {
    run_slam("slam wheelchair LMS1xx 50 Hz", device_scenario("wheelchair-outdoor", "", "lms1xx"),
             "lms1xx", seconds, particles, queue);
    run_slam("slam helmet UST-10LX 40 Hz",
             device_scenario("corridor-open", "hokuyo-ust-10lx", "urg"), "urg", seconds, particles,
             queue);
  }
  if (only.empty() || only == "headslam") run_headslam_live(seconds, particles, queue);
  if (only.empty() || only == "navigate") run_navigate_live(seconds, particles, max_scan_age_s);
  return 0;
}
