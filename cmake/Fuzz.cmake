# Fuzzing (docs/fuzzing.md). LASERSLAM_FUZZ builds every target of fuzz/ as a libFuzzer binary,
# with the library instrumented for coverage and checked by ASan and UBSan; it needs clang
# (scripts/fuzz configures build/fuzz so). Without it (gcc, the normal builds) only the replay
# drivers are built, which the test suite runs over the seeds and the saved regressions.
option(LASERSLAM_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(LASERSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LASERSLAM_FUZZ needs clang (configure with CXX=clang++; scripts/fuzz)")
  endif()
  target_compile_options(laserslam_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(laserslam_flags INTERFACE -fsanitize=address,undefined)
endif()

# laserslam_fuzz_target(NAME SOURCES <files> DEPS <targets>)
# One fuzz target: SOURCES (relative to fuzz/) define LLVMFuzzerTestOneInput and
# laserslam::fuzz::write_seeds (fuzz/support/fuzz_support.h). Builds
#   fuzz_NAME          the libFuzzer binary (LASERSLAM_FUZZ only),
#   fuzz_NAME_replay   the same entry function under a plain main (every build),
# and the test fuzz_replay.NAME: the replay driver over the target's generated seeds,
# fuzz/seeds/NAME and fuzz/regressions/NAME.
function(laserslam_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES targets/${name}.cc)
  endif()
  add_executable(fuzz_${name}_replay ${ARG_SOURCES} support/replay_main.cc)
  target_link_libraries(fuzz_${name}_replay PRIVATE laserslam_fuzz_support ${ARG_DEPS}
                                                    laserslam_flags)
  add_dependencies(fuzz_all fuzz_${name}_replay)
  if(LASERSLAM_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE laserslam_fuzz_support ${ARG_DEPS} laserslam_flags)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${name})
  endif()
  if(LASERSLAM_BUILD_TESTS)
    add_test(NAME fuzz_replay.${name}
             COMMAND fuzz_${name}_replay --write-seeds "${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}"
                     --datasets "${LASERSLAM_DATASETS_DIR}"
                     "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}"
                     "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  set_property(GLOBAL APPEND PROPERTY LASERSLAM_FUZZ_TARGETS ${name})
endfunction()
