#pragma once

#include <atomic>
#include <deque>
#include <optional>
#include <string>

#include "laserslam/devices/laser_device.h"
#include "laserslam/devices/platform_link.h"
#include "laserslam/pipelines/live/live_scan_feed.h"
#include "laserslam/pipelines/wheelchair/navigation_platform.h"

namespace laserslam {

// How many scans the LiveScanFeed under a DevicePlatform may hold (20 s at 50 Hz): a bound on
// memory only; the loop's own bound is max_scan_age_s.
inline constexpr std::size_t kNavigationQueueScans = 1000;

struct DevicePlatformOptions {
  Pose2 laser_mount;  // base -> laser (the chair's own configuration; the scanner cannot know)
  // A scan waits this long for the platform's odometry of the same moment.
  double odometry_wait_s = 1.0;
  // Real time: a scan older than this (host time since its telegram's last byte) when the loop
  // reaches it is dropped (counted), not localized on: a backlog after a slow cycle (an A*
  // plan, a planning-grid rebuild) is caught up, one that grew longer is not.
  double max_scan_age_s = 0.25;
};

// A platform behind two device links: the scans from a LiveScanFeed (a scanner, recorded as
// they come) and the odometry and truth of the platform channel (platform_protocol.h). step()
// sends the command and waits for the next scan; a scan is paired with the ODOM (and TRUTH)
// line of its time stamp (nearest, within half a control period). In lock-step the platform
// moves once per command, so every scan is taken. In real time the scans the loop was too busy
// for wait in the feed: step() returns the oldest and arrived() the others that had come by the
// command, so localization and the obstacle map see every scan and the next command is
// computed on the newest; a scan older than max_scan_age_s when reached is dropped (counted).
// The age of the newest scan when a command is sent is measured (statistics().command_ages_s).
// Odometry and truth go into the feed's recording too.
class DevicePlatform : public NavigationPlatform {
 public:
  DevicePlatform(LiveScanFeed& feed, PlatformLink& link, const DevicePlatformOptions& options,
                 const std::atomic<bool>* stop, DeviceEventCallback events = {});

  std::optional<RobotStep> observe() override;
  std::optional<RobotStep> step(double speed_mps, double turn_rate_radps) override;
  std::optional<RobotStep> arrived() override;
  void localized(const Pose2& estimate) override;
  double time_s() const override { return time_s_; }
  double speed_mps() const override { return speed_mps_; }
  std::size_t collisions() const override { return collisions_; }
  double path_length_m() const override { return path_length_m_; }
  bool has_truth() const override { return has_truth_; }
  std::string end_reason() const override { return end_reason_; }

  // Scans received / processed / dropped and the latency from a telegram's last byte to the
  // loop's pose (received and dropped are the feed's at the time of the call).
  LiveStatistics statistics() const;

 private:
  std::optional<RobotStep> next_reading(bool wait);
  std::optional<ScanArrival> next_scan(bool wait);
  bool read_platform_until(double t);
  template <typename Message>
  std::optional<Message> nearest(std::deque<Message>& messages, double t) const;
  void end(const std::string& reason);

  LiveScanFeed* feed_;
  PlatformLink* link_;
  DevicePlatformOptions options_;
  const std::atomic<bool>* stop_;
  DeviceEventCallback events_;
  std::deque<Odometry> odometry_;
  std::deque<PlatformTruth> truth_;
  double time_s_ = 0.0;
  double speed_mps_ = 0.0;
  std::size_t collisions_ = 0;
  double path_length_m_ = 0.0;
  bool has_truth_ = false;
  double last_arrival_s_ = 0.0;
  double command_sent_s_ = 0.0;  // host time of the last command: what arrived() takes
  std::size_t processed_ = 0;
  std::size_t unpaired_ = 0;
  std::size_t stale_ = 0;
  std::vector<double> latencies_s_;
  std::vector<double> command_ages_s_;
  std::string end_reason_;
  double start_s_;
};

}  // namespace laserslam
