// The ROS 1 message decoders (io/ros_messages) on raw bytes: the first byte picks the type.
#include "laserslam/io/ros_messages.h"

#include "fuzz/support/fuzz_support.h"
#include "support/bag_writer.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  RosLaserScan scan;
  scan.header.frame_id = "laser";
  scan.ranges = {1.0F, 2.0F, 3.0F};
  scan.intensities = {10.0F, 20.0F, 30.0F};
  seeds.add("laser_scan", std::string(1, '\x00') + testing::encode_laser_scan(scan));
  RosOdometry odometry;
  odometry.header.frame_id = "odom";
  odometry.child_frame_id = "base_link";
  seeds.add("odometry", std::string(1, '\x01') + testing::encode_odometry(odometry));
  RosTransform transform;
  transform.header.frame_id = "base_link";
  transform.child_frame_id = "laser";
  seeds.add("tf", std::string(1, '\x02') + testing::encode_tf_message({transform, transform}));
  seeds.add("imu", std::string(1, '\x03') + testing::encode_imu(RosImu{}));
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0:
        (void)decode_laser_scan(bytes);
        break;
      case 1:
        (void)decode_odometry(bytes);
        break;
      case 2:
        (void)decode_tf_message(bytes);
        break;
      default:
        (void)decode_imu(bytes);
        break;
    }
  } catch (const RosDecodeError& error) {
    fuzz::check_error_message(error);
  }
  return 0;
}
