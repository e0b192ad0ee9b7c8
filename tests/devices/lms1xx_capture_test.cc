// The LMS1xx driver against a real LMS111's side of a recorded CoLa-B session
// (../shared/datasets/sensors/sick-lms111-capture.pcapng.json.gz), replayed over loopback TCP
// with the recorded timing (scaled by LASERSLAM_REPLAY_TIME_SCALE, default 0.25 for CI; set it
// to 1 for the real timing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "capture_replay.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/lms1xx_driver.h"
#include "laserslam/devices/telegram_reader.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::CapturedTelegram;

// The DIST1 values of a captured scan, read straight from the bytes (not through the driver's
// decoder): "DIST1", scale factor, offset, start angle, step, count, then count 16-bit values.
std::vector<std::uint16_t> dist1_millimetres(const std::vector<std::uint8_t>& frame) {
  const std::string marker = "DIST1";
  const auto at = std::search(frame.begin(), frame.end(), marker.begin(), marker.end());
  auto p = static_cast<std::size_t>(at - frame.begin()) + 5 + 4 + 4 + 4 + 2;
  const std::size_t count = (frame[p] << 8) | frame[p + 1];
  p += 2;
  std::vector<std::uint16_t> values;
  for (std::size_t i = 0; i < count; ++i, p += 2) {
    values.push_back(static_cast<std::uint16_t>((frame[p] << 8) | frame[p + 1]));
  }
  return values;
}

double replay_time_scale() {
  const char* text = std::getenv("LASERSLAM_REPLAY_TIME_SCALE");
  return text ? std::atof(text) : 0.25;
}

TEST(Lms1xxCapture, RealLms111SessionDecodesEveryScan) {
  LASERSLAM_REQUIRE_DATASET(path, "sensors/sick-lms111-capture.pcapng.json.gz");
  const std::vector<CapturedTelegram> capture = testing::load_cola_capture(path);
  std::vector<const CapturedTelegram*> captured_scans;
  for (const auto& t : capture) {
    if (t.type == "sSN" && t.name == "LMDscandata") captured_scans.push_back(&t);
  }
  ASSERT_EQ(captured_scans.size(), 175u);

  testing::CaptureReplayServer server(capture, replay_time_scale());
  DeviceOptions options;
  options.clock = ScanClock::kDevice;
  const int port = server.port();
  Lms1xxDriver driver([port] { return connect_tcp("127.0.0.1", port, 2.0); }, options, "lms111");
  std::vector<std::string> warnings;
  driver.set_event_callback([&](const DeviceEvent& e) { warnings.push_back(e.message); });
  driver.start();
  EXPECT_EQ(driver.info().firmware, "V1.80.2");
  // LMPoutputRange as this LMS111 answers it: -44.9997° .. 224.9997° at 0.5° (1/10000 deg).
  EXPECT_EQ(driver.info().details.at("output_start_angle_1e4deg"), "-449997");
  EXPECT_EQ(driver.info().details.at("output_stop_angle_1e4deg"), "2249997");
  EXPECT_EQ(driver.info().details.at("output_angular_step_1e4deg"), "5000");

  std::vector<LaserScan> scans;
  std::vector<LmdScanData> telegrams;
  const double deadline = steady_seconds() + 30.0;
  while (scans.size() < 175 && steady_seconds() < deadline) {
    if (auto scan = driver.next_scan(0.5)) {
      scans.push_back(*scan);
      telegrams.push_back(*driver.last_telegram());
    }
  }
  driver.stop();
  ASSERT_EQ(scans.size(), 175u);
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  constexpr double kDeg = std::numbers::pi / 180.0;
  int repeated = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const LaserScan& scan = scans[i];
    ASSERT_EQ(scan.size(), 541u);
    // SICK's -45° (0° to the right, 90° ahead) is -135° in the scan frame (0° ahead).
    EXPECT_NEAR(scan.angle_min_rad, -135.0 * kDeg, 1e-12);
    EXPECT_NEAR(scan.angle_increment_rad, 0.5 * kDeg, 1e-12);
    EXPECT_NEAR(scan.angle_max_rad(), 135.0 * kDeg, 1e-9);
    EXPECT_EQ(telegrams[i].scan_frequency_1e2hz, 5000u);  // 50 Hz
    const std::vector<std::uint16_t> millimetres = dist1_millimetres(captured_scans[i]->bytes);
    ASSERT_EQ(millimetres.size(), 541u);
    for (std::size_t b = 0; b < 541; ++b) {
      ASSERT_FLOAT_EQ(scan.ranges_m[b], static_cast<float>(millimetres[b] / 1000.0))
          << i << " " << b;
    }
    if (i == 0) continue;
    if (telegrams[i].scan_counter == telegrams[i - 1].scan_counter) {
      // The capture holds three telegrams twice (TCP retransmissions, 3 ms apart): the same
      // scan, decoded the same.
      ++repeated;
      EXPECT_EQ(scan.ranges_m, scans[i - 1].ranges_m);
      EXPECT_EQ(scan.timestamp_s, scans[i - 1].timestamp_s);
      continue;
    }
    EXPECT_EQ(telegrams[i].scan_counter, telegrams[i - 1].scan_counter + 1);
    // Device time stamps 20 ms apart (50 Hz) within the scanner's clock jitter.
    EXPECT_NEAR(scan.timestamp_s - scans[i - 1].timestamp_s, 0.02, 0.0005);
  }
  EXPECT_EQ(repeated, 3);
  EXPECT_EQ(driver.scan_period_s(), 0.02);

  // The driver stopped the output and logged out on exit.
  const std::vector<std::string> requests = server.requests();
  ASSERT_GE(requests.size(), 4u);
  const std::vector<std::string> last(requests.end() - 4, requests.end());
  EXPECT_EQ(last[0], "sEN LMDscandata 00");
  EXPECT_EQ(last[1], "sMN SetAccessMode 03f4724744");
  EXPECT_EQ(last[2], "sMN LMCstopmeas ");
  EXPECT_EQ(last[3], "sMN Run ");
}

TEST(Lms1xxCapture, HostClockStampsFollowTheDeviceClock) {
  LASERSLAM_REQUIRE_DATASET(path, "sensors/sick-lms111-capture.pcapng.json.gz");
  // The recorded timing (a compressed replay would make the device clock run fast).
  testing::CaptureReplayServer server(testing::load_cola_capture(path), 1.0);
  DeviceOptions options;  // host clock
  const int port = server.port();
  Lms1xxDriver driver([port] { return connect_tcp("127.0.0.1", port, 2.0); }, options, "lms111");
  const double before = host_seconds();
  driver.start();
  std::vector<double> stamps;
  const double deadline = steady_seconds() + 30.0;
  while (stamps.size() < 40 && steady_seconds() < deadline) {
    if (auto scan = driver.next_scan(0.5)) {
      stamps.push_back(scan->timestamp_s);
      // On the host's clock, and never after the scan's own arrival.
      EXPECT_LE(scan->timestamp_s, driver.last_arrival_s());
    }
  }
  driver.stop();
  ASSERT_EQ(stamps.size(), 40u);
  EXPECT_GT(stamps.front(), before);
  // The device's 20 ms steps survive the mapping (the three retransmissions repeat a stamp; a
  // step can shrink once when a faster telegram lowers the offset estimate).
  int regular = 0;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    regular += std::abs(stamps[i] - stamps[i - 1] - 0.02) < 0.002 ? 1 : 0;
  }
  EXPECT_GE(regular, 34);
}

}  // namespace
}  // namespace laserslam
