// Relations files of the SLAM benchmark: `t1 t2 x y z roll pitch yaw` a line.
#include "laserslam/eval/relations_file.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;
using testing::write_text_file;

std::string read_error(const TemporaryDirectory& dir, const std::string& text) {
  write_text_file(dir / "r.relations", text);
  try {
    read_relations(dir / "r.relations");
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return "";
}

TEST(RelationsFile, ReadsRelationsSkippingCommentsAndBlankLines) {
  TemporaryDirectory dir;
  write_text_file(dir / "r.relations",
                  "# timestamp1 timestamp2 x y z roll pitch yaw\n\n"
                  "976052905.167303 976052911.885496 -0.056990 -0.128430 0.000000 0.000000 "
                  "-0.000000 -1.682210\r\n");
  const RelationsFile file = read_relations(dir / "r.relations");
  ASSERT_EQ(file.relations.size(), 1U);
  const Relation& relation = file.relations[0];
  EXPECT_EQ(relation.line, 3U);
  EXPECT_DOUBLE_EQ(relation.timestamp1_s, 976052905.167303);
  EXPECT_DOUBLE_EQ(relation.timestamp2_s, 976052911.885496);
  EXPECT_TRUE(relation.motion.is_approx(Pose2(-0.05699, -0.12843, -1.68221), 1e-12));
}

TEST(RelationsFile, MalformedLinesNameFileLineAndField) {
  TemporaryDirectory dir;
  const std::string file = (dir / "r.relations").string();
  const std::string good = "1 2 0.5 0 0 0 0 0.1\n";
  EXPECT_EQ(read_error(dir, good + "1 2 0.5 0 0 0 0\n"),
            file + ":2: relation: expected 8 fields (t1 t2 x y z roll pitch yaw), got 7");
  EXPECT_EQ(read_error(dir, good + "1 2 0.5 0 0 0 0 abc\n"),
            file + ":2: relation: yaw: 'abc' is not a number");
  EXPECT_EQ(read_error(dir, "1 nan 0.5 0 0 0 0 0\n"),
            file + ":1: relation: t2: 'nan' is not finite");
  EXPECT_EQ(read_error(dir, "1 2 0.5 0 0 0.2 0 0\n"),
            file + ":1: relation: roll: 0.2 is not 0; only planar relations can be evaluated");
  EXPECT_EQ(read_error(dir, "# only a comment\n\n"), file + ": holds no relations");
  EXPECT_EQ(read_error(dir, ""), file + ": holds no relations");
}

TEST(RelationsFile, MissingFileIsAnInputError) {
  TemporaryDirectory dir;
  EXPECT_THROW(read_relations(dir / "none.relations"), InputError);
}

}  // namespace
}  // namespace laserslam
