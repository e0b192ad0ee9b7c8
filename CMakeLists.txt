cmake_minimum_required(VERSION 3.25)
project(laserslam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LASERSLAM_WERROR "Treat compiler warnings as errors" ON)
option(LASERSLAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LASERSLAM_BUILD_TESTS "Build the test suite" ON)
option(LASERSLAM_BUILD_BENCH "Build the benchmarks" ON)

# Rebuilds after merges are cheaper with ccache; it is optional (not installed by the scripts).
find_program(LASERSLAM_CCACHE ccache)
if(LASERSLAM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${LASERSLAM_CCACHE}")
endif()

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Module.cmake)
include(cmake/Fuzz.cmake)

# Real public logs live beside the project (../shared/datasets); tests skip when absent.
set(LASERSLAM_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets"
    CACHE PATH "Folder holding the shared public laser logs")

add_subdirectory(src/laserslam)
add_subdirectory(apps)
if(LASERSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LASERSLAM_BUILD_TESTS OR LASERSLAM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(LASERSLAM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
