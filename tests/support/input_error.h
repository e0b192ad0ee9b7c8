#pragma once

#include <gtest/gtest.h>

#include <string>

#include "laserslam/common/error.h"

namespace laserslam::testing {

// what() of the InputError `run` throws; a test failure and "" when it throws none.
template <typename Run>
std::string input_error_of(Run&& run) {
  try {
    run();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace laserslam::testing
