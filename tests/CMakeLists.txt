include(GoogleTest)

# Test files keep their own small helpers (kPi, scan builders) in anonymous namespaces, which clash
# when files share a unit: tests build file by file even when the rest is a unity build.
set(CMAKE_UNITY_BUILD OFF)

add_library(laserslam_test_support STATIC support/test_support.cc support/synthetic_world.cc
                                          support/synthetic_scene.cc support/bag_writer.cc
                                          support/run_mcap_reader.cc)
target_include_directories(laserslam_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
laserslam_test_headers(laserslam_test_support)
target_link_libraries(laserslam_test_support PUBLIC laserslam GTest::gtest PRIVATE laserslam_flags)
target_compile_definitions(laserslam_test_support PRIVATE
  LASERSLAM_DATASETS_DIR="${LASERSLAM_DATASETS_DIR}"
  LASERSLAM_CLI_PATH="$<TARGET_FILE:laserslam_cli>"
  LASERSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One test executable per module, mirroring src/laserslam/<module>; tests/pipelines/<folder>/
# mirrors the pipelines layer's folders in one executable (a link per folder costs CI time).
foreach(module common geometry sensors io sim devices eval grid matching landmarks perception slam
               navigation report pipelines web)
  laserslam_tests(${module} DEPS laserslam)
endforeach()
# End-to-end tests of the CLI (bad input table, outputs read back).
laserslam_tests(apps DEPS laserslam)
add_dependencies(apps_tests laserslam_cli)

# run.mcap of a slam run decoded by Foxglove's TypeScript libraries (npm packages installed by
# scripts/install-node-deps, which scripts/test calls; skipped without them or the datasets).
add_test(NAME FoxgloveDecodesRunMcap
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/foxglove/check_run_mcap.sh"
                 "$<TARGET_FILE:laserslam_cli>" "${LASERSLAM_DATASETS_DIR}")
set_tests_properties(FoxgloveDecodesRunMcap PROPERTIES SKIP_RETURN_CODE 77 LABELS apps)
# `record --out FILE.mcap` against the LMS1xx emulator, ended by SIGINT, decoded by the same
# libraries and compared with a CARMEN recording of the same stream (skipped without them).
add_test(NAME FoxgloveDecodesRecordedMcap
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/foxglove/check_record_mcap.sh"
                 "$<TARGET_FILE:laserslam_cli>")
set_tests_properties(FoxgloveDecodesRecordedMcap PROPERTIES SKIP_RETURN_CODE 77 LABELS apps)

# The function-length check's scan (scripts/check-function-length, run by scripts/lint) on C++
# that tries to fool it: braces in strings, raw strings, comments, lambdas, initializer lists.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME scripts.check_function_length_self_test
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check-function-length"
                 --self-test "${CMAKE_CURRENT_SOURCE_DIR}/scripts/function_length_cases.txt")

# Browser tests (tests/browser/*.mjs): Debian's chromium driven by playwright-core (npm ci by
# scripts/install-browser-deps). They exit 77 (skipped) with a message when chromium, node or
# playwright-core is missing; the sanitizer build skips them (its binaries are slow, and the page
# and the HTTP path are the Release suite's to test).
find_program(LASERSLAM_NODE node)
set(browser_tests report_page live_slam live_headslam live_navigate)
foreach(name ${browser_tests})
  set(script "${CMAKE_CURRENT_SOURCE_DIR}/browser/report_page_test.mjs")
  set(extra --datasets "${LASERSLAM_DATASETS_DIR}")
  if(name MATCHES "^live_(.*)$")
    set(script "${CMAKE_CURRENT_SOURCE_DIR}/browser/live_page_test.mjs")
    set(extra --command "${CMAKE_MATCH_1}")
  endif()
  if(LASERSLAM_SANITIZE OR NOT LASERSLAM_NODE)
    set(reason "node not found")
    if(LASERSLAM_SANITIZE)
      set(reason "browser tests run in the Release suite only")
    endif()
    add_test(NAME browser_${name} COMMAND sh -c "echo 'SKIP: ${reason}'; exit 77")
  else()
    add_test(NAME browser_${name}
             COMMAND "${LASERSLAM_NODE}" "${script}" --cli "$<TARGET_FILE:laserslam_cli>" ${extra}
                     --work "${CMAKE_CURRENT_BINARY_DIR}/browser/${name}")
  endif()
  set_tests_properties(browser_${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS browser
                                                  TIMEOUT 600 RESOURCE_LOCK browser)
endforeach()
