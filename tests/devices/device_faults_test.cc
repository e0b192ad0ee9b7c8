// A DeviceSource against the LMS1xx emulator with one fault injected at a time: it reports the
// fault through its events, reconnects with back-off where the link is lost, never hands out a
// broken scan and never crashes.
#include <gtest/gtest.h>

#include <map>

#include "emulator_fixture.h"
#include "laserslam/devices/device_source.h"
#include "laserslam/devices/lms1xx_emulator.h"

namespace laserslam {
namespace {

using testing::KnownScanSource;

struct FaultRun {
  std::vector<std::size_t> indexes;  // which served scans arrived (from the device clock)
  std::vector<DeviceEvent> events;
  DeviceSourceStatistics statistics;
  std::optional<std::string> failure;
  bool all_intact = true;

  bool mentions(const std::string& text) const {
    for (const auto& e : events) {
      if (e.message.find(text) != std::string::npos) return true;
    }
    return false;
  }
  std::size_t count(DeviceEvent::Kind kind) const {
    return static_cast<std::size_t>(
        std::count_if(events.begin(), events.end(), [&](const auto& e) { return e.kind == kind; }));
  }
};

DeviceOptions fast_reconnect() {
  DeviceOptions options;
  options.clock = ScanClock::kDevice;
  options.reconnect.initial_delay_s = 0.05;
  options.reconnect.max_delay_s = 0.2;
  options.answer_timeout_s = 1.0;
  return options;
}

FaultRun run_against(int port, const DeviceOptions& options, std::size_t scans, double seconds) {
  FaultRun run;
  const SensorUri uri = parse_sensor_uri("lms1xx://127.0.0.1:" + std::to_string(port));
  DeviceSource source(open_device(uri, options), options.reconnect,
                      [&run](const DeviceEvent& e) { run.events.push_back(e); });
  source.set_end_time(steady_seconds() + seconds);
  while (run.indexes.size() < scans) {
    auto measurement = source.next();
    if (!measurement) break;
    const LaserScan& scan = std::get<LaserScan>(*measurement);
    const auto index = static_cast<std::size_t>(std::lround(scan.timestamp_s * 50.0));
    run.indexes.push_back(index);
    for (std::size_t b = 0; b < scan.size(); ++b) {
      const float expected =
          KnownScanSource::is_no_return(index, b) ? 0.0f : KnownScanSource::range(index, b);
      if (std::abs(scan.ranges_m[b] - expected) > 0.0005f || scan.size() != 541) {
        run.all_intact = false;
      }
    }
  }
  run.statistics = source.statistics();
  run.failure = source.failure();
  return run;
}

FaultRun run_with_faults(EmulatorFaults faults, std::size_t scans,
                         DeviceOptions options = fast_reconnect(),
                         Lms1xxEmulatorOptions emulated = {}) {
  EmulatorOptions served;
  served.faults = faults;
  testing::RunningEmulator emulator(std::make_unique<Lms1xxEmulator>(emulated),
                                    std::make_unique<KnownScanSource>(2000, 50.0, -135.0, 0.5, 541),
                                    served);
  return run_against(emulator.port(), options, scans, 20.0);
}

bool strictly_increasing(const std::vector<std::size_t>& v) {
  return std::adjacent_find(v.begin(), v.end(), std::greater_equal<>()) == v.end();
}

TEST(DeviceFaults, ConnectionRefusedIsRetriedWithBackOffThenGivenUp) {
  int port = 0;
  {
    TcpListener probe(0);  // a port nobody listens on once this closes
    port = probe.port();
  }
  DeviceOptions options = fast_reconnect();
  options.reconnect.max_attempts = 3;
  const double start = steady_seconds();
  const FaultRun run = run_against(port, options, 1, 10.0);
  EXPECT_TRUE(run.indexes.empty());
  ASSERT_TRUE(run.failure);
  EXPECT_NE(run.failure->find("Connection refused"), std::string::npos) << *run.failure;
  EXPECT_EQ(run.statistics.failed_attempts, 3u);
  EXPECT_EQ(run.count(DeviceEvent::Kind::kReconnecting), 2u);
  EXPECT_EQ(run.count(DeviceEvent::Kind::kGaveUp), 1u);
  EXPECT_GE(steady_seconds() - start, 0.05 + 0.1);  // the back-off doubled: 0.05 s, then 0.1 s
}

TEST(DeviceFaults, DropInTheMiddleOfATelegramReconnects) {
  EmulatorFaults faults;
  faults.drop_after_scans = 10;
  const FaultRun run = run_with_faults(faults, 30);
  ASSERT_EQ(run.indexes.size(), 30u);
  EXPECT_TRUE(run.all_intact);
  EXPECT_TRUE(strictly_increasing(run.indexes));
  // The 9 scans before the torn one came in order; the torn one never reached the caller.
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(run.indexes[i], run.indexes[0] + i);
  EXPECT_EQ(run.statistics.lost_links, 1u);
  EXPECT_EQ(run.statistics.connections, 2u);
  EXPECT_TRUE(run.mentions("connection closed by the device"));
}

TEST(DeviceFaults, BadChecksumsAreDroppedAndReported) {
  EmulatorFaults faults;
  faults.corrupt_every = 5;
  const FaultRun run = run_with_faults(faults, 24);
  ASSERT_EQ(run.indexes.size(), 24u);
  EXPECT_TRUE(run.all_intact);
  EXPECT_EQ(run.statistics.lost_links, 0u);
  EXPECT_TRUE(run.mentions("CoLa-B checksum mismatch"));
  // Every 5th telegram is missing, the others are all there.
  for (std::size_t i = 1; i < run.indexes.size(); ++i) {
    const std::size_t gap = run.indexes[i] - run.indexes[i - 1];
    EXPECT_TRUE(gap == 1 || gap == 2) << gap;
  }
}

TEST(DeviceFaults, GarbageBetweenTelegramsIsSkipped) {
  EmulatorFaults faults;
  faults.garbage_every = 3;
  const FaultRun run = run_with_faults(faults, 30);
  ASSERT_EQ(run.indexes.size(), 30u);
  EXPECT_TRUE(run.all_intact);
  for (std::size_t i = 1; i < run.indexes.size(); ++i) {
    EXPECT_EQ(run.indexes[i], run.indexes[i - 1] + 1);  // nothing lost
  }
  EXPECT_TRUE(run.mentions("bytes between telegrams"));
}

TEST(DeviceFaults, StalledSenderIsDetectedAndReconnected) {
  EmulatorFaults faults;
  faults.stall_after_scans = 10;
  faults.stall_s = 1.5;
  DeviceOptions options = fast_reconnect();
  options.reconnect.stall_timeout_s = 0.5;
  const FaultRun run = run_with_faults(faults, 30, options);
  ASSERT_EQ(run.indexes.size(), 30u);
  EXPECT_TRUE(run.all_intact);
  EXPECT_TRUE(strictly_increasing(run.indexes));
  EXPECT_TRUE(run.mentions("no scan for"));
  EXPECT_GE(run.statistics.lost_links, 1u);
}

TEST(DeviceFaults, SlowSenderStillDeliversIntactScans) {
  EmulatorFaults faults;
  faults.bytes_per_second = 20000;  // ~18 telegrams/s for a 50 Hz scanner
  const FaultRun run = run_with_faults(faults, 15);
  ASSERT_EQ(run.indexes.size(), 15u);
  EXPECT_TRUE(run.all_intact);
  EXPECT_TRUE(strictly_increasing(run.indexes));
  EXPECT_EQ(run.statistics.lost_links, 0u);
}

TEST(DeviceFaults, UnknownCommandIsAnsweredWithAnErrorAndReported) {
  Lms1xxEmulatorOptions emulated;
  emulated.unknown_commands = {"LMPoutputRange"};
  const FaultRun run = run_with_faults({}, 10, fast_reconnect(), emulated);
  ASSERT_EQ(run.indexes.size(), 10u);
  EXPECT_TRUE(run.all_intact);
  EXPECT_TRUE(run.mentions("'sRN LMPoutputRange' refused: sFA 3 (unknown variable)"));
  EXPECT_EQ(run.statistics.lost_links, 0u);
}

}  // namespace
}  // namespace laserslam
