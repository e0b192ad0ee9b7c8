// The headslam presets: the config files in configs/ spell out exactly the built-in presets, and
// the paper's preset holds the paper's settings.
#include "laserslam/pipelines/helmet/headslam_presets.h"

#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/io/options_yaml.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

// A config file loaded over options that differ from the preset in every field it sets.
void expect_file_spells_out(const std::string& file, const HeadSlamOptions& preset,
                            const HeadSlamOptions& other) {
  HeadSlamOptions loaded = other;
  load_options_file(testing::source_dir() / "configs" / file, loaded);
  EXPECT_EQ(options_to_yaml(loaded), options_to_yaml(preset)) << file;
}

TEST(HeadSlamPresets, ConfigFilesAreThePresets) {
  expect_file_spells_out("headslam.yaml", headslam_laserslam_options(), headslam_paper_options());
  expect_file_spells_out("headslam-paper.yaml", headslam_paper_options(),
                         headslam_laserslam_options());
}

TEST(HeadSlamPresets, PaperPresetHasThePapersSettings) {
  const HeadSlamOptions paper = headslam_paper_options();
  EXPECT_EQ(paper.slam.particles, 100U);
  EXPECT_EQ(paper.slam.update.every_nth_scan, 5U);
  EXPECT_DOUBLE_EQ(paper.slam.update.angular_update_rad, 0.5);
  EXPECT_EQ(paper.step.mode, StepOdometryMode::kFixedSpeed);
  EXPECT_DOUBLE_EQ(paper.step.walking_speed_mps, 1.35);
  EXPECT_DOUBLE_EQ(paper.slam.range_data.no_return_clear_distance_m, 0.0);
  paper.validate();
  headslam_laserslam_options().validate();
}

TEST(HeadSlamPresets, UnknownPresetNamesTheKnownOnes) {
  try {
    headslam_preset("gmapping");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("known: paper, laserslam"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace laserslam
