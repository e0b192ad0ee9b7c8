#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "laserslam/geometry/pose2.h"
#include "laserslam/matching/matchable_map.h"

namespace laserslam {

// A local map of consecutive nodes (Hess et al. 2016, Sec. IV: "submaps"): an occupancy grid
// and its distance field in the front end's local frame, built from the scans of a short stretch
// of the path, so that it is consistent within itself. It is rigid: the back end moves it as a
// whole (its global pose), and loop closures match new scans against it once it is finished.
class Submap {
 public:
  Submap(std::size_t id, const Pose2& local_pose, const GridOptions& grid,
         const DistanceFieldOptions& field);
  // A submap that starts from a map already made (an earlier run's, when resuming).
  Submap(std::size_t id, const Pose2& local_pose, MatchableMap initial);

  std::size_t id() const { return id_; }
  // The submap's origin in the local frame: the local pose of its first node.
  const Pose2& local_pose() const { return local_pose_; }
  const MatchableMap& map() const { return map_; }
  const OccupancyGrid& grid() const { return map_.grid; }
  const DistanceField& field() const { return map_.field; }
  // The nodes inserted, in order (their indices in the back end).
  const std::vector<std::size_t>& nodes() const { return nodes_; }
  bool finished() const { return finished_; }

  void insert(std::size_t node, const LaserScan& scan, const Pose2& local_base_pose,
              const RangeDataOptions& range, const ScanInserter& inserter);
  void finish() { finished_ = true; }

 private:
  std::size_t id_ = 0;
  Pose2 local_pose_;
  MatchableMap map_;
  std::vector<std::size_t> nodes_;
  bool finished_ = false;
};

struct ActiveSubmapsOptions {
  // Scans a submap takes before it is finished. Two submaps are active at a time, the newer
  // started when the older is half full, so every scan goes into two and the front end always
  // matches against one that holds at least half a submap (Cartographer: num_range_data 90 scans,
  // there before a motion filter; here nodes, which are sparser).
  std::size_t nodes_per_submap = 30;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("nodes_per_submap", nodes_per_submap);
  }
  void validate() const;
};

// The submaps a node is inserted into, and the one finished by that insertion, if any.
struct SubmapInsertion {
  std::vector<std::shared_ptr<const Submap>> inserted_into;
  std::shared_ptr<const Submap> finished;
};

// The two active submaps of the front end.
class ActiveSubmaps {
 public:
  ActiveSubmaps(const ActiveSubmapsOptions& options, const GridOptions& grid,
                const DistanceFieldOptions& field, const RangeDataOptions& range,
                const InverseSensorModelOptions& sensor_model);

  // The submap the next scan is matched against (the older active one); null before the first
  // insertion.
  const Submap* matching_submap() const {
    return active_.empty() ? nullptr : active_.front().get();
  }
  SubmapInsertion insert(std::size_t node, const LaserScan& scan, const Pose2& local_base_pose);
  // The first submap starts from `prior` (in the local frame) instead of an empty map, so that
  // a resumed run matches its first scans against the earlier run's map and keeps it.
  void seed(const OccupancyGrid& prior);
  std::size_t submaps_started() const { return next_id_; }

 private:
  ActiveSubmapsOptions options_;
  GridOptions grid_;
  DistanceFieldOptions field_;
  RangeDataOptions range_;
  ScanInserter inserter_;
  std::vector<std::shared_ptr<Submap>> active_;  // oldest first, at most two
  std::optional<MatchableMap> prior_;
  std::size_t next_id_ = 0;
};

}  // namespace laserslam
