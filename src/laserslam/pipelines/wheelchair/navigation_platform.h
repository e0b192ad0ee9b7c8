#pragma once

#include <memory>
#include <optional>
#include <string>

#include "laserslam/geometry/pose2.h"
#include "laserslam/sim/robot_simulation.h"

namespace laserslam {

// What the wheelchair's closed loop drives: the simulated platform in this process, or a
// platform behind device links (a scanner and the platform channel, device_platform.h). Each
// control cycle the loop sends a velocity command and gets the reading after it.
class NavigationPlatform {
 public:
  virtual ~NavigationPlatform() = default;
  // The reading before the first command; nullopt when none came (end_reason() says why).
  virtual std::optional<RobotStep> observe() = 0;
  // Commands one control cycle and returns the reading after it; nullopt when the platform can
  // go on no more (a stop request, a link lost for good; end_reason() says which).
  virtual std::optional<RobotStep> step(double speed_mps, double turn_rate_radps) = 0;
  // Real time: a further reading that had already arrived when the last command was sent (the
  // loop was busy for longer than a scan period), without waiting; nullopt when there is none.
  // The loop localizes and maps on every one of them before it computes the next command, so
  // that command acts on the newest reading. A simulator or a lock-step platform has none: it
  // moves once per command.
  virtual std::optional<RobotStep> arrived() { return std::nullopt; }
  // The loop's estimate of the pose of the last reading (a live platform measures its latency).
  virtual void localized(const Pose2& /*estimate*/) {}
  virtual double time_s() const = 0;  // of the last reading
  virtual double speed_mps() const = 0;
  virtual std::size_t collisions() const = 0;
  virtual double path_length_m() const = 0;
  // Whether readings carry the exact pose (a simulator does; a real platform does not).
  virtual bool has_truth() const { return true; }
  virtual std::string end_reason() const { return {}; }
};

// The simulator in this process (RobotSimulation): every command is one control period.
class SimulatedPlatform : public NavigationPlatform {
 public:
  explicit SimulatedPlatform(std::unique_ptr<RobotSimulation> simulation)
      : simulation_(std::move(simulation)) {}
  std::optional<RobotStep> observe() override { return simulation_->observe(); }
  std::optional<RobotStep> step(double speed_mps, double turn_rate_radps) override {
    return simulation_->step(speed_mps, turn_rate_radps);
  }
  double time_s() const override { return simulation_->time_s(); }
  double speed_mps() const override { return simulation_->speed_mps(); }
  std::size_t collisions() const override { return simulation_->collisions(); }
  double path_length_m() const override { return simulation_->path_length_m(); }

 private:
  std::unique_ptr<RobotSimulation> simulation_;
};

}  // namespace laserslam
