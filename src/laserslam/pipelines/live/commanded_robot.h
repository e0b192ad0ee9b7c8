#pragma once

#include <deque>
#include <memory>

#include "laserslam/devices/device_emulator.h"
#include "laserslam/devices/platform_server.h"
#include "laserslam/sim/robot_simulation.h"

namespace laserslam {

struct CommandedRobotOptions {
  bool lock_step = false;
  // Real time: a command is held until the next one comes, but no longer than this (device
  // time; then the platform brakes to a stop, as a motor controller's watchdog would).
  double command_timeout_s = 0.5;
  ScanClock clock = ScanClock::kDevice;  // of the ODOM and TRUTH lines (lock-step: device)
};

// The simulated wheelchair behind the platform channel, as the emulator serves it: a
// MeasurementSource of its scans whose every next() is one control cycle of the plant under
// the navigator's command. In lock-step the cycle waits for a command (ready() says whether one
// is there; the emulator is paced by it), so the run is a function of the seed and the
// commands, as in-process; in real time the plant moves at the scanner's rate with the newest
// command held. The step's odometry and truth go to the navigator (report(), a StreamTap) just
// before the scan of the same moment goes out.
class CommandedRobot : public MeasurementSource {
 public:
  CommandedRobot(std::unique_ptr<RobotSimulation> plant, PlatformServer& server,
                 CommandedRobotOptions options);

  bool ready() const;
  std::optional<Measurement> next() override;
  std::string name() const override { return "commanded platform"; }
  void report(const Measurement& measurement, const DeviceMoment& moment);
  const RobotSimulation& plant() const { return *plant_; }

 private:
  VelocityCommand command();

  struct Step {
    double timestamp_s = 0.0;
    Pose2 odometry;
    Pose2 truth;
    double speed_mps = 0.0;
    double turn_rate_radps = 0.0;
    std::size_t collisions = 0;
    double path_length_m = 0.0;
  };
  std::unique_ptr<RobotSimulation> plant_;
  PlatformServer* server_;
  CommandedRobotOptions options_;
  bool observed_ = false;
  VelocityCommand held_;
  double held_since_s_ = 0.0;
  std::deque<Step> steps_;  // taken, their scans not yet sent
};

}  // namespace laserslam
