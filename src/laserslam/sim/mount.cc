#include "laserslam/sim/mount.h"

#include <cmath>

#include "laserslam/common/error.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/geometry/attitude.h"

namespace laserslam {

void Mount::validate() const {
  const double values[] = {x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg};
  const char* names[] = {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(values[i])) throw ConfigError(names[i], "must be finite");
  }
}

Eigen::Isometry3d Mount::transform() const {
  return make_transform({x_m, y_m, z_m},
                        Attitude{deg_to_rad(roll_deg), deg_to_rad(pitch_deg), deg_to_rad(yaw_deg)});
}

Pose2 Mount::planar() const { return planar_pose(transform()); }

Pose2 planar_pose(const Eigen::Isometry3d& pose) {
  const Attitude attitude = Attitude::from_matrix(pose.linear());
  return {pose.translation().x(), pose.translation().y(), attitude.yaw_rad};
}

}  // namespace laserslam
