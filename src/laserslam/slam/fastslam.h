#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/landmarks/landmark.h"
#include "laserslam/sensors/laser_scan.h"
#include "laserslam/slam/fastslam_motion_model.h"
#include "laserslam/slam/landmark_ekf.h"
#include "laserslam/slam/persistent_array.h"
#include "laserslam/slam/sensor_view.h"

namespace laserslam {

enum class FastSlamAssociation {
  // The wheelchair paper's: an observation belongs to the nearest landmark (map frame, same kind)
  // within a fixed distance, else it starts a new landmark.
  kLocation,
  // The landmark under which the observation is most likely (innovation covariance included),
  // if its Mahalanobis distance is within the gate; else a new landmark.
  kMaximumLikelihood,
};

inline constexpr std::array<std::pair<FastSlamAssociation, std::string_view>, 2> enum_names(
    FastSlamAssociation) {
  return {{{FastSlamAssociation::kLocation, "location"},
           {FastSlamAssociation::kMaximumLikelihood, "maximum_likelihood"}}};
}

struct FastSlamOptions {
  int particles = 100;
  std::uint64_t seed = 1;
  FastSlamMotionOptions motion;
  FastSlamAssociation association = FastSlamAssociation::kLocation;
  double location_gate_m = 0.6;
  // Mahalanobis distance (not squared) of the ML gate; its likelihood is also the weight of an
  // observation that starts a new landmark (the new-landmark threshold p0).
  double mahalanobis_gate = 3.0;
  // In FastSLAM 1.0 a particle's pose error is part of no covariance, so a particle a few
  // centimetres or a fraction of a degree off fails a tight Mahalanobis gate on a well-known
  // landmark and duplicates it. With this on, the ML gate and choice also count the spread of the
  // particle cloud (its weighted pose covariance) as pose uncertainty; the weights do not.
  bool gate_with_particle_spread = true;
  // FastSLAM 2.0: sample each pose from the motion prior refined by the matched observations.
  bool fastslam2 = true;
  double resample_threshold = 0.5;  // resample when N_eff < this · N
  // A landmark is missed when it should have been seen (in the field of view, within range, not
  // behind what the laser hit) but was not. One seen fewer than min_hits_to_keep times and
  // missed misses_to_remove times is removed: clutter and one-off detections. Established
  // landmarks stay (a corner is only detected from where both its walls are visible, so misses
  // alone do not mean it is gone). 0 disables removal.
  int min_hits_to_keep = 3;
  int misses_to_remove = 4;
  // Two landmarks of one kind closer than this are one landmark mapped twice (an observation that
  // failed the gate after a pose error): the one seen less often is dropped. 0 disables merging.
  double merge_distance_m = 0.25;
  double visibility_margin_m = 1.0;  // "in view" ends this much short of the usable range
  double occlusion_margin_m = 0.5;   // occluded: a beam next to it ended this much nearer
  // Added to every observation's standard deviation (as isotropic variance): the extractor's
  // covariance describes range noise only, not the extraction's bias from viewpoint to viewpoint
  // nor the scan's motion. It also keeps the weights of a particle filter whose motion noise is
  // much larger than the sensor noise from collapsing onto one or two particles every step.
  double observation_noise_floor_m = 0.01;
  // Update only once the platform has moved this far or turned this much since the last
  // update (GMapping's linearUpdate/angularUpdate); scans in between only carry the odometry
  // forward. Every update draws motion noise and usually resamples, and each resampling
  // narrows the particles' common past: at 10 Hz and walking pace, updating on every scan lets
  // the map drift with the injected noise.
  double update_min_travel_m = 0.0;
  double update_min_rotation_deg = 0.0;
  // Observations further than this are not used (far corners and poles are the least accurate).
  double max_observation_range_m = 18.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("particles", particles);
    v("seed", seed);
    v("motion", motion);
    v("association", association);
    v("location_gate_m", location_gate_m);
    v("mahalanobis_gate", mahalanobis_gate);
    v("gate_with_particle_spread", gate_with_particle_spread);
    v("fastslam2", fastslam2);
    v("resample_threshold", resample_threshold);
    v("min_hits_to_keep", min_hits_to_keep);
    v("misses_to_remove", misses_to_remove);
    v("merge_distance_m", merge_distance_m);
    v("visibility_margin_m", visibility_margin_m);
    v("occlusion_margin_m", occlusion_margin_m);
    v("observation_noise_floor_m", observation_noise_floor_m);
    v("update_min_travel_m", update_min_travel_m);
    v("update_min_rotation_deg", update_min_rotation_deg);
    v("max_observation_range_m", max_observation_range_m);
  }
  void validate() const;
};

struct FastSlamParticle {
  struct PathNode {
    StampedPose2 pose;
    std::shared_ptr<const PathNode> previous;
  };
  Pose2 pose;
  double log_weight = 0.0;  // since the last resampling
  PersistentArray<LandmarkEstimate> landmarks;
  std::size_t alive_landmarks = 0;
  std::shared_ptr<const PathNode> path;  // shared with the particles it was copied from
};

struct FastSlamStepStats {
  std::size_t observations = 0;
  std::size_t associated = 0;  // in the best particle
  std::size_t new_landmarks = 0;
  std::size_t removed_landmarks = 0;
  std::size_t merged_landmarks = 0;
  double effective_sample_size = 0.0;
  bool resampled = false;
  bool updated = false;  // false: the scan only carried the odometry forward
};

// FastSLAM (Montemerlo et al. 2002; 2.0: 2003): a particle filter over the platform's path in
// which each particle carries one 2x2 EKF per landmark. Observations are landmark positions in
// the base frame with their covariance; the measurement z = R(θ)ᵀ (m − t) is linear in the
// landmark, so each landmark update is an exact Kalman update given the particle's pose.
// Particle i at step k draws its noise from stream (k, i) of the seed: the result does not
// depend on the thread count.
class FastSlam {
 public:
  explicit FastSlam(const FastSlamOptions& options, const Pose2& initial_pose = {},
                    double start_time_s = 0.0);

  // Moves every particle by the odometry change (in the frame of the previous reading) and
  // updates it with the observations (base frame) made at `timestamp_s`.
  FastSlamStepStats step(double timestamp_s, const Pose2& odometry_delta,
                         const std::vector<Landmark>& observations, const SensorView& view);

  const std::vector<FastSlamParticle>& particles() const { return particles_; }
  const FastSlamParticle& best_particle() const { return particles_[best_]; }
  // The best particle's pose, carried forward by the odometry since its last update.
  Pose2 best_pose() const { return best_particle().pose * pending_; }
  std::size_t updates() const { return updates_; }
  Trajectory best_trajectory() const;
  // The best particle's live landmarks.
  std::vector<LandmarkEstimate> best_landmarks() const;
  std::size_t steps() const { return steps_; }
  std::size_t resamplings() const { return resamplings_; }
  const FastSlamOptions& options() const { return options_; }

 private:
  struct ParticleUpdate {
    std::size_t associated = 0;
    std::size_t created = 0;
    std::size_t removed = 0;
    std::size_t merged = 0;
  };
  // Counts a miss for each tentative landmark the view should have seen but was not observed,
  // and removes those missed misses_to_remove times. Returns how many were removed.
  std::size_t remove_missed(FastSlamParticle& particle, const std::vector<bool>& observed,
                            const SensorView& view) const;
  std::size_t merge_duplicates(FastSlamParticle& particle,
                               const std::vector<std::size_t>& touched) const;
  // The pose a particle moves to before its update (1.0: a sample of the motion model; 2.0: the
  // motion model's mean, sampled later from the proposal).
  Pose2 move_particle(const FastSlamParticle& particle, const Pose2& odometry_delta,
                      Rng& rng) const;
  Eigen::Matrix3d pose_spread(const std::vector<Pose2>& poses) const;
  // What every particle's update at one step shares.
  struct UpdateInput {
    double timestamp_s;
    const Pose2& odometry_delta;
    const std::vector<Landmark>& observations;
    const SensorView& view;
    Eigen::Matrix3d spread;  // of the moved particles, widening the association gate
  };
  // FastSLAM 1.0: the particle at its motion sample, weighed by its matched observations.
  // Returns each observation's landmark (nullopt: a new one).
  std::vector<std::optional<std::size_t>> weigh_at_sample(FastSlamParticle& particle,
                                                          const Pose2& moved,
                                                          const UpdateInput& input) const;
  // FastSLAM 2.0: the particle sampled from the proposal its matched observations give.
  std::vector<std::optional<std::size_t>> sample_from_proposal(FastSlamParticle& particle,
                                                               const Pose2& predicted, Rng& rng,
                                                               const UpdateInput& input) const;
  ParticleUpdate update_particle(FastSlamParticle& particle, const Pose2& moved, Rng& rng,
                                 const UpdateInput& input) const;
  // Adds the odometry step to the pending change; true when it warrants an update.
  bool accumulate(const Pose2& odometry_step);
  Pose2 take_pending();  // the pending change, reset
  // The observations within range, their covariance widened by the noise floor.
  std::vector<Landmark> usable(const std::vector<Landmark>& observations) const;
  std::vector<ParticleUpdate> update_particles(double timestamp_s, const Pose2& odometry_delta,
                                               const std::vector<Landmark>& used,
                                               const SensorView& view);
  // The particles' weights, normalised, and their effective sample size.
  struct Weights {
    std::vector<double> normalized;
    double effective_sample_size = 0.0;
  };
  Weights weights() const;
  void resample(const std::vector<double>& weights);

  FastSlamOptions options_;
  FastSlamMotionModel motion_;
  std::vector<FastSlamParticle> particles_;
  std::size_t best_ = 0;
  std::size_t steps_ = 0;
  std::size_t resamplings_ = 0;
  std::size_t updates_ = 0;
  Pose2 pending_;  // odometry since the last update
  double pending_travel_m_ = 0.0;
  double pending_rotation_rad_ = 0.0;
};

}  // namespace laserslam
