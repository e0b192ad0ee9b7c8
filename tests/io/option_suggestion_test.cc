// What `--set` and a config file say of a key no options struct has: the key the user most
// likely meant, or nothing when no key is close.
#include "laserslam/io/option_suggestion.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace laserslam {
namespace {

// The lawn job's matcher keys as they are since the one scan matcher.
const std::vector<std::string> kLawnKeys = {
    "job.matcher.min_points",
    "job.matcher.sigma_m",
    "job.matcher.point_to_line.min_matched_fraction",
    "job.matcher.point_to_line.normal_radius_m",
    "job.poses.origin_lat_lon_alt",
};

TEST(OptionSuggestion, AKeyMovedUnderAnotherStructIsFoundByItsName) {
  EXPECT_EQ(closest_option_key("job.matcher.min_matched_fraction", kLawnKeys),
            "job.matcher.point_to_line.min_matched_fraction");
}

TEST(OptionSuggestion, AKeyRenamedShorterIsFoundByItsWordsUnderTheSameParent) {
  EXPECT_EQ(closest_option_key("job.matcher.min_matched_points", kLawnKeys),
            "job.matcher.min_points");
  // The same words under another parent are another option.
  EXPECT_EQ(closest_option_key("job.poses.min_matched_points", kLawnKeys), std::nullopt);
}

TEST(OptionSuggestion, ATypoIsFoundWithinTwoEdits) {
  EXPECT_EQ(closest_option_key("job.matcher.sigma_n", kLawnKeys), "job.matcher.sigma_m");
  EXPECT_EQ(closest_option_key("job.matcher.sgima_m", kLawnKeys), "job.matcher.sigma_m");
  EXPECT_EQ(closest_option_key("job.matcher.gamma_x", kLawnKeys), std::nullopt);
}

TEST(OptionSuggestion, TheMessageSaysWhatToWriteInstead) {
  EXPECT_EQ(unknown_option_message("job.matcher.min_matched_points", kLawnKeys),
            "unknown option (did you mean 'job.matcher.min_points'?)");
  EXPECT_EQ(unknown_option_message("mapper.grid.cell_size", kLawnKeys), "unknown option");
}

}  // namespace
}  // namespace laserslam
