#include "laserslam/slam/particle.h"

namespace laserslam {

TrajectoryNode::~TrajectoryNode() {
  std::shared_ptr<TrajectoryNode> next = std::move(parent);
  while (next && next.use_count() == 1) next = std::move(next->parent);
}

}  // namespace laserslam
