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
# These two compile their parser's file themselves instead of linking their pipelines module
# (and the modules below it), to keep the clang build small.
set(pipelines "${PROJECT_SOURCE_DIR}/src/laserslam/pipelines")
laserslam_fuzz_target(lawn_input SOURCES targets/lawn_input.cc ${pipelines}/lawn/lawn_input.cc
                      ${pipelines}/lawn/lawn_truth.cc DEPS laserslam_perception)
laserslam_fuzz_target(slam_state SOURCES targets/slam_state.cc ${pipelines}/slam/slam_state.cc
                      DEPS laserslam_grid)
laserslam_fuzz_target(device_telegrams SOURCES targets/device_telegrams.cc DEPS laserslam_devices)
# ROS 2 bags; the MCAP seeds include the conformance suite's files, laid out again from their
# .json by the tests' rebuilder (the suite's .mcap are Git LFS pointers).
add_library(laserslam_fuzz_mcap_rebuild STATIC
            "${PROJECT_SOURCE_DIR}/tests/io/mcap_conformance_rebuild.cc")
target_include_directories(laserslam_fuzz_mcap_rebuild PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(laserslam_fuzz_mcap_rebuild PUBLIC laserslam_io nlohmann_json::nlohmann_json
                      PRIVATE laserslam_flags)
laserslam_fuzz_target(mcap SOURCES targets/mcap.cc DEPS laserslam_fuzz_mcap_rebuild)
laserslam_fuzz_target(cdr SOURCES targets/cdr.cc DEPS laserslam_io)
laserslam_fuzz_target(rosbag2_metadata SOURCES targets/rosbag2_metadata.cc DEPS laserslam_io)
laserslam_fuzz_target(report_page SOURCES targets/report_page.cc DEPS laserslam_report)
laserslam_fuzz_target(request_path SOURCES targets/request_path.cc DEPS laserslam_web)

# The list scripts/fuzz runs.
get_property(targets GLOBAL PROPERTY LASERSLAM_FUZZ_TARGETS)
list(JOIN targets "\n" targets_text)
file(WRITE "${CMAKE_BINARY_DIR}/fuzz_targets.txt" "${targets_text}\n")
