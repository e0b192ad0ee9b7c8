#include "laserslam/slam/known_pose_mapper.h"

#include "laserslam/common/validate.h"

namespace laserslam {

void KnownPoseMapperOptions::validate() const {
  validate_nested(grid, "grid");
  validate_nested(range_data, "range_data");
  validate_nested(sensor_model, "sensor_model");
}

KnownPoseMapper::KnownPoseMapper(const KnownPoseMapperOptions& options)
    : options_((options.validate(), options)),
      grid_(options.grid),
      inserter_(options.sensor_model) {}

void KnownPoseMapper::insert(const LaserScan& scan, const Pose2& laser_pose) {
  const RangeData data = make_range_data(scan, laser_pose, options_.range_data);
  beams_ += scan.size();
  cells_updated_ += inserter_.insert(data, grid_);
  trajectory_.push_back({scan.timestamp_s, laser_pose});
}

void KnownPoseMapper::insert(const RangeData& data, const StampedPose2& pose) {
  beams_ += data.hits.size() + data.misses.size();
  cells_updated_ += inserter_.insert(data, grid_);
  trajectory_.push_back(pose);
}

}  // namespace laserslam
