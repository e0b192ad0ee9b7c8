// The relation-based error on the real benchmark data (../shared/datasets): MIT CSAIL's relations
// scored against its raw odometry, and against a trajectory built to satisfy the relations.
#include <gtest/gtest.h>

#include <map>
#include <queue>

#include "laserslam/eval/eval_job.h"
#include "laserslam/eval/relation_error.h"
#include "laserslam/eval/relations_file.h"
#include "laserslam/eval/trajectory_file.h"
#include "laserslam/io/tum_file.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

// Chains the relations along a spanning tree of their graph (breadth first from the first
// relation's first pose), so that every tree relation holds exactly. Marks the tree relations.
Trajectory chain_relations(const RelationsFile& file, std::vector<bool>& in_tree) {
  std::multimap<double, std::size_t> by_stamp;
  for (std::size_t i = 0; i < file.relations.size(); ++i) {
    by_stamp.emplace(file.relations[i].timestamp1_s, i);
    by_stamp.emplace(file.relations[i].timestamp2_s, i);
  }
  in_tree.assign(file.relations.size(), false);
  std::map<double, Pose2> poses{{file.relations[0].timestamp1_s, Pose2()}};
  std::queue<double> open;
  open.push(file.relations[0].timestamp1_s);
  while (!open.empty()) {
    const double stamp = open.front();
    open.pop();
    const auto [first, last] = by_stamp.equal_range(stamp);
    for (auto it = first; it != last; ++it) {
      const Relation& relation = file.relations[it->second];
      const bool forward = relation.timestamp1_s == stamp;
      const double other = forward ? relation.timestamp2_s : relation.timestamp1_s;
      if (poses.count(other) > 0) continue;
      poses[other] = poses.at(stamp) * (forward ? relation.motion : relation.motion.inverse());
      in_tree[it->second] = true;
      open.push(other);
    }
  }
  Trajectory trajectory;
  for (const auto& [stamp, pose] : poses) trajectory.push_back({stamp, pose});
  return trajectory;
}

TEST(BenchmarkRelations, RawOdometryOfMitCsailHasALargeError) {
  LASERSLAM_REQUIRE_DATASET(log, "csail/mit-csail.clf.gz");
  LASERSLAM_REQUIRE_DATASET(relations_path, "csail/mit-csail.relations");
  const RelationsFile relations = read_relations(relations_path);
  ASSERT_EQ(relations.relations.size(), 1172U);
  const TrajectoryFile odometry = read_trajectory_file(log);
  ASSERT_EQ(odometry.poses.size(), 1988U);
  // SOURCES.md: every relation timestamp matches a FLASER ipc_timestamp to 5e-6 s.
  const auto report = evaluate_relations(PoseIndex(odometry.poses), relations, {}, odometry.path);
  EXPECT_EQ(report.errors.size(), 1172U);
  // Raw odometry drifts: metres of error on the long relations, against GMapping's published
  // 0.049 m. Measured 1.68 m and 5.07 deg; the bounds keep a margin either way.
  EXPECT_GT(report.translation_m.mean, 1.0);
  EXPECT_LT(report.translation_m.mean, 3.0);
  EXPECT_GT(report.rotation_deg.mean, 3.0);
  RecordProperty("odometry_translation_error_mean_m", std::to_string(report.translation_m.mean));
  RecordProperty("odometry_rotation_error_mean_deg", std::to_string(report.rotation_deg.mean));
}

TEST(BenchmarkRelations, TrajectorySatisfyingTheRelationsScoresZeroOnThem) {
  LASERSLAM_REQUIRE_DATASET(relations_path, "csail/mit-csail.relations");
  const RelationsFile relations = read_relations(relations_path);
  std::vector<bool> in_tree;
  const Trajectory chained = chain_relations(relations, in_tree);
  // The relations form one connected graph over 1045 poses: 1044 tree relations, 128 others.
  ASSERT_EQ(chained.size(), 1045U);
  ASSERT_EQ(std::count(in_tree.begin(), in_tree.end(), true), 1044);

  // Written as TUM and read back, as a user's file would be (stamps and poses to 1e-6).
  testing::TemporaryDirectory dir;
  write_tum(dir / "chained.tum", chained);
  EvalJobInputs inputs{dir / "chained.tum", relations_path, {}};
  const EvalJobResult result = run_eval_job(inputs, {});
  ASSERT_TRUE(result.relations);
  const auto& errors = result.relations->errors;
  ASSERT_EQ(errors.size(), relations.relations.size());
  double tree_max_m = 0.0;
  double tree_max_rad = 0.0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!in_tree[i]) continue;
    tree_max_m = std::max(tree_max_m, errors[i].translation_m);
    tree_max_rad = std::max(tree_max_rad, errors[i].rotation_rad);
  }
  EXPECT_LT(tree_max_m, 1e-5);
  EXPECT_LT(tree_max_rad, 1e-6);
  // The 128 loop relations measure how far the reference relations disagree among themselves.
  RecordProperty("chained_translation_error_mean_m",
                 std::to_string(result.relations->translation_m.mean));
}

}  // namespace
}  // namespace laserslam
