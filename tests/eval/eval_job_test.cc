// The eval job's options file and its guard against an evaluation with nothing to compare to.
#include "laserslam/eval/eval_job.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/io/options_yaml.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

TEST(EvalJob, ConfigsEvalYamlListsTheDefaults) {
  EvalJobOptions loaded;
  loaded.relations.lookup.timestamp_tolerance_s = 0.5;  // the file must set it back
  load_options_file(testing::source_dir() / "configs" / "eval.yaml", loaded);
  EXPECT_EQ(options_to_yaml(loaded), options_to_yaml(EvalJobOptions{}));
}

TEST(EvalJob, NeedsRelationsOrAReference) {
  EXPECT_THROW(run_eval_job({"est.tum", {}, {}}, {}), ConfigError);
}

}  // namespace
}  // namespace laserslam
