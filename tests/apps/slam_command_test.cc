// `laserslam slam` and `laserslam localize` end to end on a short segment of a real raw log
// (MIT CSAIL, original time stamps, so the benchmark's relations apply): accuracy against the
// reference relations (Kümmerle et al. 2009), --resume, localization in the map just built,
// metrics.json, and one-line errors for bad input.
#include <gtest/gtest.h>

#include "laserslam/grid/map_export.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/log_source.h"
#include "laserslam/io/metrics.h"
#include "laserslam/io/tum_file.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::run_cli;
using testing::TemporaryDirectory;
using testing::write_text_file;

// Odometry worse than the logged one: every increment 10 % too long and turning 10 % too far
// plus 0.03 rad per metre (wheels of the wrong size, one of them worn), applied in the order the
// log gives them.
class WorseOdometry {
 public:
  Pose2 operator()(const Pose2& logged) {
    if (!last_logged_) {
      last_logged_ = last_worse_ = logged;
      return logged;
    }
    const Pose2 step = Pose2::between(*last_logged_, logged);
    const double distance = step.translation().norm();
    last_worse_ =
        *last_worse_ * Pose2(1.1 * step.x(), 1.1 * step.y(), 1.1 * step.theta() + 0.03 * distance);
    last_logged_ = logged;
    return *last_worse_;
  }

 private:
  std::optional<Pose2> last_logged_;
  std::optional<Pose2> last_worse_;
};

// Scans [begin, end) of a log (with the odometry between them) as a plain CARMEN file, the
// odometry made worse; the worse odometry at the scans goes to `odometry_tum`.
void write_segment(const std::filesystem::path& log, std::size_t begin, std::size_t end,
                   const std::filesystem::path& out, const std::filesystem::path& odometry_tum) {
  const auto source = open_log(log.string());
  CarmenWriter writer(out);
  WorseOdometry worse;
  Trajectory odometry;
  std::size_t scans = 0;
  while (auto measurement = source->next()) {
    auto* scan = std::get_if<LaserScan>(&*measurement);
    if (auto* reading = std::get_if<Odometry>(&*measurement)) reading->pose = worse(reading->pose);
    if (scan != nullptr && scan->odometry_pose) {
      scan->odometry_pose = worse(*scan->odometry_pose);
      scan->laser_pose = *scan->odometry_pose * scan->laser_offset;
      if (scans >= begin && scans < end)
        odometry.push_back({scan->timestamp_s, *scan->odometry_pose});
    }
    if (scans >= begin && scans < end) writer.write(*measurement);
    if (scan != nullptr && ++scans >= end) break;
  }
  writer.commit();
  write_tum(odometry_tum, odometry);
}

Metrics evaluate(const TemporaryDirectory& dir, const std::filesystem::path& trajectory,
                 const std::filesystem::path& relations, const std::string& name) {
  const auto result =
      run_cli({"eval", "--trajectory", trajectory.string(), "--relations", relations.string(),
               "--skip-missing", "--quiet", "--out", (dir / name).string()});
  EXPECT_EQ(result.exit_code, 0) << result.error;
  return Metrics::read(dir / name / "metrics.json");
}

// Known cells of a map written by a run, and how many of them another map knows too (both maps
// in the same frame: a resumed run continues the first run's map frame).
struct KnownCells {
  std::size_t in_first = 0;
  std::size_t in_both = 0;
};
KnownCells known_cells(const OccupancyGrid& first, const OccupancyGrid& second) {
  KnownCells known;
  const auto bounds = first.known_bounds();
  if (!bounds) return known;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
      if (!first.is_known({x, y})) continue;
      ++known.in_first;
      if (second.is_known({x, y})) ++known.in_both;
    }
  }
  return known;
}

constexpr std::size_t kScans = 240;  // about 45 m of the CSAIL log: seconds

TEST(SlamCommand, MapsARealLogSegmentFarBetterThanItsOdometry) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  LASERSLAM_REQUIRE_DATASET(relations, "csail/mit-csail.relations");
  TemporaryDirectory dir;
  write_segment(log, 0, kScans, dir / "segment.log", dir / "odometry.tum");
  write_segment(log, 0, kScans / 2, dir / "first.log", dir / "odometry_first.tum");
  write_segment(log, kScans / 2, kScans, dir / "second.log", dir / "odometry_second.tum");

  const auto slam = run_cli({"slam", "--log", (dir / "segment.log").string(), "--config",
                             (testing::source_dir() / "configs" / "slam.yaml").string(), "--out",
                             (dir / "out").string(), "--quiet"});
  ASSERT_EQ(slam.exit_code, 0) << slam.error;
  for (const char* file : {"map.pgm", "map.yaml", "map.png", "trajectory.tum", "corrected.log",
                           "state.lss", "neff.csv", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  const Metrics metrics = Metrics::read(dir / "out" / "metrics.json");
  EXPECT_EQ(metrics.number("scans"), static_cast<double>(kScans));
  EXPECT_GT(metrics.number("graph_nodes"), 10.0);
  EXPECT_GT(metrics.number("peak_rss_mib"), 0.0);

  // Accuracy against the benchmark's relations (Kümmerle et al. 2009): SLAM must undo what was
  // done to the odometry, and stay within GMapping's published whole-log figure in translation
  // (0.049 m) and a degree in rotation.
  const Metrics ours = evaluate(dir, dir / "out" / "trajectory.tum", relations, "eval");
  const Metrics odometry = evaluate(dir, dir / "odometry.tum", relations, "eval_odometry");
  ASSERT_GT(ours.number("relation_count"), 50.0);
  const double error_m = ours.number("relation_translation_error_mean_m");
  const double error_deg = ours.number("relation_rotation_error_mean_deg");
  EXPECT_LT(error_m, 0.049);
  EXPECT_LT(error_deg, 1.0);
  // The segment's relations are short (most under a metre), so the worse odometry shows mostly in
  // rotation (4.4° mean): SLAM must take most of it out, and be better in translation too.
  EXPECT_LT(error_deg, odometry.number("relation_rotation_error_mean_deg") / 3.0);
  EXPECT_LT(error_m, odometry.number("relation_translation_error_mean_m"));

  // --resume: the first half, then the second half on top of it, scores like the whole and
  // keeps the first half's map.
  ASSERT_EQ(run_cli({"slam", "--log", (dir / "first.log").string(), "--out",
                     (dir / "first").string(), "--quiet"})
                .exit_code,
            0);
  const auto resumed =
      run_cli({"slam", "--log", (dir / "second.log").string(), "--resume", (dir / "first").string(),
               "--out", (dir / "resumed").string(), "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.error;
  const Metrics resumed_metrics = Metrics::read(dir / "resumed" / "metrics.json");
  EXPECT_TRUE(std::get<bool>(resumed_metrics.values().at("resumed")));
  const Metrics continued = evaluate(dir, dir / "resumed" / "trajectory.tum", relations, "eval_r");
  EXPECT_GE(continued.number("relation_count"), ours.number("relation_count") - 5.0)
      << "the resumed trajectory holds both halves";
  EXPECT_LT(continued.number("relation_translation_error_mean_m"), 0.049);
  EXPECT_LT(continued.number("relation_rotation_error_mean_deg"), 1.0);
  const OccupancyGrid first_map = read_map(dir / "first" / "map.yaml");
  const OccupancyGrid resumed_map = read_map(dir / "resumed" / "map.yaml");
  const KnownCells known = known_cells(first_map, resumed_map);
  EXPECT_GT(known.in_first, 10000U);
  EXPECT_GE(known.in_both, 99 * known.in_first / 100)
      << "the resumed map keeps what only the first half saw";

  // localize: the same segment in the fixed map just built.
  const auto localize = run_cli({"localize", "--map", (dir / "out" / "map.yaml").string(), "--log",
                                 (dir / "segment.log").string(), "--out", (dir / "loc").string(),
                                 "--particles", "4", "--quiet"});
  ASSERT_EQ(localize.exit_code, 0) << localize.error;
  const Metrics located = Metrics::read(dir / "loc" / "metrics.json");
  EXPECT_GT(located.number("tracked_fraction"), 0.9);
  const Metrics in_map = evaluate(dir, dir / "loc" / "trajectory.tum", relations, "eval_loc");
  EXPECT_LT(in_map.number("relation_translation_error_mean_m"), 0.049);
}

// --resume with the particle filter: the back end behind it starts from the resumed map as the
// filter does (it crashed here until stop 22: the start was handed to the filter first).
TEST(SlamCommand, ResumesAFilterRunKeepingItsMap) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  LASERSLAM_REQUIRE_DATASET(relations, "csail/mit-csail.relations");
  TemporaryDirectory dir;
  write_segment(log, 0, kScans / 2, dir / "first.log", dir / "odometry_first.tum");
  write_segment(log, kScans / 2, kScans, dir / "second.log", dir / "odometry_second.tum");
  ASSERT_EQ(run_cli({"slam", "--method", "filter", "--particles", "4", "--log",
                     (dir / "first.log").string(), "--out", (dir / "first").string(), "--quiet"})
                .exit_code,
            0);
  const auto resumed = run_cli({"slam", "--method", "filter", "--particles", "4", "--log",
                                (dir / "second.log").string(), "--resume", (dir / "first").string(),
                                "--out", (dir / "resumed").string(), "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.error;
  const Metrics continued = evaluate(dir, dir / "resumed" / "trajectory.tum", relations, "eval_r");
  EXPECT_GT(continued.number("relation_count"), 50.0);
  EXPECT_LT(continued.number("relation_translation_error_mean_m"), 0.049);
  const KnownCells known =
      known_cells(read_map(dir / "first" / "map.yaml"), read_map(dir / "resumed" / "map.yaml"));
  EXPECT_GT(known.in_first, 10000U);
  EXPECT_GE(known.in_both, 99 * known.in_first / 100)
      << "the resumed map keeps what only the first half saw";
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
