#include <gtest/gtest.h>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/marker_file.h"
#include "laserslam/io/metrics.h"
#include "laserslam/io/tum_file.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;

TEST(AtomicFile, AppearsOnlyOnCommit) {
  TemporaryDirectory dir;
  {
    AtomicFile file(dir / "a.txt");
    file.stream() << "hello";
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
    file.commit();
  }
  EXPECT_EQ(testing::read_text_file(dir / "a.txt"), "hello");
  {
    AtomicFile file(dir / "b.txt");
    file.stream() << "half";
  }
  EXPECT_EQ(testing::list_files(dir.path()).size(), 1U);
}

TEST(AtomicFile, UnwritableFolderIsAnOutputError) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "file", "x");
  EXPECT_THROW(AtomicFile(dir / "file" / "inside.txt"), OutputError);
  EXPECT_THROW(prepare_output_directory(dir / "file" / "out"), OutputError);
}

TEST(OutputDirectory, AFailedJobLeavesNoEmptyFolderBehind) {
  TemporaryDirectory dir;
  const auto out = dir / "runs" / "first";
  try {
    const OutputDirectory output(out);
    EXPECT_TRUE(std::filesystem::is_directory(out));
    throw InputError("log.txt", 3, "range", "not a number");
  } catch (const InputError&) {
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));
}

TEST(OutputDirectory, KeepsFoldersThatSucceededExistedOrHoldFiles) {
  TemporaryDirectory dir;
  { const OutputDirectory output(dir / "done"); }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "done"));
  try {
    const OutputDirectory output(dir / "done");
    throw InputError("log.txt", 1, "type", "unknown");
  } catch (const InputError&) {
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "done"));
  try {
    const OutputDirectory output(dir / "partial" / "out");
    testing::write_text_file(dir / "partial" / "out" / "kept.txt", "x");
    throw InputError("log.txt", 1, "type", "unknown");
  } catch (const InputError&) {
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "partial" / "out" / "kept.txt"));
}

TEST(ImageFiles, PgmAndPngRoundTrip) {
  TemporaryDirectory dir;
  GrayImage image(5, 3, 7);
  image.at(4, 2) = 200;
  image.at(0, 1) = 0;
  write_pgm(dir / "a.pgm", image);
  const GrayImage pgm = read_pgm(dir / "a.pgm");
  EXPECT_EQ(pgm.width, 5);
  EXPECT_EQ(pgm.height, 3);
  EXPECT_EQ(pgm.pixels, image.pixels);
  write_png(dir / "a.png", image);
  EXPECT_EQ(read_png_gray(dir / "a.png").pixels, image.pixels);
  RgbImage color(4, 4, {10, 20, 30});
  color.set(1, 2, {255, 0, 0});
  write_png(dir / "c.png", color);
  const RgbImage back = read_png_rgb(dir / "c.png");
  EXPECT_EQ(back.pixels, color.pixels);
}

TEST(ImageFiles, BadImagesNameTheFile) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "x.pgm", "P5\n10 10\n255\nshort");
  try {
    read_pgm(dir / "x.pgm");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), (dir / "x.pgm").string() + ": PGM: pixel data truncated");
  }
  EXPECT_THROW(read_png_gray(dir / "x.pgm"), InputError);
}

TEST(MapYaml, RoundTripAndMissingKey) {
  TemporaryDirectory dir;
  MapYaml yaml;
  yaml.resolution_m = 0.1;
  yaml.origin_x_m = -12.5;
  yaml.origin_y_m = 3.25;
  write_map_yaml(dir / "map.yaml", yaml);
  const MapYaml read = read_map_yaml(dir / "map.yaml");
  EXPECT_EQ(read.image, "map.pgm");
  EXPECT_DOUBLE_EQ(read.resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(read.origin_x_m, -12.5);
  EXPECT_DOUBLE_EQ(read.origin_y_m, 3.25);
  EXPECT_DOUBLE_EQ(read.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(read.free_thresh, 0.196);
  testing::write_text_file(dir / "bad.yaml", "image: m.pgm\nresolution: 0.05\n");
  try {
    read_map_yaml(dir / "bad.yaml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), (dir / "bad.yaml").string() + ": origin: missing key");
  }
}

TEST(TumFile, RoundTrip) {
  TemporaryDirectory dir;
  const Trajectory trajectory{{0.5, Pose2(1, 2, 0.3)}, {1.5, Pose2(-1, 0.25, -3.0)}};
  write_tum(dir / "t.tum", trajectory);
  const Trajectory read = read_tum(dir / "t.tum");
  ASSERT_EQ(read.size(), 2U);
  EXPECT_DOUBLE_EQ(read[1].timestamp_s, 1.5);
  EXPECT_TRUE(read[1].pose.is_approx(trajectory[1].pose, 1e-6));
  EXPECT_TRUE(read[0].pose.is_approx(trajectory[0].pose, 1e-6));
}

TEST(MarkerFile, RoundTripAndMalformedLine) {
  TemporaryDirectory dir;
  const std::vector<ReferenceMarker> markers{{"M1", {1.5, -2.25}, 10.125}, {"M2", {0, 3}, 20}};
  write_markers(dir / "markers.txt", markers);
  const auto read = read_markers(dir / "markers.txt");
  ASSERT_EQ(read.size(), 2U);
  EXPECT_EQ(read[0].id, "M1");
  EXPECT_EQ(read[0].position_m, markers[0].position_m);
  EXPECT_EQ(read[1].timestamp_s, 20.0);
  testing::write_text_file(dir / "bad.txt", "# id x y t\nM1 1 2\n");
  try {
    read_markers(dir / "bad.txt");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(
        std::string(error.what()),
        (dir / "bad.txt").string() + ":2: M1: expected 4 fields (id x_m y_m timestamp_s), got 3");
  }
}

TEST(Metrics, WritesFlatJsonAndReadsBack) {
  TemporaryDirectory dir;
  Metrics metrics;
  metrics.set("max_marker_error_m", 0.25);
  metrics.set("scans", std::size_t{12});
  metrics.set("loop_closed", true);
  metrics.set("dataset", "intel");
  metrics.set("undefined_m", std::nan(""));
  metrics.write(dir.path());
  const Metrics read = Metrics::read(dir / "metrics.json");
  EXPECT_DOUBLE_EQ(read.number("max_marker_error_m"), 0.25);
  EXPECT_DOUBLE_EQ(read.number("scans"), 12.0);
  EXPECT_DOUBLE_EQ(read.number("loop_closed"), 1.0);
  EXPECT_TRUE(std::isnan(read.number("undefined_m")));
  EXPECT_NE(testing::read_text_file(dir / "metrics.json").find("\"undefined_m\": null"),
            std::string::npos);
}

}  // namespace
}  // namespace laserslam
