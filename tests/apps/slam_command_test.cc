// `laserslam slam` and `laserslam localize` end to end on a short segment of a real raw log
// (MIT CSAIL, original time stamps, so the benchmark's relations apply): accuracy against the
// reference relations (Kümmerle et al. 2009), --resume, localization in the map just built,
// metrics.json, and one-line errors for bad input.
#include <gtest/gtest.h>

#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/metrics.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

// Scans [begin, end) of a log (with the odometry between them) as a plain CARMEN file.
void write_segment(const std::filesystem::path& log, std::size_t begin, std::size_t end,
                   const std::filesystem::path& out) {
  const auto source = open_log(log.string());
  CarmenWriter writer(out);
  std::size_t scans = 0;
  while (auto measurement = source->next()) {
    const bool scan = std::holds_alternative<LaserScan>(*measurement);
    if (scans >= begin && scans < end) writer.write(*measurement);
    if (scan && ++scans >= end) break;
  }
  writer.commit();
}

Metrics evaluate(const TemporaryDirectory& dir, const std::filesystem::path& trajectory,
                 const std::filesystem::path& relations, const std::string& name) {
  const auto result =
      run_cli({"eval", "--trajectory", trajectory.string(), "--relations", relations.string(),
               "--skip-missing", "--quiet", "--out", (dir / name).string()});
  EXPECT_EQ(result.exit_code, 0) << result.error;
  return Metrics::read(dir / name / "metrics.json");
}

constexpr std::size_t kScans = 240;  // about 45 m of the CSAIL log, 4 particles: seconds

TEST(SlamCommand, MapsARealLogSegmentWithinTheBenchmarkError) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  LASERSLAM_REQUIRE_DATASET(relations, "csail/mit-csail.relations");
  TemporaryDirectory dir;
  write_segment(log, 0, kScans, dir / "segment.log");
  write_segment(log, 0, kScans / 2, dir / "first.log");
  write_segment(log, kScans / 2, kScans, dir / "second.log");

  const auto slam = run_cli({"slam", "--log", (dir / "segment.log").string(), "--config",
                             (testing::source_dir() / "configs" / "slam.yaml").string(), "--out",
                             (dir / "out").string(), "--particles", "4", "--quiet"});
  ASSERT_EQ(slam.exit_code, 0) << slam.error;
  for (const char* file : {"map.pgm", "map.yaml", "map.png", "trajectory.tum", "corrected.log",
                           "state.lss", "neff.csv", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_EQ(metrics.number("scans"), static_cast<double>(kScans));
  EXPECT_GT(metrics.number("updates"), 10.0);
  EXPECT_GT(metrics.number("peak_rss_mib"), 0.0);

  // Accuracy: the relation error of the SLAM trajectory against the benchmark's relations.
  // (The raw odometry scores about 0.012 m on this segment: its relations are all short, and
  // odometry is good locally; the filter's worth shows on the whole log, see bench/.)
  const Metrics ours = evaluate(dir, dir / "out" / "trajectory.tum", relations, "eval");
  ASSERT_GT(ours.number("relation_count"), 50.0);
  const double error_m = ours.number("relation_translation_error_mean_m");
  const double error_deg = ours.number("relation_rotation_error_mean_deg");
  // GMapping's published figure on the whole log is 0.049 m, 0.6° (Kümmerle et al. 2009).
  // Measured 0.025 m on 240 scans with 4 particles.
  EXPECT_LT(error_m, 0.04);
  EXPECT_LT(error_deg, 1.0);

  // --resume: the first half, then the second half on top of it, scores like the whole.
  ASSERT_EQ(run_cli({"slam", "--log", (dir / "first.log").string(), "--out",
                     (dir / "first").string(), "--particles", "4", "--quiet"})
                .exit_code,
            0);
  const auto resumed =
      run_cli({"slam", "--log", (dir / "second.log").string(), "--resume", (dir / "first").string(),
               "--out", (dir / "resumed").string(), "--particles", "4", "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.error;
  const Metrics resumed_metrics = Metrics::read(dir / "resumed" / "metrics.json");
  EXPECT_TRUE(std::get<bool>(resumed_metrics.values().at("resumed")));
  const Metrics continued = evaluate(dir, dir / "resumed" / "trajectory.tum", relations, "eval_r");
  EXPECT_GE(continued.number("relation_count"), ours.number("relation_count") - 5.0)
      << "the resumed trajectory holds both halves";
  EXPECT_LT(continued.number("relation_translation_error_mean_m"), 0.05);
  EXPECT_LT(continued.number("relation_rotation_error_mean_deg"), 1.0);

  // localize: the same segment in the fixed map just built.
  const auto localize = run_cli({"localize", "--map", (dir / "out" / "map.yaml").string(), "--log",
                                 (dir / "segment.log").string(), "--out", (dir / "loc").string(),
                                 "--particles", "4", "--quiet"});
  ASSERT_EQ(localize.exit_code, 0) << localize.error;
  const Metrics located = Metrics::read(dir / "loc" / "metrics.json");
  EXPECT_GT(located.number("tracked_fraction"), 0.9);
  const Metrics in_map = evaluate(dir, dir / "loc" / "trajectory.tum", relations, "eval_loc");
  EXPECT_LT(in_map.number("relation_translation_error_mean_m"), 0.05);
}

TEST(SlamCommand, BadInputGivesOneLineErrors) {
  TemporaryDirectory dir;
  const auto missing = run_cli(
      {"slam", "--log", (dir / "none.log").string(), "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_EQ(missing.error, "laserslam: error: " + (dir / "none.log").string() + ": no such file\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));

  write_text_file(dir / "in.log", "ODOM 0 0 0 0 0 0 1 h 1\n");
  const auto bad_value = run_cli({"slam", "--log", (dir / "in.log").string(), "--out",
                                  (dir / "out").string(), "--set", "slam.particles=0"});
  EXPECT_NE(bad_value.exit_code, 0);
  EXPECT_NE(bad_value.error.find("slam.particles"), std::string::npos) << bad_value.error;
  EXPECT_EQ(std::count(bad_value.error.begin(), bad_value.error.end(), '\n'), 1) << bad_value.error;

  const auto no_laser = run_cli(
      {"slam", "--log", (dir / "in.log").string(), "--out", (dir / "out").string(), "--quiet"});
  EXPECT_NE(no_laser.exit_code, 0);
  EXPECT_NE(no_laser.error.find("no laser scans"), std::string::npos) << no_laser.error;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json")) << "no half-written output";

  const auto no_state = run_cli({"slam", "--log", (dir / "in.log").string(), "--resume",
                                 (dir / "nothing").string(), "--out", (dir / "out2").string()});
  EXPECT_NE(no_state.exit_code, 0);
  EXPECT_NE(no_state.error.find("state.lss"), std::string::npos) << no_state.error;

  const auto no_map = run_cli({"localize", "--map", (dir / "none.yaml").string(), "--log",
                               (dir / "in.log").string(), "--out", (dir / "out3").string()});
  EXPECT_NE(no_map.exit_code, 0);
  EXPECT_NE(no_map.error.find("none.yaml"), std::string::npos) << no_map.error;
}

}  // namespace
}  // namespace laserslam
