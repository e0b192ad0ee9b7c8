# Fuzz targets, one line each (docs/fuzzing.md "Adding a target"). Every parser gets one.
add_custom_target(fuzz_all)

add_library(laserslam_fuzz_support STATIC support/fuzz_support.cc)
target_include_directories(laserslam_fuzz_support PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(laserslam_fuzz_support PUBLIC laserslam_io PRIVATE laserslam_flags)
target_compile_definitions(laserslam_fuzz_support PRIVATE
                           LASERSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The tests' ROS 1 bag writer makes the bag seeds.
add_library(laserslam_fuzz_bag_writer STATIC "${PROJECT_SOURCE_DIR}/tests/support/bag_writer.cc")
target_include_directories(laserslam_fuzz_bag_writer PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(laserslam_fuzz_bag_writer PUBLIC laserslam_io PRIVATE laserslam_flags)

laserslam_fuzz_target(carmen_log SOURCES targets/carmen_log.cc DEPS laserslam_io)
laserslam_fuzz_target(ros1_bag SOURCES targets/ros1_bag.cc DEPS laserslam_fuzz_bag_writer)
laserslam_fuzz_target(ros_messages SOURCES targets/ros_messages.cc
                      DEPS laserslam_fuzz_bag_writer)
laserslam_fuzz_target(bag_compression SOURCES targets/bag_compression.cc
                      DEPS laserslam_fuzz_bag_writer)
laserslam_fuzz_target(options_yaml SOURCES targets/options_yaml.cc DEPS laserslam_eval laserslam_sim)
laserslam_fuzz_target(map_yaml SOURCES targets/map_yaml.cc DEPS laserslam_grid)
laserslam_fuzz_target(image_file SOURCES targets/image_file.cc DEPS laserslam_io)
laserslam_fuzz_target(marker_file SOURCES targets/marker_file.cc DEPS laserslam_io)
laserslam_fuzz_target(relations_file SOURCES targets/relations_file.cc DEPS laserslam_eval)
laserslam_fuzz_target(tum_file SOURCES targets/tum_file.cc DEPS laserslam_io)
laserslam_fuzz_target(trajectory_file SOURCES targets/trajectory_file.cc DEPS laserslam_eval)
laserslam_fuzz_target(world_file SOURCES targets/world_file.cc DEPS laserslam_sim)
# These two compile their parser's file themselves instead of linking the whole pipelines module
# (two thirds of the library), to keep the clang build small.
set(pipelines "${PROJECT_SOURCE_DIR}/src/laserslam/pipelines")
laserslam_fuzz_target(lawn_input SOURCES targets/lawn_input.cc ${pipelines}/lawn_input.cc
                      ${pipelines}/lawn_truth.cc DEPS laserslam_perception)
laserslam_fuzz_target(slam_state SOURCES targets/slam_state.cc ${pipelines}/slam_state.cc
                      DEPS laserslam_grid)
laserslam_fuzz_target(device_telegrams SOURCES targets/device_telegrams.cc DEPS laserslam_devices)

# The list scripts/fuzz runs.
get_property(targets GLOBAL PROPERTY LASERSLAM_FUZZ_TARGETS)
list(JOIN targets "\n" targets_text)
file(WRITE "${CMAKE_BINARY_DIR}/fuzz_targets.txt" "${targets_text}\n")
