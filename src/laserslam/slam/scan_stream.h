#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Opens the input again for another pass (the SLAM back end and the corrected log re-read the
// log instead of keeping every scan in memory).
using SourceOpener = std::function<std::unique_ptr<MeasurementSource>()>;

// The scans a SLAM run uses, with the odometry of each: scans of one laser (the first one seen
// when `laser` is empty) with the scan's own odometry pose, else the latest odometry message.
// With `need_odometry`, scans before the first odometry are skipped (and counted). Every pass
// over the same log yields the same scans in the same order.
class ScanStream {
 public:
  ScanStream(MeasurementSource& source, std::string laser, bool need_odometry);

  struct Item {
    const LaserScan* scan = nullptr;  // valid until the next call
    std::optional<Pose2> odometry;
  };
  std::optional<Item> next();

  const std::string& laser() const { return laser_; }
  std::size_t scans_without_odometry() const { return scans_without_odometry_; }
  std::size_t other_laser_scans() const { return other_laser_scans_; }

 private:
  MeasurementSource* source_;
  std::string laser_;
  bool need_odometry_;
  std::optional<Measurement> current_;
  std::optional<Pose2> latest_odometry_;
  std::size_t scans_without_odometry_ = 0;
  std::size_t other_laser_scans_ = 0;
};

}  // namespace laserslam
