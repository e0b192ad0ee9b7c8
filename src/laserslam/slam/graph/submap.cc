#include "laserslam/slam/graph/submap.h"

#include "laserslam/common/validate.h"

namespace laserslam {

Submap::Submap(std::size_t id, const Pose2& local_pose, const GridOptions& grid,
               const DistanceFieldOptions& field)
    : id_(id), local_pose_(local_pose), map_(grid, field) {}

Submap::Submap(std::size_t id, const Pose2& local_pose, MatchableMap initial)
    : id_(id), local_pose_(local_pose), map_(std::move(initial)) {}

void Submap::insert(std::size_t node, const LaserScan& scan, const Pose2& local_base_pose,
                    const RangeDataOptions& range, const ScanInserter& inserter) {
  map_.insert(scan, local_base_pose, range, inserter);
  nodes_.push_back(node);
}

void ActiveSubmapsOptions::validate() const {
  require_in_range<std::size_t>(nodes_per_submap, 2, 100000, "nodes_per_submap");
}

ActiveSubmaps::ActiveSubmaps(const ActiveSubmapsOptions& options, const GridOptions& grid,
                             const DistanceFieldOptions& field, const RangeDataOptions& range,
                             const InverseSensorModelOptions& sensor_model)
    : options_(options), grid_(grid), field_(field), range_(range), inserter_(sensor_model) {
  options_.validate();
}

SubmapInsertion ActiveSubmaps::insert(std::size_t node, const LaserScan& scan,
                                      const Pose2& local_base_pose) {
  // A new submap when there is none yet, or when the newest is half full.
  if (active_.empty() || active_.back()->nodes().size() >= options_.nodes_per_submap / 2) {
    if (prior_) {
      active_.push_back(std::make_shared<Submap>(next_id_++, local_base_pose, std::move(*prior_)));
      prior_.reset();
    } else {
      active_.push_back(std::make_shared<Submap>(next_id_++, local_base_pose, grid_, field_));
    }
  }
  SubmapInsertion insertion;
  for (const auto& submap : active_) {
    submap->insert(node, scan, local_base_pose, range_, inserter_);
    insertion.inserted_into.push_back(submap);
  }
  if (active_.front()->nodes().size() >= options_.nodes_per_submap) {
    active_.front()->finish();
    insertion.finished = active_.front();
    active_.erase(active_.begin());
  }
  return insertion;
}

void ActiveSubmaps::seed(const OccupancyGrid& prior) {
  if (next_id_ == 0) prior_.emplace(prior, DistanceField::from_grid(prior, field_));
}

}  // namespace laserslam
