#include "laserslam/pipelines/live/commanded_robot.h"

#include <cmath>

namespace laserslam {
namespace {

constexpr std::size_t kKeptSteps = 64;

}  // namespace

CommandedRobot::CommandedRobot(std::unique_ptr<RobotSimulation> plant, PlatformServer& server,
                               CommandedRobotOptions options)
    : plant_(std::move(plant)), server_(&server), options_(options) {}

bool CommandedRobot::ready() const {
  return !observed_ || !options_.lock_step || server_->commands_waiting() > 0;
}

VelocityCommand CommandedRobot::command() {
  if (options_.lock_step) return server_->take_command().value_or(VelocityCommand{});
  while (const auto newer = server_->take_command()) {
    held_ = *newer;
    held_since_s_ = plant_->time_s();
  }
  if (plant_->time_s() - held_since_s_ > options_.command_timeout_s) held_ = {};
  return held_;
}

std::optional<Measurement> CommandedRobot::next() {
  RobotStep step;
  if (!observed_) {
    step = plant_->observe();
    observed_ = true;
  } else {
    const VelocityCommand c = command();
    step = plant_->step(c.speed_mps, c.turn_rate_radps);
  }
  steps_.push_back({step.timestamp_s, step.odometry.pose, step.truth.pose, plant_->speed_mps(),
                    plant_->turn_rate_radps(), plant_->collisions(), plant_->path_length_m()});
  if (steps_.size() > kKeptSteps) steps_.pop_front();
  return Measurement(std::move(step.scan));
}

void CommandedRobot::report(const Measurement& measurement, const DeviceMoment& moment) {
  const auto* scan = std::get_if<LaserScan>(&measurement);
  if (scan == nullptr) return;
  while (!steps_.empty() && steps_.front().timestamp_s < scan->timestamp_s) steps_.pop_front();
  if (steps_.empty() || steps_.front().timestamp_s != scan->timestamp_s) return;
  const Step& s = steps_.front();
  // On the device clock in whole µs, as the LMS1xx's telegram carries the scan's time: a driver
  // with ?clock=device reports exactly this number.
  const double t = options_.clock == ScanClock::kDevice
                       ? static_cast<double>(std::llround(moment.device_s * 1e6)) / 1e6
                       : moment.host_s;
  server_->send({Odometry{t, s.odometry, s.speed_mps, s.turn_rate_radps},
                 PlatformTruth{t, s.truth, s.collisions, s.path_length_m}});
  steps_.pop_front();
}

}  // namespace laserslam
