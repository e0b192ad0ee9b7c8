// SCIP 2.0 against the specification (C-42-03320B) and Hokuyo's own examples, and the URG
// driver against the emulator over a pseudo-terminal (URG-04LX) and TCP (UST-10LX).
#include <gtest/gtest.h>

#include <numbers>

#include "emulator_fixture.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/fd_stream.h"
#include "laserslam/devices/scip_protocol.h"
#include "laserslam/devices/urg_driver.h"
#include "laserslam/devices/urg_emulator.h"

namespace laserslam {
namespace {

std::string ask(UrgEmulator& emulator, const std::string& line) {
  const std::string request = line + "\n";
  const auto answer = emulator.answer(
      std::span(reinterpret_cast<const std::uint8_t*>(request.data()), request.size()));
  return {answer.begin(), answer.end()};
}

TEST(ScipProtocol, EncodingMatchesTheSpecificationExamples) {
  // §6: 1234 -> "CB" (2 characters), 5432 -> "1Dh" (3 characters).
  EXPECT_EQ(encode_scip_value(1234, 2), "CB");
  EXPECT_EQ(decode_scip_value("CB"), 1234u);
  EXPECT_EQ(encode_scip_value(5432, 3), "1Dh");
  EXPECT_EQ(decode_scip_value("1Dh"), 5432u);
  EXPECT_THROW(decode_scip_value("1D~"), ProtocolError);
  // §7: the sums of "00" and "99" are 'P' and 'b'.
  EXPECT_EQ(scip_checksum("00"), 'P');
  EXPECT_EQ(scip_checksum("99"), 'b');
}

TEST(UrgEmulator, VersionAndParametersAreByteForByteHokuyosExample) {
  // Hokuyo's URG-04LX answers to VV and PP as printed in its SCIP 2.0 documentation.
  UrgEmulator emulator;
  EXPECT_EQ(ask(emulator, "VV"),
            "VV\n00P\nVEND:Hokuyo Automatic Co.,Ltd.;[\nPROD:SOKUIKI Sensor URG-04LX;[\n"
            "FIRM:3.1.00(18/Jan./2007);`\nPROT:SCIP 2.0;N\nSERI:H0614967;V\n\n");
  EXPECT_EQ(ask(emulator, "PP"),
            "PP\n00P\nMODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N\nDMIN:20;4\nDMAX:5600;_\n"
            "ARES:1024;\\\nAMIN:44;7\nAMAX:725;o\nAFRT:384;6\nSCAN:600;e\n\n");
}

TEST(UrgEmulator, CommandsAnswerAsTheSpecificationSays) {
  UrgEmulator emulator;
  EXPECT_EQ(ask(emulator, "SCIP2.0"), "SCIP2.0\n0\n\n");  // §2
  EXPECT_EQ(ask(emulator, "BM"), "BM\n00P\n\n");          // §8.3
  EXPECT_EQ(ask(emulator, "BM"), "BM\n02R\n\n");          // already on
  EXPECT_EQ(ask(emulator, "QT"), "QT\n00P\n\n");          // §8.4
  EXPECT_EQ(ask(emulator, "TM1"), "TM1\n04T\n\n");        // §8.6: not in adjust mode
  EXPECT_EQ(ask(emulator, "TM0"), "TM0\n00P\n\n");
  EXPECT_EQ(ask(emulator, "TM1"), "TM1\n00P\n00000\n\n");  // time 0 at device start
  EXPECT_EQ(ask(emulator, "TM2"), "TM2\n00P\n\n");
  EXPECT_EQ(ask(emulator, "XX"), "XX\n0Ee\n\n");  // §9: undefined command
  EXPECT_EQ(ask(emulator, "MD0044080001000"), "MD0044080001000\n04T\n\n");  // end > AMAX
  EXPECT_EQ(ask(emulator, "MD0044072501000"), "MD0044072501000\n00P\n\n");
  EXPECT_TRUE(emulator.streaming());
}

TEST(ScipProtocol, ScanAnswerRoundTripsAndChecksEverySum) {
  ScipScanRequest request;
  request.first_step = 44;
  request.last_step = 725;
  const std::vector<std::uint32_t> ranges(682, 1234);
  const std::string text = encode_scip_message(
      {encode_scip_scan_request(request), "99", encode_scip_scan_data(77, ranges, true)});
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  const FrameMatch match = find_scip_message(bytes);
  ASSERT_EQ(match.status, FrameMatch::Status::kFrame);
  EXPECT_EQ(match.length, bytes.size());
  const ScipScan scan = parse_scip_scan(parse_scip_message(bytes));
  EXPECT_EQ(scan.timestamp_ms, 77u);
  EXPECT_EQ(scan.ranges_mm, ranges);
  std::vector<std::uint8_t> broken = bytes;
  broken[broken.size() - 3] ^= 1;  // the last block's sum
  EXPECT_THROW(parse_scip_message(broken), ProtocolError);
}

TEST(UrgDriver, Urg04lxOverAPseudoTerminal) {
  // The helmet's URG-04LX: steps 44..725 of 1024, 10 Hz.
  const double step_deg = 360.0 / 1024.0;
  testing::RunningEmulator emulator(
      std::make_unique<UrgEmulator>(),
      std::make_unique<testing::KnownScanSource>(100, 10.0, (44 - 384) * step_deg, step_deg, 682,
                                                 5.6),
      [] {
        EmulatorOptions o;
        o.time_scale = 2.0;
        return o;
      }(),
      true);
  DeviceOptions options;
  options.clock = ScanClock::kDevice;
  UrgDriver driver([tty = emulator.tty()] { return std::make_unique<SerialPort>(tty, 115200); },
                   options, "urg");
  driver.start();
  EXPECT_EQ(driver.info().model, "SOKUIKI Sensor URG-04LX");
  EXPECT_EQ(driver.info().firmware, "3.1.00(18/Jan./2007)");
  EXPECT_EQ(driver.parameters().front_step, 384);
  EXPECT_DOUBLE_EQ(driver.scan_period_s(), 0.1);
  const auto scans = testing::collect_scans(driver, 5);
  driver.stop();
  ASSERT_EQ(scans.size(), 5u);
  for (const LaserScan& scan : scans) {
    ASSERT_EQ(scan.size(), 682u);
    EXPECT_NEAR(scan.angle_min_rad, (44 - 384) * step_deg * std::numbers::pi / 180.0, 1e-12);
    // The device time stamp (ms) picks out which served scan this is.
    const auto index = static_cast<std::size_t>(std::lround(scan.timestamp_s * 10.0));
    for (std::size_t b = 0; b < scan.size(); ++b) {
      // Beyond the URG-04LX's DMAX (5.6 m) there is no echo either.
      if (testing::KnownScanSource::is_no_return(index, b) ||
          testing::KnownScanSource::range(index, b) > 5.6f) {
        ASSERT_FALSE(scan.is_hit(b)) << index << " " << b;
      } else {
        ASSERT_NEAR(scan.ranges_m[b], testing::KnownScanSource::range(index, b), 0.0005);
      }
    }
  }
}

TEST(UrgDriver, Ust10lxOverTcpWithTwoCharacterEncodingAndClusters) {
  const UrgEmulatorOptions ust = UrgEmulator::ust_10lx();
  testing::RunningEmulator emulator(
      std::make_unique<UrgEmulator>(ust),
      std::make_unique<testing::KnownScanSource>(200, 40.0, -135.0, 0.25, 1081, 30.0),
      EmulatorOptions{});
  DeviceOptions options;
  options.urg.three_char = false;  // MS: ranges up to 4.095 m
  options.urg.cluster = 2;
  const int port = emulator.port();
  UrgDriver driver([port] { return connect_tcp("127.0.0.1", port, 2.0); }, options, "ust");
  const double before = host_seconds();
  driver.start();
  EXPECT_DOUBLE_EQ(driver.scan_period_s(), 0.025);  // 2400 rpm: 40 Hz
  const auto scans = testing::collect_scans(driver, 10);
  driver.stop();
  ASSERT_EQ(scans.size(), 10u);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    EXPECT_EQ(scans[i].size(), 541u);  // 1081 steps in clusters of 2
    EXPECT_NEAR(scans[i].angle_increment_rad, 0.5 * std::numbers::pi / 180.0, 1e-12);
    EXPECT_GT(scans[i].timestamp_s, before - 1.0);  // host clock via TM and the scans
    if (i > 0) {
      EXPECT_NEAR(scans[i].timestamp_s - scans[i - 1].timestamp_s, 0.025, 0.005);
    }
    for (std::size_t b = 0; b < scans[i].size(); ++b) {
      if (scans[i].is_hit(b)) {
        EXPECT_LE(scans[i].ranges_m[b], 4.095f);
      }
    }
  }
}

}  // namespace
}  // namespace laserslam
