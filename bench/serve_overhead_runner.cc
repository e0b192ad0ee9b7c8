// serve_overhead_runner --command slam|headslam --log LASER.log [--imu IMU.log] [--no-odometry]
// [--method graph|filter (slam; default graph)] [--particles N] [--repeats 3]: what a live page
// costs the estimator. Runs the job on the log
// (one filter thread) without --serve, with the live server but no page, and with a page
// attached (an HTTP client reading /events the way the browser does), alternating, and prints
// per run the CPU time of the estimator's thread, the CPU time of the whole process (the
// server's encoding included) and the wall time. CPU times are what a shared machine can
// measure; wall time only means something on an idle one. The graph method's page costs its
// estimator thread (node insertion, map rebuilds); its back end's solver threads count in the
// process's CPU only.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "laserslam/io/log_source.h"
#include "laserslam/pipelines/helmet/headslam_job.h"
#include "laserslam/pipelines/helmet/headslam_presets.h"
#include "laserslam/pipelines/slam/slam_job.h"
#include "laserslam/report/live_feed.h"
#include "laserslam/web/http_library.h"
#include "laserslam/web/live_server.h"

namespace {

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& v) {
    return static_cast<double>(v.tv_sec) + 1e-6 * static_cast<double>(v.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

struct Measurement {
  double estimator_cpu_s = 0.0;
  double process_cpu_s = 0.0;
  double wall_s = 0.0;
  std::size_t bytes_streamed = 0;
  std::size_t frames = 0;  // offered by the estimator
};

enum class Mode { kOff, kServerOnly, kPageAttached };

struct Job {
  std::string command = "headslam";
  std::string log;
  std::string imu;
  bool no_odometry = false;
  std::string method = "graph";
  std::size_t particles = 0;  // 0: the job's default
};

// The job as its command runs it, fed to `feed` (none: no --serve); the final map.
laserslam::OccupancyGrid run_job(const Job& job, laserslam::LiveFeed* feed) {
  if (job.command == "slam") {
    laserslam::SlamJobOptions options;
    options.slam.threads = 1;
    if (job.particles > 0) options.slam.particles = job.particles;
    if (job.no_odometry) options.slam.motion_source = laserslam::MotionSource::kNone;
    options.method =
        job.method == "filter" ? laserslam::SlamMethod::kFilter : laserslam::SlamMethod::kGraph;
    const std::string& log = job.log;
    return laserslam::run_slam_job([&log] { return laserslam::open_log(log); }, options,
                                   std::nullopt, {}, feed)
        .state.grid;
  }
  laserslam::HeadSlamOptions options = laserslam::headslam_preset("paper");
  options.slam.threads = 1;
  if (job.particles > 0) options.slam.particles = job.particles;
  auto laser = laserslam::open_log(job.log);
  auto imu_log = laserslam::open_log(job.imu);
  return laserslam::run_headslam({laser.get(), imu_log.get()}, options, {}, feed).grid;
}

Measurement run_once(const Job& job, Mode mode) {
  Measurement m;
  std::unique_ptr<laserslam::LiveFeed> feed;
  std::unique_ptr<laserslam::LiveServer> server;
  std::thread page;
  if (mode != Mode::kOff) {
    feed = std::make_unique<laserslam::LiveFeed>(0.1);
    server = std::make_unique<laserslam::LiveServer>(*feed, "bench", "127.0.0.1", 0);
  }
  if (mode == Mode::kPageAttached) {
    const int port = server->port();
    page = std::thread([port, &m] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(std::chrono::seconds(60));
      client.Get("/events", [&m](const char*, std::size_t length) {
        m.bytes_streamed += length;
        return true;
      });
    });
    server->wait_for_page(std::chrono::seconds(10));
  }
  const double process_start = process_cpu_s();
  const auto wall_start = std::chrono::steady_clock::now();
  std::thread estimator([&] {
    const double start = thread_cpu_s();
    laserslam::OccupancyGrid grid = run_job(job, feed.get());
    m.estimator_cpu_s = thread_cpu_s() - start;
    if (feed) m.frames = feed->offered();
    if (feed) {
      laserslam::LiveFrame last;
      last.map = std::make_shared<const laserslam::OccupancyGrid>(std::move(grid));
      feed->finish(std::move(last));
    }
  });
  estimator.join();
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (server) server->drain(std::chrono::seconds(10));
  m.process_cpu_s = process_cpu_s() - process_start;
  if (page.joinable()) page.join();
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  Job job;
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--no-odometry") == 0) job.no_odometry = true;
    if (!has_value) continue;
    if (std::strcmp(argv[i], "--command") == 0) job.command = argv[i + 1];
    if (std::strcmp(argv[i], "--log") == 0) job.log = argv[i + 1];
    if (std::strcmp(argv[i], "--imu") == 0) job.imu = argv[i + 1];
    if (std::strcmp(argv[i], "--method") == 0) job.method = argv[i + 1];
    if (std::strcmp(argv[i], "--particles") == 0) job.particles = std::stoul(argv[i + 1]);
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
  }
  const bool known = (job.command == "slam" && (job.method == "graph" || job.method == "filter")) ||
                     (job.command == "headslam" && !job.imu.empty());
  if (job.log.empty() || !known || repeats < 1) {
    std::fprintf(stderr,
                 "usage: serve_overhead_runner [--command slam|headslam] --log LASER.log "
                 "[--imu IMU.log (headslam)] [--no-odometry] [--method graph|filter (slam)] "
                 "[--particles N] [--repeats N]\n");
    return 2;
  }
  const char* names[] = {"no --serve", "--serve, no page", "--serve, page attached"};
  std::vector<std::vector<Measurement>> runs(3);
  for (int r = 0; r < repeats; ++r) {
    for (int mode = 0; mode < 3; ++mode) {
      const Measurement m = run_once(job, static_cast<Mode>(mode));
      std::printf(
          "%-24s estimator CPU %.3f s, process CPU %.3f s, wall %.3f s, %zu frames, streamed "
          "%zu B\n",
          names[mode], m.estimator_cpu_s, m.process_cpu_s, m.wall_s, m.frames, m.bytes_streamed);
      std::fflush(stdout);
      runs[static_cast<std::size_t>(mode)].push_back(m);
    }
  }
  std::vector<double> base;
  for (const Measurement& m : runs[0]) base.push_back(m.estimator_cpu_s);
  const double base_cpu = median(base);
  for (int mode = 0; mode < 3; ++mode) {
    std::vector<double> estimator;
    std::vector<double> process;
    std::vector<double> wall;
    std::vector<double> frames;
    for (const Measurement& m : runs[static_cast<std::size_t>(mode)]) {
      estimator.push_back(m.estimator_cpu_s);
      process.push_back(m.process_cpu_s);
      wall.push_back(m.wall_s);
      frames.push_back(static_cast<double>(m.frames));
    }
    std::printf("median %-24s estimator CPU %.3f s (%+.1f %%), process CPU %.3f s, wall %.3f s",
                names[mode], median(estimator), 100.0 * (median(estimator) / base_cpu - 1.0),
                median(process), median(wall));
    // Frames come at most 10 a second of wall time, whatever the estimator's speed: the cost
    // per frame times 10 is the share of each second the estimator gives the page.
    if (median(frames) > 0) {
      std::printf(", %.0f frames, %.2f ms estimator CPU per frame", median(frames),
                  1e3 * (median(estimator) - base_cpu) / median(frames));
    }
    std::printf("\n");
  }
  return 0;
}
