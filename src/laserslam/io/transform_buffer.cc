#include "laserslam/io/transform_buffer.h"

namespace laserslam {
namespace {

constexpr int kMaxDepth = 64;  // guards against cycles in a corrupt tf tree

}  // namespace

void TransformBuffer::set(const std::string& parent, const std::string& child,
                          const Eigen::Isometry3d& parent_from_child) {
  if (parent == child) return;
  links_[child] = {parent, parent_from_child};
}

std::map<std::string, Eigen::Isometry3d> TransformBuffer::ancestors(
    const std::string& frame) const {
  // ancestor_from_frame for the frame and each ancestor.
  std::map<std::string, Eigen::Isometry3d> chain{{frame, Eigen::Isometry3d::Identity()}};
  Eigen::Isometry3d ancestor_from_frame = Eigen::Isometry3d::Identity();
  std::string current = frame;
  for (int depth = 0; depth < kMaxDepth; ++depth) {
    const auto it = links_.find(current);
    if (it == links_.end()) break;
    ancestor_from_frame = it->second.parent_from_child * ancestor_from_frame;
    current = it->second.parent;
    if (!chain.emplace(current, ancestor_from_frame).second) break;  // cycle
  }
  return chain;
}

std::optional<Eigen::Isometry3d> TransformBuffer::lookup(const std::string& target,
                                                         const std::string& source) const {
  if (target == source) return Eigen::Isometry3d::Identity();
  const auto source_chain = ancestors(source);
  // Walk up from the target until a frame is also an ancestor of the source.
  Eigen::Isometry3d ancestor_from_target = Eigen::Isometry3d::Identity();
  std::string current = target;
  for (int depth = 0; depth <= kMaxDepth; ++depth) {
    const auto common = source_chain.find(current);
    if (common != source_chain.end()) return ancestor_from_target.inverse() * common->second;
    const auto it = links_.find(current);
    if (it == links_.end()) return std::nullopt;
    ancestor_from_target = it->second.parent_from_child * ancestor_from_target;
    current = it->second.parent;
  }
  return std::nullopt;
}

}  // namespace laserslam
