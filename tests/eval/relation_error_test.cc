// The relation-based error of Kümmerle et al. 2009: per relation, the estimated relative motion
// between the poses at t1 and t2 against the reference one; mean and standard deviation of the
// absolute and squared translational (m) and rotational (deg) errors.
#include "laserslam/eval/relation_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laserslam/common/error.h"
#include "laserslam/eval/relations_file.h"
#include "laserslam/geometry/angle.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::TemporaryDirectory;
using testing::write_text_file;

constexpr double kHalfPi = std::numbers::pi / 2.0;

// Three poses: along x, then up and turned left by 90 degrees.
Trajectory three_poses() {
  return {{1.0, Pose2(0, 0, 0)}, {2.0, Pose2(1, 0, 0)}, {3.0, Pose2(1, 1, kHalfPi)}};
}

// Relation 1 matches the trajectory exactly; relations 2 and 3 differ by hand-picked amounts.
const char* kTinyRelations =
    "# t1 t2 x y z roll pitch yaw\n"
    "1.0 2.0 1.0 0.0 0 0 0 0\n"
    "2.0 3.0 0.1 0.9 0 0 0 1.4707963267948966\n"  // π/2 - 0.1
    "\n"
    "1.0 3.0 1.0 1.3 0 0 0 1.7707963267948966\n";  // π/2 + 0.2

RelationsFile tiny_relations(const TemporaryDirectory& dir) {
  write_text_file(dir / "tiny.relations", kTinyRelations);
  return read_relations(dir / "tiny.relations");
}

std::string evaluation_error(const Trajectory& trajectory, const RelationsFile& relations,
                             const RelationErrorOptions& options = {}) {
  try {
    evaluate_relations(PoseIndex(trajectory), relations, options, "est.tum");
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(RelationError, ReproducesHandComputedErrorsOnATinyRelationsFile) {
  TemporaryDirectory dir;
  const RelationsFile relations = tiny_relations(dir);
  ASSERT_EQ(relations.relations.size(), 3U);
  EXPECT_EQ(relations.relations[2].line, 5U);
  const auto report = evaluate_relations(PoseIndex(three_poses()), relations, {}, "est");
  ASSERT_EQ(report.errors.size(), 3U);
  // Relation 2: estimated (0, 1, π/2) against (0.1, 0.9, π/2 - 0.1): |(-0.1, 0.1)| = √0.02.
  EXPECT_NEAR(report.errors[0].translation_m, 0.0, 1e-12);
  EXPECT_NEAR(report.errors[1].translation_m, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(report.errors[1].rotation_rad, 0.1, 1e-12);
  // Relation 3: estimated (1, 1, π/2) against (1, 1.3, π/2 + 0.2).
  EXPECT_NEAR(report.errors[2].translation_m, 0.3, 1e-12);
  EXPECT_NEAR(report.errors[2].rotation_rad, 0.2, 1e-12);
  EXPECT_EQ(report.errors[2].line, 5U);
  // Mean and sample standard deviation of {0, √0.02, 0.3} m, {0, 0.02, 0.09} m²,
  // {0, 5.7296, 11.4592} deg, {0, 32.83, 131.31} deg², worked out by hand.
  EXPECT_NEAR(report.translation_m.mean, 0.1471404521, 1e-9);
  EXPECT_NEAR(report.translation_m.standard_deviation, 0.1500817479, 1e-9);
  EXPECT_NEAR(report.translation_squared_m2.mean, 0.0366666667, 1e-9);
  EXPECT_NEAR(report.translation_squared_m2.standard_deviation, 0.0472581563, 1e-9);
  EXPECT_NEAR(report.rotation_deg.mean, 5.7295779513, 1e-9);
  EXPECT_NEAR(report.rotation_deg.standard_deviation, 5.7295779513, 1e-9);
  EXPECT_NEAR(report.rotation_squared_deg2.mean, 54.7134391669, 1e-8);
  EXPECT_NEAR(report.rotation_squared_deg2.standard_deviation, 68.3370636165, 1e-8);
  EXPECT_NEAR(report.translation_m.max, 0.3, 1e-12);

  const Metrics metrics = report.metrics();
  EXPECT_EQ(metrics.number("relation_count"), 3.0);
  EXPECT_EQ(metrics.number("relation_skipped"), 0.0);
  EXPECT_NEAR(metrics.number("relation_translation_error_mean_m"), 0.1471404521, 1e-9);
  EXPECT_NEAR(metrics.number("relation_translation_error_std_m"), 0.1500817479, 1e-9);
  EXPECT_NEAR(metrics.number("relation_translation_error_squared_mean_m2"), 0.0366666667, 1e-9);
  EXPECT_NEAR(metrics.number("relation_rotation_error_mean_deg"), 5.7295779513, 1e-9);
  EXPECT_NEAR(metrics.number("relation_rotation_error_squared_std_deg2"), 68.3370636165, 1e-8);
}

TEST(RelationError, EstimateFrameIsCartographersVariant) {
  TemporaryDirectory dir;
  RelationErrorOptions options;
  options.error_frame = RelationErrorFrame::kEstimate;
  const auto report =
      evaluate_relations(PoseIndex(three_poses()), tiny_relations(dir), options, "e");
  // e = δ ⊕ δ*⁻¹: |t - R(θ - θ*) t*| = |(0, 1) - R(0.1)·(0.1, 0.9)|, by hand 0.0950043.
  EXPECT_NEAR(report.errors[1].translation_m, 0.0950043113, 1e-9);
  EXPECT_NEAR(report.errors[2].translation_m, 0.2499842864, 1e-9);
  EXPECT_NEAR(report.errors[2].rotation_rad, 0.2, 1e-12);
}

TEST(RelationError, IndependentOfTheTrajectorysFrameAndOrder) {
  TemporaryDirectory dir;
  const RelationsFile relations = tiny_relations(dir);
  const Pose2 moved(12.5, -3.0, 2.0);
  Trajectory shifted;
  for (const auto& stamped : three_poses())
    shifted.push_back({stamped.timestamp_s, moved * stamped.pose});
  std::swap(shifted[0], shifted[2]);  // the index sorts by time
  const auto a = evaluate_relations(PoseIndex(three_poses()), relations, {}, "a");
  const auto b = evaluate_relations(PoseIndex(shifted), relations, {}, "b");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.errors[i].translation_m, b.errors[i].translation_m, 1e-12);
    EXPECT_NEAR(a.errors[i].rotation_rad, b.errors[i].rotation_rad, 1e-12);
  }
}

TEST(RelationError, MatchesTimestampsWithinTheTolerance) {
  TemporaryDirectory dir;
  Trajectory trajectory = three_poses();
  trajectory[1].timestamp_s = 2.00005;  // within 1e-4 s of the relations' 2.0
  const auto report = evaluate_relations(PoseIndex(trajectory), tiny_relations(dir), {}, "e");
  EXPECT_EQ(report.errors.size(), 3U);
  RelationErrorOptions strict;
  strict.lookup.timestamp_tolerance_s = 1e-5;
  EXPECT_EQ(evaluation_error(trajectory, tiny_relations(dir), strict),
            (dir / "tiny.relations").string() +
                ":2: t2: timestamp 2.000000 has no pose in est.tum (nearest pose 0.000050 s "
                "away, tolerance 0.000010 s)");
}

TEST(RelationError, TimestampNotInTrajectoryNamesRelationsLineAndField) {
  TemporaryDirectory dir;
  Trajectory trajectory = three_poses();
  trajectory.erase(trajectory.begin() + 2);  // no pose at t = 3
  EXPECT_EQ(evaluation_error(trajectory, tiny_relations(dir)),
            (dir / "tiny.relations").string() +
                ":3: t2: timestamp 3.000000 has no pose in est.tum (nearest pose 1.000000 s "
                "away, tolerance 0.000100 s)");
  trajectory.erase(trajectory.begin());  // and none at t = 1 either
  EXPECT_EQ(evaluation_error(trajectory, tiny_relations(dir)),
            (dir / "tiny.relations").string() +
                ":2: t1: timestamp 1.000000 has no pose in est.tum (nearest pose 1.000000 s "
                "away, tolerance 0.000100 s)");
}

TEST(RelationError, SkipMissingCountsTheRelationsItLeavesOut) {
  TemporaryDirectory dir;
  Trajectory trajectory = three_poses();
  trajectory.erase(trajectory.begin() + 2);
  RelationErrorOptions options;
  options.skip_missing = true;
  const auto report = evaluate_relations(PoseIndex(trajectory), tiny_relations(dir), options, "e");
  EXPECT_EQ(report.errors.size(), 1U);
  EXPECT_EQ(report.skipped, 2U);
  EXPECT_EQ(report.metrics().number("relation_skipped"), 2.0);
  // A single relation: its error, with a deviation of 0.
  EXPECT_NEAR(report.translation_m.mean, 0.0, 1e-12);
  EXPECT_EQ(report.translation_m.standard_deviation, 0.0);

  trajectory.erase(trajectory.begin());
  EXPECT_EQ(evaluation_error(trajectory, tiny_relations(dir), options),
            (dir / "tiny.relations").string() +
                ": none of its 3 relations has both timestamps in est.tum");
}

TEST(RelationError, InterpolationFillsStampsBetweenPosesWhenAskedTo) {
  TemporaryDirectory dir;
  // Poses at 0.5 s steps straddling t = 2; the relations ask for t = 1, 2, 3.
  const Trajectory trajectory = {{1.0, Pose2(0, 0, 0)},
                                 {1.75, Pose2(0.75, 0, 0)},
                                 {2.25, Pose2(1, 0.25, 0.5)},
                                 {3.0, Pose2(1, 1, kHalfPi)}};
  EXPECT_NE(evaluation_error(trajectory, tiny_relations(dir)), "");
  RelationErrorOptions options;
  options.lookup.interpolate = true;
  const auto report = evaluate_relations(PoseIndex(trajectory), tiny_relations(dir), options, "e");
  EXPECT_EQ(report.interpolated_poses, 2U);
  // Halfway between (0.75, 0, 0) and (1, 0.25, 0.5): (0.875, 0.125, 0.25).
  const Pose2 expected(0.875, 0.125, 0.25);
  const Relation first = tiny_relations(dir).relations[0];
  const RelationError direct =
      relation_error(Pose2(0, 0, 0), expected, first, RelationErrorFrame::kReference);
  EXPECT_NEAR(report.errors[0].translation_m, direct.translation_m, 1e-12);
  EXPECT_NEAR(report.errors[0].rotation_rad, 0.25, 1e-12);
  // Neighbours further apart than max_interpolation_gap_s give no pose.
  options.lookup.max_interpolation_gap_s = 0.4;
  EXPECT_NE(evaluation_error(trajectory, tiny_relations(dir), options), "");
}

TEST(RelationError, RotationErrorWrapsAroundPi) {
  const Relation relation{0.0, 1.0, Pose2(0, 0, 3.1), 1};
  const RelationError error =
      relation_error(Pose2(0, 0, 0), Pose2(0, 0, -3.1), relation, RelationErrorFrame::kReference);
  EXPECT_NEAR(error.rotation_rad, 2.0 * std::numbers::pi - 6.2, 1e-12);
}

TEST(RelationError, RejectsAbsurdOptions) {
  RelationErrorOptions options;
  options.lookup.timestamp_tolerance_s = -1.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options.lookup.timestamp_tolerance_s = 5.0;
  EXPECT_THROW(options.validate(), ConfigError);
  options = {};
  options.lookup.max_interpolation_gap_s = 0.0;
  EXPECT_THROW(options.validate(), ConfigError);
}

}  // namespace
}  // namespace laserslam
