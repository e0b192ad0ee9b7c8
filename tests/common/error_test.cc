#include "laserslam/common/error.h"

#include <gtest/gtest.h>

#include <string>

namespace laserslam {
namespace {

// The CLI prints an error's what() as its one line: bytes of the input quoted in the message (a
// YAML scalar "a\nb", a NUL in a bag header) must not break it (found by fuzz/options_yaml).
TEST(InputError, ControlCharactersOfTheInputAreEscaped) {
  const InputError error("w.yaml", 3, "objects[0].type", std::string("got 'a\nb\r\0c'", 12));
  EXPECT_EQ(std::string(error.what()), "w.yaml:3: objects[0].type: got 'a\\nb\\r\\x00c'");
}

TEST(ConfigError, ControlCharactersOfTheValueAreEscaped) {
  const ConfigError error("log_pose", "'x\ny' is not one of: logged, odometry");
  EXPECT_EQ(std::string(error.what()), "option log_pose: 'x\\ny' is not one of: logged, odometry");
}

TEST(InputError, TabsAndTextAreKept) {
  const InputError error("a.log", 7, "FLASER", "range 3: 'x\ty' is not a number");
  EXPECT_EQ(std::string(error.what()), "a.log:7: FLASER: range 3: 'x\ty' is not a number");
}

}  // namespace
}  // namespace laserslam
