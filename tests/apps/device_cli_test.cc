// `laserslam sim --serve` and `laserslam record` end to end: the emulator in one process, the
// recorder in another, faults injected from the command line, SIGINT in the middle.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <thread>

#include "background_cli.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::BackgroundCli;

using testing::read_scans;
using testing::served_uri;

TEST(DeviceCli, RecordsTheServedLms1xxScans) {
  testing::TemporaryDirectory dir;
  BackgroundCli emulator({"sim", "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port",
                          "0", "--time-scale", "2"});
  const std::string uri = served_uri(emulator);
  ASSERT_EQ(uri.rfind("lms1xx://127.0.0.1:", 0), 0u) << emulator.error_output();
  const auto result = testing::run_cli({"record", "--sensor", uri + "?clock=device", "--out",
                                        (dir / "run.clf").string(), "--max-scans", "40"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.output.find("40 scans from " + uri), std::string::npos);
  const auto scans = read_scans(dir / "run.clf");
  ASSERT_EQ(scans.size(), 40u);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    EXPECT_EQ(scans[i].size(), 541u);
    EXPECT_GT(scans[i].hit_count(), 100u);  // the sidewalk block is all around
    if (i > 0) {
      EXPECT_NEAR(scans[i].timestamp_s - scans[i - 1].timestamp_s, 0.02, 1e-6);
    }
  }
  emulator.signal(SIGINT);
  EXPECT_EQ(emulator.wait(10.0), 0);
}

TEST(DeviceCli, SigintLeavesACompleteValidLog) {
  testing::TemporaryDirectory dir;
  BackgroundCli emulator({"sim", "--scenario", "corridor-open", "--serve", "urg"});
  const std::string uri = served_uri(emulator);
  ASSERT_EQ(uri.rfind("urg:///dev/", 0), 0u) << emulator.error_output();
  const auto log = dir / "walk.clf";
  BackgroundCli recorder(
      {"record", "--sensor", uri, "--out", log.string(), "--flush-interval", "0.1"});
  // Wait until scans are on disk, then interrupt.
  for (int i = 0; i < 300 && read_scans(log).size() < 10; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(10.0), 0) << recorder.error_output();
  const auto summary = recorder.read_line(1.0);
  ASSERT_TRUE(summary);
  const std::size_t reported = std::stoul(*summary);
  const auto scans = read_scans(log);  // the whole file parses: no torn record at the end
  EXPECT_GE(scans.size(), 10u);
  EXPECT_EQ(scans.size(), reported);
  EXPECT_EQ(testing::read_text_file(log).back(), '\n');
  for (const auto& scan : scans) EXPECT_EQ(scan.size(), 682u);
}

// The same stream twice (same scenario seed, device clock): into a CARMEN log until 20 scans,
// and into an MCAP log until SIGINT (sent twice, as timeout(1) does). The MCAP log is complete
// (summary, closing magic) and holds the CARMEN log's scans: same stamps, geometry and ranges
// (float32 in sensor_msgs/LaserScan).
TEST(DeviceCli, RecordsAnMcapLogValidAfterSigintWithTheScansOfTheClfRecording) {
  testing::TemporaryDirectory dir;
  const std::vector<std::string> serve = {
      "sim",    "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port", "0",
      "--seed", "3",          "--time-scale",       "2"};
  const auto clf_log = dir / "run.clf";
  const auto mcap_log = dir / "run.mcap";
  {
    BackgroundCli emulator(serve);
    const std::string uri = served_uri(emulator);
    ASSERT_FALSE(uri.empty()) << emulator.error_output();
    const auto result = testing::run_cli({"record", "--sensor", uri + "?clock=device", "--out",
                                          clf_log.string(), "--max-scans", "20"});
    ASSERT_EQ(result.exit_code, 0) << result.error;
  }
  std::size_t reported = 0;
  {
    BackgroundCli emulator(serve);
    const std::string uri = served_uri(emulator);
    ASSERT_FALSE(uri.empty()) << emulator.error_output();
    BackgroundCli recorder({"record", "--sensor", uri + "?clock=device", "--out", mcap_log.string(),
                            "--flush-interval", "0.05"});
    // Readable while it grows (whole chunks only), then interrupted.
    for (int i = 0; i < 300 && read_scans(mcap_log).size() < 20; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    // Interrupted as `timeout -s INT` interrupts: the signal to the command, then (here 50 ms
    // later) to its process group: one request, not a second one that kills.
    recorder.signal(SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    recorder.signal(SIGINT);
    ASSERT_EQ(recorder.wait(10.0), 0) << recorder.error_output();
    const auto summary = recorder.read_line(1.0);
    ASSERT_TRUE(summary);
    reported = std::stoul(*summary);
  }
  const std::string bytes = testing::read_text_file(mcap_log);
  const std::string magic = "\x89MCAP0\r\n";
  ASSERT_GT(bytes.size(), 2 * magic.size());
  EXPECT_EQ(bytes.substr(0, magic.size()), magic);
  EXPECT_EQ(bytes.substr(bytes.size() - magic.size()), magic);  // closed: footer and magic
  const auto clf = read_scans(clf_log);
  const auto mcap = read_scans(mcap_log);
  ASSERT_EQ(clf.size(), 20u);
  ASSERT_GE(mcap.size(), 20u);
  EXPECT_EQ(mcap.size(), reported);
  for (std::size_t i = 0; i < clf.size(); ++i) {
    EXPECT_NEAR(mcap[i].timestamp_s, clf[i].timestamp_s, 1e-6) << i;
    EXPECT_NEAR(mcap[i].angle_min_rad, clf[i].angle_min_rad, 1e-6) << i;
    EXPECT_NEAR(mcap[i].angle_increment_rad, clf[i].angle_increment_rad, 1e-6) << i;
    ASSERT_EQ(mcap[i].size(), clf[i].size()) << i;
    EXPECT_EQ(mcap[i].hit_count(), clf[i].hit_count()) << i;
    for (std::size_t b = 0; b < clf[i].size(); ++b) {
      if (!std::isfinite(clf[i].ranges_m[b])) continue;
      ASSERT_NEAR(mcap[i].ranges_m[b], clf[i].ranges_m[b], 1e-5) << i << " " << b;
    }
  }
}

TEST(DeviceCli, FaultsAreReportedAndRecordingGoesOn) {
  testing::TemporaryDirectory dir;
  BackgroundCli emulator({"sim", "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port",
                          "0", "--fault", "drop_after_scans=15", "--fault", "corrupt_every=7",
                          "--fault", "garbage_every=5"});
  const std::string uri = served_uri(emulator);
  ASSERT_FALSE(uri.empty()) << emulator.error_output();
  const auto result =
      testing::run_cli({"record", "--sensor", uri, "--out", (dir / "run.clf").string(),
                        "--max-scans", "40", "--set", "reconnect.initial_delay_s=0.05"});
  ASSERT_EQ(result.exit_code, 0) << result.error;
  EXPECT_NE(result.error.find("connection closed by the device; reconnecting"), std::string::npos)
      << result.error;
  EXPECT_NE(result.error.find("checksum mismatch"), std::string::npos) << result.error;
  EXPECT_EQ(read_scans(dir / "run.clf").size(), 40u);
}

TEST(DeviceCli, RefusedConnectionGivesUpWithAClearMessage) {
  testing::TemporaryDirectory dir;
  const auto result = testing::run_cli(
      {"record", "--sensor", "lms1xx://127.0.0.1:1", "--out", (dir / "run.clf").string(), "--set",
       "reconnect.max_attempts=2", "--set", "reconnect.initial_delay_s=0.05"});
  EXPECT_EQ(result.exit_code, 5);
  EXPECT_NE(result.error.find("laserslam: warning: tcp 127.0.0.1:1: connect: Connection refused; "
                              "retrying in 0.05 s"),
            std::string::npos)
      << result.error;
  EXPECT_NE(result.error.find("gave up after 2 attempts"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("laserslam: error: no scan came from lms1xx://127.0.0.1:1 in "),
            std::string::npos)
      << result.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "run.clf"));  // no empty log that looks recorded
}

// The last line of a CLI's stderr.
std::string last_line(const std::string& text) {
  const std::string trimmed = text.substr(0, text.find_last_not_of('\n') + 1);
  return trimmed.substr(trimmed.rfind('\n') + 1);
}

TEST(DeviceCli, RefusedUntilTheDurationEndsIsAFailureWithoutALog) {
  testing::TemporaryDirectory dir;
  const auto out = dir / "run.mcap";
  const auto result =
      testing::run_cli({"record", "--sensor", "lms1xx://127.0.0.1:1", "--out", out.string(),
                        "--duration", "0.5", "--set", "reconnect.initial_delay_s=0.05"});
  EXPECT_EQ(result.exit_code, 5);
  const std::string line = last_line(result.error);
  EXPECT_EQ(line.rfind("laserslam: error: no scan came from lms1xx://127.0.0.1:1 in 0.", 0), 0u)
      << result.error;
  EXPECT_NE(line.find("failed connection attempts, the last: tcp 127.0.0.1:1: connect: "
                      "Connection refused); no log written to " +
                      out.string()),
            std::string::npos)
      << result.error;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A device that takes the connection and never answers (a listening socket nobody serves).
TEST(DeviceCli, ADeviceThatNeverAnswersIsAFailureWithoutALog) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  ASSERT_EQ(::listen(listener, 16), 0);
  socklen_t length = sizeof(address);
  ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const std::string uri = "lms1xx://127.0.0.1:" + std::to_string(ntohs(address.sin_port));
  testing::TemporaryDirectory dir;
  const auto out = dir / "run.clf";
  const auto result = testing::run_cli({"record", "--sensor", uri, "--out", out.string(),
                                        "--duration", "0.6", "--set", "answer_timeout_s=0.1",
                                        "--set", "reconnect.initial_delay_s=0.05"});
  ::close(listener);
  EXPECT_EQ(result.exit_code, 5);
  const std::string line = last_line(result.error);
  EXPECT_EQ(line.rfind("laserslam: error: no scan came from " + uri + " in 0.", 0), 0u)  // 0.6 s
      << result.error;
  EXPECT_NE(line.find("no log written to " + out.string()), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(DeviceCli, AnOutputOfNoLogFormatIsAUsageError) {
  testing::TemporaryDirectory dir;
  const auto out = dir / "run.bag";
  const auto result =
      testing::run_cli({"record", "--sensor", "lms1xx://127.0.0.1:1", "--out", out.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.error.find("--out"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find(".mcap"), std::string::npos) << result.error;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(DeviceCli, BadSensorUriIsAUsageError) {
  testing::TemporaryDirectory dir;
  const auto result =
      testing::run_cli({"record", "--sensor", "lms9://x", "--out", (dir / "a.clf").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.error.find("unknown sensor type 'lms9'"), std::string::npos) << result.error;
}

}  // namespace
}  // namespace laserslam

namespace laserslam {
namespace {

TEST(DeviceCli, LiveSlamGivesWhatRecordThenSlamGives) {
  testing::TemporaryDirectory dir;
  // Served at half speed: slack for a slow (sanitizer) build, so that no scan falls behind and
  // both emulator runs send the same stream.
  const std::vector<std::string> serve = {
      "sim",    "--scenario", "wheelchair-outdoor", "--serve", "lms1xx", "--port", "0",
      "--seed", "3",          "--time-scale",       "0.5"};
  const std::string scans = "100";
  {
    BackgroundCli emulator(serve);
    const std::string uri = served_uri(emulator);
    ASSERT_FALSE(uri.empty()) << emulator.error_output();
    const auto live = testing::run_cli(
        {"slam", "--sensor", uri + "?clock=device", "--out", (dir / "live").string(), "--max-scans",
         scans, "--particles", "10", "--snapshot-interval", "0.5", "--set", "slam.seed=5"});
    ASSERT_EQ(live.exit_code, 0) << live.error;
  }
  {
    BackgroundCli emulator(serve);
    const std::string uri = served_uri(emulator);
    ASSERT_FALSE(uri.empty()) << emulator.error_output();
    const auto recorded = testing::run_cli({"record", "--sensor", uri + "?clock=device", "--out",
                                            (dir / "rec.clf").string(), "--max-scans", scans});
    ASSERT_EQ(recorded.exit_code, 0) << recorded.error;
  }
  const auto file = testing::run_cli({"slam", "--log", (dir / "rec.clf").string(), "--out",
                                      (dir / "file").string(), "--no-odometry", "--particles", "10",
                                      "--set", "slam.seed=5"});
  ASSERT_EQ(file.exit_code, 0) << file.error;
  // The same stream twice (same scenario seed, device clock): the same scans, the same result.
  EXPECT_EQ(read_scans(dir / "live" / "input.clf").size(), 100u);
  for (const std::string output : {"trajectory.tum", "filter_trajectory.tum", "map.pgm"}) {
    EXPECT_EQ(testing::read_text_file(dir / "live" / output),
              testing::read_text_file(dir / "file" / output))
        << output;
  }
  const std::string metrics = testing::read_text_file(dir / "live" / "metrics.json");
  EXPECT_NE(metrics.find("\"live_scans_received\": 100"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("live_latency_p99_s"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "live" / "snapshot.pgm"));
  EXPECT_TRUE(std::filesystem::exists(dir / "live" / "snapshot.yaml"));
}

TEST(DeviceCli, SigintEndsLiveSlamWithEveryOutput) {
  testing::TemporaryDirectory dir;
  BackgroundCli emulator({"sim", "--scenario", "corridor-open", "--laser", "hokuyo-ust-10lx",
                          "--serve", "urg", "--port", "0"});
  const std::string uri = served_uri(emulator);
  ASSERT_EQ(uri.rfind("urg://127.0.0.1:", 0), 0u) << emulator.error_output();
  const auto out = dir / "live";
  BackgroundCli slam({"slam", "--sensor", uri, "--out", out.string(), "--particles", "5"});
  for (int i = 0; i < 400 && read_scans(out / "input.clf").size() < 30; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  slam.signal(SIGINT);
  ASSERT_EQ(slam.wait(60.0), 0) << slam.error_output();
  const std::size_t recorded = read_scans(out / "input.clf").size();
  EXPECT_GE(recorded, 30u);
  // The back end ran on every recorded scan: one pose each (after the header line).
  const std::string trajectory = testing::read_text_file(out / "trajectory.tum");
  EXPECT_EQ(static_cast<std::size_t>(std::count(trajectory.begin(), trajectory.end(), '\n')),
            recorded + 1);
  for (const char* output : {"map.pgm", "map.yaml", "map.png", "metrics.json", "state.lss"}) {
    EXPECT_TRUE(std::filesystem::exists(out / output)) << output;
  }
}

}  // namespace
}  // namespace laserslam
