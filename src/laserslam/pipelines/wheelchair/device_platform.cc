#include "laserslam/pipelines/wheelchair/device_platform.h"

#include <cmath>
#include <cstdio>

#include "laserslam/common/seconds_text.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam {
namespace {

constexpr std::size_t kKeptMessages = 256;

}  // namespace

DevicePlatform::DevicePlatform(LiveScanFeed& feed, PlatformLink& link,
                               const DevicePlatformOptions& options, const std::atomic<bool>* stop,
                               DeviceEventCallback events)
    : feed_(&feed),
      link_(&link),
      options_(options),
      stop_(stop),
      events_(std::move(events)),
      start_s_(steady_seconds()) {}

std::optional<RobotStep> DevicePlatform::observe() { return next_reading(true); }

std::optional<RobotStep> DevicePlatform::step(double speed_mps, double turn_rate_radps) {
  if (!end_reason_.empty()) return std::nullopt;
  try {
    command_sent_s_ = host_seconds();
    command_ages_s_.push_back(command_sent_s_ - last_arrival_s_);
    link_->send({speed_mps, turn_rate_radps});
  } catch (const DeviceError& error) {
    end(std::string("platform link lost: ") + error.what());
    return std::nullopt;
  }
  return next_reading(true);
}

std::optional<RobotStep> DevicePlatform::arrived() {
  if (link_->hello().lock_step || !end_reason_.empty()) return std::nullopt;
  return next_reading(false);
}

void DevicePlatform::localized(const Pose2& /*estimate*/) {
  latencies_s_.push_back(host_seconds() - last_arrival_s_);
}

void DevicePlatform::end(const std::string& reason) {
  if (end_reason_.empty()) end_reason_ = reason;
}

// Reads the platform's lines until its odometry has reached `t` (less a quarter period: a host
// clock may stamp the scan a little after the odometry of the same moment); false when none
// came within odometry_wait_s.
bool DevicePlatform::read_platform_until(double t) {
  const double slack = 0.25 * link_->hello().control_period_s;
  const double deadline = steady_seconds() + options_.odometry_wait_s;
  bool reached = !odometry_.empty() && odometry_.back().timestamp_s >= t - slack;
  for (;;) {
    const double left = reached ? 0.0 : deadline - steady_seconds();
    if (!reached && left <= 0.0) return false;
    auto message = link_->next(left);
    if (!message) return reached;
    if (auto* odometry = std::get_if<Odometry>(&*message)) {
      odometry_.push_back(*odometry);
      if (odometry_.size() > kKeptMessages) odometry_.pop_front();
      reached = reached || odometry->timestamp_s >= t - slack;
    } else if (auto* truth = std::get_if<PlatformTruth>(&*message)) {
      truth_.push_back(*truth);
      if (truth_.size() > kKeptMessages) truth_.pop_front();
    } else if (auto* error = std::get_if<PlatformError>(&*message); error && events_) {
      events_({DeviceEvent::Kind::kWarning, link_->uri() + ": the platform says: " + error->text});
    }
  }
}

template <typename Message>
std::optional<Message> DevicePlatform::nearest(std::deque<Message>& messages, double t) const {
  const double tolerance = 0.5 * link_->hello().control_period_s;
  std::optional<Message> best;
  for (const Message& m : messages) {
    if (std::abs(m.timestamp_s - t) <= tolerance &&
        (!best || std::abs(m.timestamp_s - t) < std::abs(best->timestamp_s - t))) {
      best = m;
    }
  }
  // What lies before the pair is of no further use.
  while (best && !messages.empty() && messages.front().timestamp_s < best->timestamp_s) {
    messages.pop_front();
  }
  return best;
}

// The next scan the loop takes: waiting for one (wait), or only one that had arrived by the last
// command; in real time, those older than max_scan_age_s are dropped on the way.
std::optional<ScanArrival> DevicePlatform::next_scan(bool wait) {
  for (;;) {
    if (stop_ != nullptr && *stop_) {
      end("interrupted");
      return std::nullopt;
    }
    auto arrival = wait ? feed_->pop(0.05) : feed_->pop_arrived_by(command_sent_s_);
    if (!arrival) {
      if (!wait) return std::nullopt;
      if (!feed_->ended()) continue;
      end("the scanner's stream ended");
      return std::nullopt;
    }
    if (!link_->hello().lock_step &&
        host_seconds() - arrival->arrival_s > options_.max_scan_age_s) {
      ++stale_;
      continue;
    }
    return arrival;
  }
}

std::optional<RobotStep> DevicePlatform::next_reading(bool wait) {
  try {
    for (;;) {
      auto arrival = next_scan(wait);
      if (!arrival) return std::nullopt;
      const double t = arrival->scan.timestamp_s;
      const bool heard = read_platform_until(t);
      const auto odometry = heard ? nearest(odometry_, t) : std::nullopt;
      if (!odometry) {
        ++unpaired_;
        if (events_) {
          events_({DeviceEvent::Kind::kWarning,
                   link_->uri() + ": no odometry for the scan at t = " + seconds_text(t) +
                       " (is the scanner on the platform's clock?): scan dropped"});
        }
        // In lock-step the platform waits for a command that only a paired scan gives.
        if (link_->hello().lock_step) {
          end("no odometry for the scan at t = " + seconds_text(t));
          return std::nullopt;
        }
        continue;
      }
      RobotStep step;
      step.timestamp_s = t;
      step.scan = std::move(arrival->scan);
      step.scan.laser_offset = options_.laser_mount;
      step.scan.odometry_pose = odometry->pose;
      step.scan.laser_pose = odometry->pose * options_.laser_mount;
      step.odometry = *odometry;
      step.odometry.timestamp_s = t;  // paired with the scan
      if (const auto truth = nearest(truth_, t)) {
        has_truth_ = true;
        step.truth = {t, truth->pose, odometry->pose};
        step.collided = truth->collisions > collisions_;
        collisions_ = truth->collisions;
        path_length_m_ = truth->path_length_m;
        feed_->record(step.truth);
      }
      feed_->record(step.odometry);
      time_s_ = t;
      speed_mps_ = odometry->translational_velocity_mps;
      last_arrival_s_ = arrival->arrival_s;
      ++processed_;
      return step;
    }
  } catch (const std::exception& error) {  // DeviceError, ProtocolError of the platform link
    end(std::string("platform link: ") + error.what());
    return std::nullopt;
  }
}

LiveStatistics DevicePlatform::statistics() const {
  LiveStatistics statistics;
  statistics.received = feed_->received();
  statistics.processed = processed_;
  statistics.dropped = feed_->dropped() + unpaired_ + stale_;
  statistics.latencies_s = latencies_s_;
  statistics.command_ages_s = command_ages_s_;
  statistics.wall_s = steady_seconds() - start_s_;
  return statistics;
}

}  // namespace laserslam
