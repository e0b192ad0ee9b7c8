#include "laserslam/io/tum_file.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/line_reader.h"
#include "laserslam/io/text_fields.h"

namespace laserslam {

void write_tum(const std::filesystem::path& path, const Trajectory& trajectory) {
  AtomicFile file(path);
  file.stream() << "# timestamp x y z qx qy qz qw\n";
  std::array<char, 256> line{};
  for (const auto& stamped : trajectory) {
    const double half = 0.5 * stamped.pose.theta();
    std::snprintf(line.data(), line.size(), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamped.timestamp_s,
                  stamped.pose.x(), stamped.pose.y(), std::sin(half), std::cos(half));
    file.stream() << line.data();
  }
  file.commit();
}

Trajectory read_tum(const std::filesystem::path& path) {
  LineReader reader(path.string());
  Trajectory trajectory;
  while (const auto line = reader.next_line()) {
    const TextFields fields(*line, reader.path(), reader.line_number(), "TUM");
    if (fields.size() == 0 || fields[0].front() == '#') continue;
    fields.require_exactly(8, "t x y z qx qy qz qw");
    StampedPose2 stamped;
    stamped.timestamp_s = fields.number(0, "timestamp");
    const double qz = fields.number(6, "qz");
    const double qw = fields.number(7, "qw");
    // Yaw of a quaternion whose rotation is about z (x and y ignored for planar trajectories).
    const double qx = fields.number(4, "qx");
    const double qy = fields.number(5, "qy");
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    stamped.pose = Pose2(fields.number(1, "x"), fields.number(2, "y"), yaw);
    trajectory.push_back(stamped);
  }
  return trajectory;
}

}  // namespace laserslam
