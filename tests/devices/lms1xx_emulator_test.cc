// The LMS1xx emulator against the real LMS111's answers (the capture) byte for byte, the
// LMDscandata encoder against the real telegrams, and the driver against the emulator.
#include "laserslam/devices/lms1xx_emulator.h"

#include <gtest/gtest.h>

#include <numbers>

#include "capture_replay.h"
#include "emulator_fixture.h"
#include "laserslam/devices/cola_commands.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/lms1xx_driver.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::KnownScanSource;
using testing::RunningEmulator;

TEST(Lms1xxEmulator, AnswersTheCapturedRequestsAsTheRealLms111Did) {
  LASERSLAM_REQUIRE_DATASET(path, "sensors/sick-lms111-capture.pcapng.json.gz");
  const auto capture = testing::load_cola_capture(path);
  Lms1xxEmulator emulator;  // LMS111 firmware text, default password
  int compared = 0;
  for (const std::string name :
       {"SetAccessMode", "FirmwareVersion", "LMCstartmeas", "Run", "LMDscandata"}) {
    const auto request = std::find_if(capture.begin(), capture.end(), [&](const auto& t) {
      return !t.from_device && t.name == name;
    });
    ASSERT_NE(request, capture.end()) << name;
    const auto answer = std::find_if(request, capture.end(), [&](const auto& t) {
      return t.type == cola_answer_type(request->type) && t.name == name;
    });
    ASSERT_NE(answer, capture.end()) << name;
    EXPECT_EQ(emulator.answer(request->bytes), answer->bytes) << name;
    ++compared;
  }
  EXPECT_EQ(compared, 5);
}

TEST(Lms1xxEmulator, LmdScandataEncoderReproducesTheRealTelegrams) {
  LASERSLAM_REQUIRE_DATASET(path, "sensors/sick-lms111-capture.pcapng.json.gz");
  int scans = 0;
  for (const auto& t : testing::load_cola_capture(path)) {
    if (t.type != "sSN" || t.name != "LMDscandata") continue;
    const auto payload = cola_frame_payload(ColaFormat::kBinary, t.bytes);
    const LmdScanData decoded = parse_lmd_scandata(payload, ColaFormat::kBinary);
    EXPECT_EQ(
        encode_cola_frame(ColaFormat::kBinary, encode_lmd_scandata(decoded, ColaFormat::kBinary)),
        t.bytes);
    // ... and the same contents survive CoLa-A.
    const auto ascii = encode_lmd_scandata(decoded, ColaFormat::kAscii);
    const LmdScanData again = parse_lmd_scandata(ascii, ColaFormat::kAscii);
    EXPECT_EQ(again.channels_16bit.at(0).values, decoded.channels_16bit.at(0).values);
    EXPECT_EQ(again.time_since_startup_us, decoded.time_since_startup_us);
    ++scans;
  }
  EXPECT_EQ(scans, 175);
}

TEST(Lms1xxEmulator, RefusesStartWithoutLoginAndUnknownCommands) {
  Lms1xxEmulator emulator;
  const auto ask = [&](const std::vector<std::uint8_t>& payload) {
    const auto frame = emulator.answer(encode_cola_frame(ColaFormat::kBinary, payload));
    return parse_cola_header(cola_frame_payload(ColaFormat::kBinary, frame), ColaFormat::kBinary);
  };
  EXPECT_EQ(ask(cola_request(ColaFormat::kBinary, "sMN", "LMCstartmeas")).name, "1");  // denied
  EXPECT_EQ(ask(cola_request(ColaFormat::kBinary, "sMN", "Teleport")).name, "2");
  EXPECT_EQ(ask(cola_request(ColaFormat::kBinary, "sRN", "Weather")).name, "3");
}

void expect_known_scans(const std::vector<LaserScan>& scans, double rate_hz) {
  ASSERT_GE(scans.size(), 2u);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const LaserScan& scan = scans[i];
    // The emulator's device clock starts at its first scan; scan n is n / rate later.
    const auto index = static_cast<std::size_t>(std::lround(scan.timestamp_s * rate_hz));
    ASSERT_EQ(scan.size(), 541u);
    EXPECT_NEAR(scan.angle_min_rad, -135.0 * std::numbers::pi / 180.0, 1e-9);
    for (std::size_t b = 0; b < scan.size(); ++b) {
      if (KnownScanSource::is_no_return(index, b)) {
        ASSERT_EQ(scan.ranges_m[b], 0.0f);
      } else {
        ASSERT_NEAR(scan.ranges_m[b], KnownScanSource::range(index, b), 0.0005) << i << " " << b;
      }
    }
  }
}

class Lms1xxDriverAgainstEmulator : public ::testing::TestWithParam<std::pair<ColaFormat, bool>> {};

TEST_P(Lms1xxDriverAgainstEmulator, ReceivesTheServedScans) {
  const auto [format, poll] = GetParam();
  Lms1xxEmulatorOptions emulated;
  emulated.format = format;
  RunningEmulator emulator(std::make_unique<Lms1xxEmulator>(emulated),
                           std::make_unique<KnownScanSource>(400, 50.0, -135.0, 0.5, 541),
                           EmulatorOptions{});
  DeviceOptions options;
  options.clock = ScanClock::kDevice;
  options.lms1xx.format = format;
  options.lms1xx.poll = poll;
  const int port = emulator.port();
  Lms1xxDriver driver([port] { return connect_tcp("127.0.0.1", port, 2.0); }, options, "emu");
  driver.start();
  EXPECT_EQ(driver.info().firmware, "V1.80.2");
  EXPECT_EQ(driver.info().details.at("output_start_angle_1e4deg"), "-450000");
  const std::vector<LaserScan> scans = testing::collect_scans(driver, 30);
  driver.stop();
  ASSERT_EQ(scans.size(), 30u);
  expect_known_scans(scans, 50.0);
  if (!poll) {  // streaming: every scan, 20 ms apart
    for (std::size_t i = 1; i < scans.size(); ++i) {
      EXPECT_NEAR(scans[i].timestamp_s - scans[i - 1].timestamp_s, 0.02, 1e-6);
    }
  }
  EXPECT_DOUBLE_EQ(driver.scan_period_s(), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Formats, Lms1xxDriverAgainstEmulator,
                         ::testing::Values(std::pair{ColaFormat::kBinary, false},
                                           std::pair{ColaFormat::kAscii, false},
                                           std::pair{ColaFormat::kBinary, true}));

}  // namespace
}  // namespace laserslam
