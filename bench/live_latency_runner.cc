// Latency of live SLAM: from a telegram's last byte to its pose, for the wheelchair's LMS1xx
// (50 Hz, CoLa-B over TCP) and the UST-10LX (40 Hz, SCIP 2.0 over TCP), served by the emulators
// from the simulator in this process, the particle filter on the other side.
//
//   live_latency_runner [--seconds S] [--particles N]
//
// Prints per configuration: scans received / processed / dropped, latency median and p99, the
// wall time and the process's CPU time (user + sys) over the run. On a shared machine the
// wall-clock latencies are "under load" figures; the CPU time per scan is the steadier number.
#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "laserslam/devices/device_source.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/pipelines/device_emulation.h"
#include "laserslam/pipelines/live_slam.h"
#include "laserslam/sim/scenarios.h"

namespace {

using namespace laserslam;

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

void run(const std::string& label, const std::string& scenario_name, const std::string& laser,
         const std::string& device, double seconds, std::size_t particles) {
  ScenarioOptions scenario = scenario_defaults(scenario_name);
  if (!laser.empty()) scenario.laser = *laser_model_preset(laser);
  scenario = scenario_for_device(scenario, device);
  DeviceEmulationOptions serve;
  serve.device = device;
  serve.port = 0;
  std::atomic<bool> stop{false};
  std::atomic<int> port{0};
  double emulator_cpu = 0.0;  // the emulator's and simulator's own thread
  std::thread emulator([&] {
    serve_scenario(scenario, serve, stop, [&](const std::string& uri) {
      port = std::stoi(uri.substr(uri.rfind(':') + 1));
    });
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    emulator_cpu = t.tv_sec + t.tv_nsec / 1e9;
  });
  while (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  DeviceOptions options;
  const SensorUri uri = parse_sensor_uri(device + "://127.0.0.1:" + std::to_string(port.load()));
  DeviceSource source(open_device(uri, options), options.reconnect);
  source.set_end_time(steady_seconds() + seconds);
  SlamJobOptions slam;
  slam.slam.particles = particles;
  slam.slam.motion_source = MotionSource::kNone;
  LiveSlamOptions live;
  live.snapshot_interval_s = 0.0;
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("laserslam-live-bench-" + device);
  std::filesystem::create_directories(directory);
  const double cpu_before = cpu_seconds();
  const LiveSlamStatistics statistics =
      run_live_front_end(source, slam, live, directory, directory / "input.clf", {});
  source.close();
  stop = true;
  emulator.join();
  const double cpu = cpu_seconds() - cpu_before - emulator_cpu;
  std::filesystem::remove_all(directory);
  std::printf(
      "%-28s received %5zu processed %5zu dropped %4zu  latency median %6.1f ms p99 %6.1f ms  "
      "wall %.1f s  CPU %.1f s (%.2f ms per processed scan; driver, recording, filter; emulator "
      "%.1f s apart)\n",
      label.c_str(), statistics.received, statistics.processed, statistics.dropped,
      1e3 * percentile(statistics.latencies_s, 0.5), 1e3 * percentile(statistics.latencies_s, 0.99),
      statistics.wall_s, cpu, statistics.processed ? 1e3 * cpu / statistics.processed : 0.0,
      emulator_cpu);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  std::size_t particles = 30;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seconds") == 0) seconds = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--particles") == 0) particles = std::stoul(argv[i + 1]);
  }
  std::printf("live SLAM latency, %zu particles, %.0f s per configuration\n", particles, seconds);
  run("wheelchair LMS1xx 50 Hz", "wheelchair-outdoor", "", "lms1xx", seconds, particles);
  run("helmet UST-10LX 40 Hz", "corridor-open", "hokuyo-ust-10lx", "urg", seconds, particles);
  return 0;
}
