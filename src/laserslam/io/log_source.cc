#include "laserslam/io/log_source.h"

#include "laserslam/common/validate.h"

namespace laserslam {

void LogSourceOptions::validate() const {
  validate_nested(carmen, "carmen");
  validate_nested(bag, "bag");
}

std::unique_ptr<MeasurementSource> open_log(const std::string& path,
                                            const LogSourceOptions& options) {
  options.validate();
  if (is_ros_bag(path)) {
    return std::make_unique<BagReader>(
        path, options.bag, BagTopics{options.scan_topic, options.odom_topic, options.imu_topic},
        BagRangeOverride{options.carmen.range_max_override_m, options.carmen.range_min_m});
  }
  return std::make_unique<CarmenReader>(path, options.carmen);
}

}  // namespace laserslam
