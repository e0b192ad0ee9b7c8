#include "laserslam/pipelines/outputs/live_frames.h"

#include <cmath>

namespace laserslam {
namespace {

// x, y and weight of each particle (RBPF and FastSLAM particles both have pose and log_weight).
template <typename Particles>
std::vector<Eigen::Vector3d> particle_points(const Particles& particles) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(particles.size());
  for (const auto& particle : particles) {
    points.emplace_back(particle.pose.x(), particle.pose.y(), std::exp(particle.log_weight));
  }
  return points;
}

}  // namespace

void RbpfLivePublisher::publish(LiveFeed& feed, const Rbpf& filter, double timestamp_s,
                                const MapExportOptions& map_export) {
  const Particle& best = filter.best();
  const std::optional<Pose2> odometry = filter.last_odometry();
  if (filter.statistics().updates != updates_ || !odometry_at_update_) {
    updates_ = filter.statistics().updates;
    odometry_at_update_ = odometry;
  }
  const Pose2 pose = odometry && odometry_at_update_
                         ? best.pose * Pose2::between(*odometry_at_update_, *odometry)
                         : best.pose;
  feed.record_pose({timestamp_s, pose});
  if (!feed.due()) return;
  LiveFrame frame;
  frame.timestamp_s = timestamp_s;
  frame.pose = pose;
  frame.particles = particle_points(filter.particles());
  frame.map = std::make_shared<const OccupancyGrid>(best.grid);
  frame.map_export = map_export;
  feed.offer(std::move(frame));
}

void publish_fastslam(LiveFeed& feed, const FastSlam& filter, const Pose2& estimate,
                      double timestamp_s, const std::vector<Eigen::Vector2d>& plan,
                      const OccupancyGrid& map) {
  feed.record_pose({timestamp_s, estimate});
  if (!feed.due()) return;
  LiveFrame frame;
  frame.timestamp_s = timestamp_s;
  frame.pose = estimate;
  frame.particles = particle_points(filter.particles());
  for (const LandmarkEstimate& landmark : filter.best_landmarks()) {
    frame.landmarks.push_back(landmark.mean);
  }
  frame.path = plan;
  frame.map = std::make_shared<const OccupancyGrid>(map);
  feed.offer(std::move(frame));
}

LiveFrame final_frame(const Trajectory& trajectory, const OccupancyGrid& map,
                      const MapExportOptions& map_export) {
  LiveFrame frame;
  if (!trajectory.empty()) {
    frame.timestamp_s = trajectory.back().timestamp_s;
    frame.pose = trajectory.back().pose;
  }
  frame.map = std::make_shared<const OccupancyGrid>(map);
  frame.map_export = map_export;
  return frame;
}

}  // namespace laserslam
