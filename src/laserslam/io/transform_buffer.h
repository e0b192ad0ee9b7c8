#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

namespace laserslam {

// The latest transform of each frame relative to its parent, as a bag's tf and tf_static topics
// give them (a tree: every child has one parent). Enough for the laser's mounting on the base;
// time-varying transforms (odom -> base) are handled by the caller, who interpolates them.
class TransformBuffer {
 public:
  // `parent_from_child` maps child coordinates to parent coordinates.
  void set(const std::string& parent, const std::string& child,
           const Eigen::Isometry3d& parent_from_child);

  // The transform mapping `source` coordinates to `target` coordinates, through their common
  // ancestor; nullopt when the two frames are not connected. A frame is connected to itself.
  std::optional<Eigen::Isometry3d> lookup(const std::string& target,
                                          const std::string& source) const;

  bool empty() const { return links_.empty(); }

 private:
  struct Link {
    std::string parent;
    Eigen::Isometry3d parent_from_child;
  };
  // root_from_frame for each ancestor of `frame` (the frame itself first, identity).
  std::map<std::string, Eigen::Isometry3d> ancestors(const std::string& frame) const;

  std::map<std::string, Link> links_;  // by child frame
};

}  // namespace laserslam
