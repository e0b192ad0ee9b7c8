#include "laserslam/slam/scan_stream.h"

namespace laserslam {

ScanStream::ScanStream(MeasurementSource& source, std::string laser, bool need_odometry)
    : source_(&source), laser_(std::move(laser)), need_odometry_(need_odometry) {}

std::optional<ScanStream::Item> ScanStream::next() {
  while ((current_ = source_->next())) {
    if (const auto* odometry = std::get_if<Odometry>(&*current_)) {
      latest_odometry_ = odometry->pose;
      continue;
    }
    const auto* scan = std::get_if<LaserScan>(&*current_);
    if (scan == nullptr) continue;
    if (laser_.empty()) laser_ = scan->sensor;
    if (scan->sensor != laser_) {
      ++other_laser_scans_;
      continue;
    }
    Item item{scan, scan->odometry_pose ? scan->odometry_pose : latest_odometry_};
    if (need_odometry_ && !item.odometry) {
      // Odometry may start a little after the laser; scans before it cannot be placed.
      ++scans_without_odometry_;
      continue;
    }
    return item;
  }
  return std::nullopt;
}

}  // namespace laserslam
