#include "laserslam/matching/matchable_map.h"

#include <vector>

#include "laserslam/matching/scan_points.h"

namespace laserslam {

std::size_t MatchableMap::insert(const LaserScan& scan, const Pose2& base_pose,
                                 const RangeDataOptions& range, const ScanInserter& inserter) {
  const Pose2 laser_pose = base_pose * scan.laser_offset;
  const RangeData data = make_range_data(scan, laser_pose, range);
  const InsertionChanges changes =
      inserter.insert_tracking(data, grid, field.occupied_value(), field.free_value());
  std::vector<float> normals = hit_normal_angles(scan, range);
  for (float& angle : normals) angle = static_cast<float>(angle + laser_pose.theta());
  field.update(changes, data.hits, normals);
  return changes.cells_updated;
}

}  // namespace laserslam
