// The closed loop's real-time policy (NavigationPlatform::arrived): when readings came while a
// control cycle ran, every one of them is localized on and mapped, and the next command is
// computed on the newest. A platform that delivers three readings per command (the loop "took
// three scan periods") stands for a slow cycle, deterministically.
#include <gtest/gtest.h>

#include <deque>

#include "laserslam/pipelines/wheelchair/navigation_platform.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/sim/robot_simulation.h"
#include "laserslam/sim/scenarios.h"

namespace laserslam {
namespace {

// The simulator, moved `periods` control periods per command (the command held); the readings
// after the first wait for arrived(). Notes what the loop had localized on when it commanded.
class BusyLoopPlatform : public SimulatedPlatform {
 public:
  BusyLoopPlatform(std::unique_ptr<RobotSimulation> simulation, int periods)
      : SimulatedPlatform(std::move(simulation)), periods_(periods) {}

  // The first reading is where the loop starts (the task's start pose): nothing to localize.
  std::optional<RobotStep> observe() override {
    std::optional<RobotStep> first = handed_out(SimulatedPlatform::observe());
    localized_time_s_ = newest_time_s_;
    return first;
  }
  std::optional<RobotStep> step(double speed_mps, double turn_rate_radps) override {
    commanded_after_.push_back(localized_time_s_);
    newest_when_commanded_.push_back(newest_time_s_);
    std::optional<RobotStep> first =
        handed_out(SimulatedPlatform::step(speed_mps, turn_rate_radps));
    for (int i = 1; i < periods_ && first; ++i) {
      if (auto later = SimulatedPlatform::step(speed_mps, turn_rate_radps))
        waiting_.push_back(*later);
    }
    return first;
  }
  std::optional<RobotStep> arrived() override {
    if (waiting_.empty()) return std::nullopt;
    std::optional<RobotStep> next = handed_out(std::move(waiting_.front()));
    waiting_.pop_front();
    return next;
  }
  void localized(const Pose2& /*estimate*/) override { localized_time_s_ = newest_time_s_; }

  // Per command: the time of the last reading localized on, and of the newest handed out.
  std::vector<double> commanded_after_;
  std::vector<double> newest_when_commanded_;
  std::size_t handed_out_ = 0;

 private:
  std::optional<RobotStep> handed_out(std::optional<RobotStep> reading) {
    if (reading) {
      ++handed_out_;
      newest_time_s_ = reading->timestamp_s;
    }
    return reading;
  }
  int periods_;
  std::deque<RobotStep> waiting_;
  double localized_time_s_ = -1.0;
  double newest_time_s_ = -1.0;
};

TEST(NavigationCatchUp, EveryReadingIsLocalizedAndEachCommandActsOnTheNewest) {
  ScenarioOptions scenario = scenario_defaults("wheelchair-outdoor");
  NavigationRunOptions options;
  options.localization = Localization::kOdometry;  // the policy, not the filter, is under test
  options.max_time_s = 5.0;                        // 10 Hz: 16 commands
  const NavigationSite site = make_navigation_site(scenario, options);
  const auto task = random_task(site, options, 1);
  ASSERT_TRUE(task);
  BusyLoopPlatform platform(std::make_unique<RobotSimulation>(scenario_world(scenario),
                                                              robot_simulation_options(scenario),
                                                              task->start, scenario.start_time_s),
                            3);
  const NavigationRunResult result = run_navigation(platform, site, *task, options);

  const std::size_t commands = platform.commanded_after_.size();
  ASSERT_GE(commands, 15u) << result.summary();
  // Three readings per command plus the first, every one localized on and in the trajectory.
  EXPECT_EQ(platform.handed_out_, 1 + 3 * commands);
  EXPECT_EQ(result.estimate.size(), platform.handed_out_);
  for (std::size_t i = 1; i < result.estimate.size(); ++i) {
    ASSERT_GT(result.estimate[i].timestamp_s, result.estimate[i - 1].timestamp_s) << i;
  }
  // No command was computed before the loop had localized on the newest reading.
  EXPECT_EQ(platform.commanded_after_, platform.newest_when_commanded_);
  // The chair moved by the commands (the simulator's truth), as the loop meant it to.
  EXPECT_GT(result.driven_length_m, 0.5) << result.summary();
  EXPECT_EQ(result.metrics.number("cycles"), static_cast<double>(commands));
}

}  // namespace
}  // namespace laserslam
