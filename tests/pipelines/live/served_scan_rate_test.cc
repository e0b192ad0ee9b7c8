// What `sim --serve` streams comes at the device's rate from the first scan to the last, whatever
// the platform does: a scanner does not stop between the lawn mower's scan points. (The served
// lawn used to carry only the mower's scan-point scans: seconds without a scan while it drove,
// which the LMS200 driver took for a stalled link, reconnecting in the middle of the stream.)
#include <gtest/gtest.h>

#include "laserslam/pipelines/live/device_emulation.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

std::vector<double> scan_times(const ScenarioOptions& options) {
  return make_scenario(options).simulation->setup().scan_times_s;
}

TEST(ServedScanRate, TheServedLawnStreamsAtTheLms200sRateThroughout) {
  const ScenarioOptions lawn = scenario_defaults("lawn");
  const ScenarioOptions served = scenario_for_device(lawn, "lms200");
  ASSERT_EQ(served.laser.scan_rate_hz, 37.5);  // 75 Hz rotation, 0.5° interlaced
  const ScenarioRun run = make_scenario(served);
  const std::vector<double>& times = run.simulation->setup().scan_times_s;
  ASSERT_GT(times.size(), 100u);
  EXPECT_NEAR(times.front(), run.simulation->start_time_s(), 1e-9);
  EXPECT_GT(times.back(), run.simulation->end_time_s() - 1.0 / 37.5 - 1e-9);
  for (std::size_t i = 1; i < times.size(); ++i) {
    ASSERT_NEAR(times[i] - times[i - 1], 1.0 / 37.5, 1e-9) << "scan " << i;
  }
}

TEST(ServedScanRate, TheLawnScenarioItselfKeepsItsScanPointScans) {
  // One level and six tilted scans at each scan point, nothing in between (the lawn job's input).
  const ScenarioOptions lawn = scenario_defaults("lawn");
  const std::vector<double> times = scan_times(lawn);
  const std::size_t per_point = 1 + lawn.mower.tilt_steps_deg.size();
  ASSERT_EQ(times.size() % per_point, 0u);
  double longest_gap_s = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    longest_gap_s = std::max(longest_gap_s, times[i] - times[i - 1]);
  }
  EXPECT_GT(longest_gap_s, 2.0);  // the drives between scan points
}

}  // namespace
}  // namespace laserslam
