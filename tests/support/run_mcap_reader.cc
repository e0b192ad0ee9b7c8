#include "support/run_mcap_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "laserslam/io/cdr_message.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/mcap_storage.h"
#include "laserslam/io/ros2_messages.h"
#include "laserslam/io/tum_file.h"

namespace laserslam::testing {
namespace {

double stamp_of(const MsgValue& header) {
  const MsgValue& stamp = header["stamp"];
  return static_cast<double>(stamp["sec"].integer()) +
         1e-9 * static_cast<double>(stamp["nanosec"].unsigned_integer());
}

double yaw_of(const MsgValue& orientation) {
  const double z = orientation["z"].number();
  const double w = orientation["w"].number();
  return 2.0 * std::atan2(z, w);
}

DecodedGrid grid_from(const MsgValue& message) {
  DecodedGrid grid;
  grid.stamp_s = stamp_of(message["header"]);
  const MsgValue& info = message["info"];
  grid.resolution_m = info["resolution"].number();
  grid.width = static_cast<std::uint32_t>(info["width"].unsigned_integer());
  grid.height = static_cast<std::uint32_t>(info["height"].unsigned_integer());
  grid.origin_x_m = info["origin"]["position"]["x"].number();
  grid.origin_y_m = info["origin"]["position"]["y"].number();
  const MsgValue& data = message["data"];
  grid.data.reserve(data.size());
  for (const MsgValue& cell : data.items()) grid.data.push_back(static_cast<int>(cell.integer()));
  return grid;
}

Trajectory path_from(const MsgValue& message) {
  Trajectory poses;
  for (const MsgValue& stamped : message["poses"].items()) {
    const MsgValue& pose = stamped["pose"];
    poses.push_back({stamp_of(stamped["header"]),
                     Pose2(pose["position"]["x"].number(), pose["position"]["y"].number(),
                           yaw_of(pose["orientation"]))});
  }
  return poses;
}

void add_tf(const MsgValue& message, Trajectory& map_to_base) {
  for (const RosTransform& transform : tf_message_from(message)) {
    if (transform.header.frame_id != "map" || transform.child_frame_id != "base_link") continue;
    const Eigen::Vector3d x_axis = transform.rotation * Eigen::Vector3d::UnitX();
    map_to_base.push_back(
        {transform.header.stamp_s, Pose2(transform.translation.x(), transform.translation.y(),
                                         std::atan2(x_axis.y(), x_axis.x()))});
  }
}

double angle_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

}  // namespace

std::size_t DecodedGrid::known_cells() const {
  std::size_t known = 0;
  for (const int cell : data) known += cell >= 0 ? 1 : 0;
  return known;
}

DecodedRun read_run_mcap(const std::filesystem::path& path) {
  McapStorage storage(path.string());
  std::vector<std::unique_ptr<MsgSchema>> schemas;
  DecodedRun run;
  while (const auto message = storage.next()) {
    const Ros2Topic& topic = storage.topics().at(message->topic);
    if (schemas.size() <= message->topic) schemas.resize(message->topic + 1);
    if (!schemas[message->topic]) {
      EXPECT_EQ(topic.schema_encoding, "ros2msg") << topic.name;
      schemas[message->topic] = std::make_unique<MsgSchema>(topic.type, topic.schema);
    }
    const MsgValue value = decode_cdr(*schemas[message->topic], message->data);
    ++run.messages[topic.name];
    if (topic.name == "/map") {
      EXPECT_EQ(topic.type, "nav_msgs/msg/OccupancyGrid");
      run.maps.push_back(grid_from(value));
    } else if (topic.name == "/trajectory") {
      EXPECT_EQ(topic.type, "nav_msgs/msg/Path");
      run.path = path_from(value);
      run.path_stamp_s = stamp_of(value["header"]);
    } else if (topic.name == "/tf") {
      add_tf(value, run.map_to_base);
    }
  }
  EXPECT_TRUE(storage.warnings().empty()) << storage.warnings().front();
  return run;
}

void expect_grid_matches_map_files(const DecodedGrid& grid, const std::filesystem::path& directory,
                                   const std::string& basename) {
  const MapYaml yaml = read_map_yaml(directory / (basename + ".yaml"));
  const GrayImage pgm = read_pgm(directory / yaml.image);
  ASSERT_EQ(grid.width, static_cast<std::uint32_t>(pgm.width));
  ASSERT_EQ(grid.height, static_cast<std::uint32_t>(pgm.height));
  ASSERT_EQ(grid.data.size(), static_cast<std::size_t>(pgm.width) * pgm.height);
  EXPECT_NEAR(grid.resolution_m, yaml.resolution_m, 1e-7);
  EXPECT_NEAR(grid.origin_x_m, yaml.origin_x_m, 1e-9);
  EXPECT_NEAR(grid.origin_y_m, yaml.origin_y_m, 1e-9);
  std::size_t mismatches = 0;
  for (int row = 0; row < pgm.height; ++row) {
    for (int x = 0; x < pgm.width; ++x) {
      // The image's top row is the grid's last.
      const int value = grid.data[static_cast<std::size_t>(pgm.height - 1 - row) * pgm.width + x];
      const int pixel = pgm.at(x, row);
      const bool agrees = pixel == 0     ? value >= 65
                          : pixel == 254 ? value >= 0 && value <= 45
                                         : value == -1 || (value > 44 && value < 66);
      if (!agrees && mismatches++ < 5) {
        ADD_FAILURE() << basename << " pixel (" << x << ", " << row << ") is " << pixel
                      << ", the grid's cell " << value;
      }
    }
  }
  EXPECT_EQ(mismatches, 0U);
}

void expect_path_matches_tum(const DecodedRun& run, const std::filesystem::path& tum) {
  const Trajectory expected = read_tum(tum);
  ASSERT_EQ(run.path.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(run.path[i].timestamp_s, expected[i].timestamp_s, 2e-6) << "pose " << i;
    EXPECT_NEAR(run.path[i].pose.x(), expected[i].pose.x(), 2e-6) << "pose " << i;
    EXPECT_NEAR(run.path[i].pose.y(), expected[i].pose.y(), 2e-6) << "pose " << i;
    EXPECT_NEAR(angle_difference(run.path[i].pose.theta(), expected[i].pose.theta()), 0.0, 1e-6)
        << "pose " << i;
  }
  ASSERT_FALSE(run.map_to_base.empty());
  for (const StampedPose2& tf : run.map_to_base) {
    const auto pose = pose_at(expected, tf.timestamp_s, 2e-6);
    ASSERT_TRUE(pose) << "tf at t=" << tf.timestamp_s << " outside the trajectory";
    EXPECT_NEAR(tf.pose.x(), pose->x(), 1e-5) << "tf at t=" << tf.timestamp_s;
    EXPECT_NEAR(tf.pose.y(), pose->y(), 1e-5) << "tf at t=" << tf.timestamp_s;
    EXPECT_NEAR(angle_difference(tf.pose.theta(), pose->theta()), 0.0, 1e-5)
        << "tf at t=" << tf.timestamp_s;
  }
}

}  // namespace laserslam::testing
