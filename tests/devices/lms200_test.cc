// LMS200 telegrams against the telegram listing (8007954) and the driver against the emulator
// over a pseudo-terminal.
#include <gtest/gtest.h>

#include <numbers>

#include "emulator_fixture.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/lms200_driver.h"
#include "laserslam/devices/lms200_emulator.h"
#include "laserslam/devices/lms200_messages.h"

namespace laserslam {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes request(std::initializer_list<std::uint8_t> body) {
  return encode_lms200_telegram(0x00, Bytes(body));
}

TEST(Lms200Telegram, RequestsMatchTheTelegramListing) {
  // Continuous output (20h 24h), 38400 baud (20h 40h), variant 180° / 0.5° (3Bh B4 00 32 00):
  // the CRCs the listing's CreateCRC gives, low byte first.
  EXPECT_EQ(request({0x20, 0x24}), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08}));
  EXPECT_EQ(request({0x20, 0x40}), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x40, 0x50, 0x08}));
  EXPECT_EQ(encode_lms200_telegram(0, lms200_variant_request(180, 50)),
            (Bytes{0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F}));
  EXPECT_EQ(encode_lms200_telegram(0, lms200_mode_request(0x24)), request({0x20, 0x24}));
}

TEST(Lms200Emulator, AnswersModeChangeAsTheLms200Does) {
  Lms200Emulator emulator;
  // ACK, then A0h 00h (accepted), status 10h, CRC 16 0A.
  EXPECT_EQ(emulator.answer(request({0x20, 0x40})),
            (Bytes{0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A}));
  EXPECT_EQ(
      emulator.answer(encode_lms200_telegram(0, lms200_variant_request(180, 50))),
      (Bytes{0x06, 0x02, 0x80, 0x07, 0x00, 0xBB, 0x01, 0xB4, 0x00, 0x32, 0x00, 0x10, 0x03, 0x9D}));
  EXPECT_EQ(emulator.line_baud(), 38400);
  EXPECT_EQ(emulator.answer(request({0x99})), Bytes{0x15});  // unknown: NAK
  // A wrong password is refused (A0h 02h).
  const Bytes wrong = encode_lms200_telegram(0, Bytes{0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'X'});
  EXPECT_EQ(emulator.answer(wrong)[6], 0x02);
}

TEST(Lms200Telegram, FinderResynchronisesAfterGarbageAndBadCrc) {
  Bytes stream = {0x55, 0x02, 0xFF};  // noise with a stray STX
  const Bytes good = request({0x20, 0x24});
  const Bytes bad = {0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x09};  // CRC high byte off by 1
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.end());
  std::span<const std::uint8_t> rest(stream);
  std::size_t corrupt = 0;
  for (;;) {
    const FrameMatch match = find_lms200_frame(rest);
    if (match.status == FrameMatch::Status::kFrame) {
      EXPECT_EQ(Bytes(rest.begin() + static_cast<long>(match.skipped),
                      rest.begin() + static_cast<long>(match.skipped + match.length)),
                good);
      break;
    }
    ASSERT_EQ(match.status, FrameMatch::Status::kCorrupt);
    ++corrupt;
    rest = rest.subspan(match.skipped + match.length);
  }
  EXPECT_GE(corrupt, 2u);  // the stray STX and the bad CRC
}

TEST(Lms200Messages, MeasuredValuesCarryUnitAndErrorCodes) {
  Lms200Scan scan;
  scan.millimetres = true;
  scan.values = {1000, 0x1FFF, 8182};
  const Bytes data = encode_lms200_measured_values(scan);
  EXPECT_EQ(data[0], 3);
  EXPECT_EQ(data[1], 0x40);  // bits 14-15 = 01: mm
  const LaserScan out = laser_scan_from_lms200(parse_lms200_measured_values(data), 180);
  EXPECT_FLOAT_EQ(out.ranges_m[0], 1.0f);
  EXPECT_FALSE(out.is_hit(1));  // 1FFFh: no valid echo
  EXPECT_TRUE(out.is_hit(2));   // 8.182 m is the 8 m mode's largest reading
  EXPECT_NEAR(out.angle_min_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_THROW(parse_lms200_measured_values(Bytes{5, 0, 1, 0}), ProtocolError);
}

struct Lms200Case {
  int angle_deg;
  double resolution_deg;
  bool millimetres;
  std::size_t values;
};

class Lms200DriverAgainstEmulator : public ::testing::TestWithParam<Lms200Case> {};

TEST_P(Lms200DriverAgainstEmulator, SwitchesRateVariantUnitAndStreams) {
  const Lms200Case c = GetParam();
  // The served scans: 0.25° over 180° (finer than every variant).
  testing::RunningEmulator emulator(
      std::make_unique<Lms200Emulator>(),
      std::make_unique<testing::KnownScanSource>(200, 20.0, -90.0, 0.25, 721, 8.0),
      EmulatorOptions{}, true);
  DeviceOptions options;
  options.lms200.angle_deg = c.angle_deg;
  options.lms200.resolution_deg = c.resolution_deg;
  options.lms200.millimetres = c.millimetres;
  Lms200Driver driver(emulator.tty(), options, "lms200");
  driver.start();
  auto& served = dynamic_cast<Lms200Emulator&>(emulator.protocol());
  EXPECT_EQ(served.line_baud(), 38400);
  EXPECT_EQ(served.angle_deg(), c.angle_deg);
  EXPECT_EQ(served.millimetres(), c.millimetres);
  std::optional<LaserScan> scan;
  const double deadline = steady_seconds() + 10.0;
  while (!scan && steady_seconds() < deadline) scan = driver.next_scan(0.2);
  driver.stop();
  ASSERT_TRUE(scan);
  ASSERT_EQ(scan->size(), c.values);
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(scan->angle_min_rad, -c.angle_deg / 2.0 * deg, 1e-12);
  EXPECT_NEAR(scan->angle_increment_rad, c.resolution_deg * deg, 1e-12);
  // Each reading is a beam of some served scan, at the unit's resolution.
  const double unit = c.millimetres ? 0.001 : 0.01;
  std::size_t hits = 0;
  for (std::size_t b = 0; b < scan->size(); ++b) {
    if (!scan->is_hit(b)) continue;
    ++hits;
    EXPECT_GE(scan->ranges_m[b], 1.0 - unit);
    EXPECT_LE(scan->ranges_m[b], 6.0 + unit);
  }
  EXPECT_GT(hits, scan->size() * 8 / 10);
  EXPECT_EQ(served.line_baud(), 9600);  // stop() put it back to the power-on rate
}

INSTANTIATE_TEST_SUITE_P(Variants, Lms200DriverAgainstEmulator,
                         ::testing::Values(Lms200Case{180, 0.5, true, 361},
                                           Lms200Case{180, 1.0, false, 181},
                                           Lms200Case{100, 0.25, true, 401}));

}  // namespace
}  // namespace laserslam
