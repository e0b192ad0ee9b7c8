# laserslam_module(NAME DEPS <modules or targets>...)
# Builds src/laserslam/NAME/*.cc into the static library laserslam_NAME. A module may link only
# the modules below it (docs/architecture.md), so the layering is checked by the linker. A nested
# module (NAME = pipelines/helmet) is the target laserslam_pipelines_helmet.
function(laserslam_module path)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  string(REPLACE "/" "_" name "${path}")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${path}/*.cc")
  if(sources)
    add_library(laserslam_${name} STATIC ${sources})
    target_include_directories(laserslam_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(laserslam_${name} PUBLIC ${ARG_DEPS} PRIVATE laserslam_flags)
  else()
    # A module with headers only (or none yet) is an interface library.
    add_library(laserslam_${name} INTERFACE)
    target_include_directories(laserslam_${name} INTERFACE "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(laserslam_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(laserslam::${name} ALIAS laserslam_${name})
endfunction()

# laserslam_tests(NAME DEPS ...) builds tests/NAME/*.cc into one GoogleTest executable.
# The headers nearly every test file parses (GoogleTest, Eigen, the standard library), compiled
# once per test executable instead of once per file: they were about 3 s of every test file's
# compile, twice per CI run (Release and sanitizer trees). Tests only: the library and the CLI
# build without, so that a file's missing #include still fails there.
option(LASERSLAM_PRECOMPILE_TEST_HEADERS "Precompile the headers every test file parses" ON)
function(laserslam_test_headers target)
  if(NOT LASERSLAM_PRECOMPILE_TEST_HEADERS)
    return()
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # With the headers precompiled GCC 12 reports its middle-end warnings inside the standard
    # headers (char_traits' memcpy, inlined from std::string's operator+), which it keeps quiet
    # as system-header code otherwise: false -Wstringop-overflow and -Warray-bounds errors (the
    # family of GCC bug 105329, fixed in GCC 13; -Wno-restrict in Warnings.cmake is the same
    # bug's other face). The library and the CLI, built without, keep both warnings.
    target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
  endif()
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                            <algorithm> <cmath> <filesystem> <map> <memory> <optional> <string>
                            <vector>)
endfunction()

function(laserslam_tests name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc")
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${ARG_DEPS} laserslam_test_support GTest::gtest_main
                                              GTest::gmock laserslam_flags)
  laserslam_test_headers(${name}_tests)
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()
