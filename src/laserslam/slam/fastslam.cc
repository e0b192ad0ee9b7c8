#include "laserslam/slam/fastslam.h"

#include <tbb/parallel_for.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "laserslam/common/validate.h"
#include "laserslam/geometry/angle.h"
#include "laserslam/slam/fastslam2_proposal.h"
#include "laserslam/slam/fastslam_association.h"
#include "laserslam/slam/resampling.h"

namespace laserslam {

void FastSlamOptions::validate() const {
  require_in_range(particles, 1, 100000, "particles");
  validate_nested(motion, "motion");
  require_positive(location_gate_m, "location_gate_m");
  require_in_range(mahalanobis_gate, 0.5, 20.0, "mahalanobis_gate");
  require_in_range(resample_threshold, 0.0, 1.0, "resample_threshold");
  require_non_negative(min_hits_to_keep, "min_hits_to_keep");
  require_non_negative(misses_to_remove, "misses_to_remove");
  require_non_negative(merge_distance_m, "merge_distance_m");
  require_non_negative(visibility_margin_m, "visibility_margin_m");
  require_non_negative(occlusion_margin_m, "occlusion_margin_m");
  require_positive(max_observation_range_m, "max_observation_range_m");
  require_in_range(observation_noise_floor_m, 0.0, 10.0, "observation_noise_floor_m");
  require_non_negative(update_min_travel_m, "update_min_travel_m");
  require_non_negative(update_min_rotation_deg, "update_min_rotation_deg");
}

namespace {

// Stream numbers: particle i at step k, and the resampling draw of step k.
std::uint64_t particle_stream(std::size_t step, std::size_t particle) {
  return (static_cast<std::uint64_t>(step) << 20U) + particle;
}
std::uint64_t resampling_stream(std::size_t step) {
  return (static_cast<std::uint64_t>(step) << 20U) + ((1U << 20U) - 1U);
}

}  // namespace

FastSlam::FastSlam(const FastSlamOptions& options, const Pose2& initial_pose, double start_time_s)
    : options_(options), motion_((options_.validate(), options_.motion)) {
  particles_.resize(static_cast<std::size_t>(options_.particles));
  const auto start = std::make_shared<const FastSlamParticle::PathNode>(
      FastSlamParticle::PathNode{{start_time_s, initial_pose}, nullptr});
  for (auto& particle : particles_) {
    particle.pose = initial_pose;
    particle.path = start;
  }
}

Pose2 FastSlam::move_particle(const FastSlamParticle& particle, const Pose2& delta,
                              Rng& rng) const {
  return options_.fastslam2 ? motion_.predict(particle.pose, delta)
                            : motion_.sample(particle.pose, delta, rng);
}

Eigen::Matrix3d FastSlam::pose_spread(const std::vector<Pose2>& poses) const {
  if (!options_.gate_with_particle_spread) return Eigen::Matrix3d::Zero();
  double max_log = -HUGE_VAL;
  for (const auto& particle : particles_) max_log = std::max(max_log, particle.log_weight);
  double total = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const Pose2& reference = poses.front();  // headings are averaged relative to one particle's
  std::vector<Eigen::Vector3d> relative(poses.size());
  std::vector<double> weights(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    weights[i] = std::exp(particles_[i].log_weight - max_log);
    relative[i] = {poses[i].x(), poses[i].y(),
                   normalize_angle(poses[i].theta() - reference.theta())};
    mean += weights[i] * relative[i];
    total += weights[i];
  }
  mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    covariance += weights[i] / total * (relative[i] - mean) * (relative[i] - mean).transpose();
  }
  return covariance;
}

std::vector<std::optional<std::size_t>> FastSlam::weigh_at_sample(FastSlamParticle& particle,
                                                                  const Pose2& moved,
                                                                  const UpdateInput& input) const {
  const AssociationSettings settings{options_.association, options_.location_gate_m,
                                     options_.mahalanobis_gate};
  particle.pose = moved;
  const auto matches = associate_observations(particle.pose, input.spread, input.observations,
                                              particle.landmarks, settings);
  for (std::size_t i = 0; i < input.observations.size(); ++i) {
    if (!matches[i]) continue;
    const Landmark& observation = input.observations[i];
    const LandmarkEstimate& landmark = particle.landmarks[*matches[i]];
    const Eigen::Matrix2d h = observation_landmark_jacobian(particle.pose);
    const Eigen::Matrix2d s = h * landmark.covariance * h.transpose() + observation.covariance;
    particle.log_weight += gaussian_log_likelihood(
        observation.position_m - predict_observation(particle.pose, landmark.mean), s);
  }
  return matches;
}

// FastSLAM 2.0: associate at the predicted pose, refine the motion prior N(x̂, Σ) by each
// matched observation (an EKF update of the pose), sample from the result, and weigh by how
// well the prediction explained the observations.
std::vector<std::optional<std::size_t>> FastSlam::sample_from_proposal(
    FastSlamParticle& particle, const Pose2& predicted, Rng& rng, const UpdateInput& input) const {
  const AssociationSettings settings{options_.association, options_.location_gate_m,
                                     options_.mahalanobis_gate};
  // Without lateral noise the motion covariance has rank 2; the floor (1 mm, 0.06°) only
  // keeps its inverse finite.
  Eigen::Matrix3d prior = motion_.covariance(particle.pose, input.odometry_delta);
  prior += Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
  const auto matches = associate_observations(predicted, prior + input.spread, input.observations,
                                              particle.landmarks, settings);
  std::vector<MatchedObservation> matched;
  for (std::size_t i = 0; i < input.observations.size(); ++i) {
    if (matches[i]) matched.push_back({&input.observations[i], &particle.landmarks[*matches[i]]});
  }
  if (matched.empty()) {
    particle.pose = motion_.sample(particle.pose, input.odometry_delta, rng);
    return matches;
  }
  const LandmarkPoseProposal proposal = landmark_pose_proposal(predicted, prior, matched);
  particle.log_weight += proposal.log_weight;
  const Eigen::LLT<Eigen::Matrix3d> cholesky(proposal.covariance +
                                             Eigen::Matrix3d::Identity() * 1e-12);
  const Eigen::Vector3d noise(standard_normal(rng), standard_normal(rng), standard_normal(rng));
  const Eigen::Vector3d sample = proposal.mean + Eigen::Matrix3d(cholesky.matrixL()) * noise;
  particle.pose = Pose2(sample.x(), sample.y(), normalize_angle(sample.z()));
  return matches;
}

FastSlam::ParticleUpdate FastSlam::update_particle(FastSlamParticle& particle, const Pose2& moved,
                                                   Rng& rng, const UpdateInput& input) const {
  const auto matches = options_.fastslam2 ? sample_from_proposal(particle, moved, rng, input)
                                          : weigh_at_sample(particle, moved, input);
  ParticleUpdate result;
  // Landmark updates at the particle's (sampled) pose, new landmarks, and misses.
  std::vector<bool> observed(particle.landmarks.size(), false);
  std::vector<std::size_t> touched;
  for (std::size_t i = 0; i < input.observations.size(); ++i) {
    const Landmark& observation = input.observations[i];
    touched.push_back(matches[i] ? *matches[i] : particle.landmarks.size());
    if (matches[i]) {
      LandmarkEstimate landmark =
          update_landmark(particle.landmarks[*matches[i]], particle.pose, observation);
      ++landmark.hits;
      observed[*matches[i]] = true;
      particle.landmarks.set(*matches[i], landmark);
      ++result.associated;
    } else {
      particle.log_weight += new_landmark_log_likelihood(observation, options_.mahalanobis_gate);
      particle.landmarks.push_back(initialize_landmark(particle.pose, observation));
      ++particle.alive_landmarks;
      ++result.created;
    }
  }
  result.removed = remove_missed(particle, observed, input.view);
  result.merged = merge_duplicates(particle, touched);
  particle.path = std::make_shared<const FastSlamParticle::PathNode>(
      FastSlamParticle::PathNode{{input.timestamp_s, particle.pose}, particle.path});
  return result;
}

std::size_t FastSlam::remove_missed(FastSlamParticle& particle, const std::vector<bool>& observed,
                                    const SensorView& view) const {
  if (options_.misses_to_remove <= 0) return 0;
  std::vector<std::size_t> missed;
  particle.landmarks.for_each([&](std::size_t j, const LandmarkEstimate& landmark) {
    if (j >= observed.size() || observed[j] || !landmark.alive) return;
    if (landmark.hits >= options_.min_hits_to_keep) return;
    if (view.sees(particle.pose, landmark.mean, options_.visibility_margin_m,
                  options_.occlusion_margin_m, options_.max_observation_range_m)) {
      missed.push_back(j);
    }
  });
  std::size_t removed = 0;
  for (const std::size_t j : missed) {
    LandmarkEstimate landmark = particle.landmarks[j];
    ++landmark.misses;
    if (landmark.misses >= options_.misses_to_remove) {
      landmark.alive = false;
      --particle.alive_landmarks;
      ++removed;
    }
    particle.landmarks.set(j, landmark);
  }
  return removed;
}

std::size_t FastSlam::merge_duplicates(FastSlamParticle& particle,
                                       const std::vector<std::size_t>& touched) const {
  if (!(options_.merge_distance_m > 0.0)) return 0;
  std::size_t merged = 0;
  for (const std::size_t j : touched) {
    if (!particle.landmarks[j].alive) continue;
    const LandmarkEstimate& landmark = particle.landmarks[j];
    std::optional<std::size_t> twin;
    particle.landmarks.for_each([&](std::size_t k, const LandmarkEstimate& other) {
      if (twin || k == j || !other.alive || other.kind != landmark.kind) return;
      if ((other.mean - landmark.mean).norm() < options_.merge_distance_m) twin = k;
    });
    if (!twin) continue;
    // Keep the better established of the two, with both counts.
    LandmarkEstimate keep = particle.landmarks[j];
    LandmarkEstimate drop = particle.landmarks[*twin];
    std::size_t keep_index = j;
    std::size_t drop_index = *twin;
    if (drop.hits > keep.hits) {
      std::swap(keep, drop);
      std::swap(keep_index, drop_index);
    }
    keep.hits += drop.hits;
    drop.alive = false;
    particle.landmarks.set(keep_index, keep);
    particle.landmarks.set(drop_index, drop);
    --particle.alive_landmarks;
    ++merged;
  }
  return merged;
}

bool FastSlam::accumulate(const Pose2& odometry_step) {
  pending_ = pending_ * odometry_step;
  pending_travel_m_ += odometry_step.translation().norm();
  pending_rotation_rad_ += std::abs(odometry_step.theta());
  return pending_travel_m_ >= options_.update_min_travel_m ||
         pending_rotation_rad_ >= deg_to_rad(options_.update_min_rotation_deg);
}

Pose2 FastSlam::take_pending() {
  const Pose2 odometry_delta = pending_;
  pending_ = Pose2();
  pending_travel_m_ = 0.0;
  pending_rotation_rad_ = 0.0;
  return odometry_delta;
}

std::vector<Landmark> FastSlam::usable(const std::vector<Landmark>& observations) const {
  std::vector<Landmark> used;
  for (const Landmark& observation : observations) {
    if (observation.position_m.norm() > options_.max_observation_range_m) continue;
    used.push_back(observation);
    used.back().covariance += Eigen::Matrix2d::Identity() * options_.observation_noise_floor_m *
                              options_.observation_noise_floor_m;
  }
  return used;
}

std::vector<FastSlam::ParticleUpdate> FastSlam::update_particles(double timestamp_s,
                                                                 const Pose2& odometry_delta,
                                                                 const std::vector<Landmark>& used,
                                                                 const SensorView& view) {
  const std::size_t n = particles_.size();
  std::vector<Rng> rngs;
  rngs.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    rngs.push_back(make_rng(options_.seed, particle_stream(steps_, i)));
  std::vector<Pose2> moved(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    moved[i] = move_particle(particles_[i], odometry_delta, rngs[i]);
  });
  const UpdateInput input{timestamp_s, odometry_delta, used, view, pose_spread(moved)};
  std::vector<ParticleUpdate> updates(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    updates[i] = update_particle(particles_[i], moved[i], rngs[i], input);
  });
  return updates;
}

FastSlam::Weights FastSlam::weights() const {
  double max_log = -HUGE_VAL;
  for (const auto& particle : particles_) max_log = std::max(max_log, particle.log_weight);
  Weights out;
  out.normalized.reserve(particles_.size());
  double sum = 0.0;
  double sum_squares = 0.0;
  for (const auto& particle : particles_) {
    const double w = std::exp(particle.log_weight - max_log);
    out.normalized.push_back(w);
    sum += w;
    sum_squares += w * w;
  }
  for (double& w : out.normalized) w /= sum;
  // From the weights relative to the heaviest (exactly 1 each when all are equal), so that equal
  // weights give exactly N and never fall below a threshold of N.
  out.effective_sample_size = sum * sum / sum_squares;
  return out;
}

FastSlamStepStats FastSlam::step(double timestamp_s, const Pose2& odometry_step,
                                 const std::vector<Landmark>& observations,
                                 const SensorView& view) {
  if (!accumulate(odometry_step)) {
    // Not far enough yet: every particle's path just follows the odometry.
    for (auto& particle : particles_) {
      particle.path = std::make_shared<const FastSlamParticle::PathNode>(
          FastSlamParticle::PathNode{{timestamp_s, particle.pose * pending_}, particle.path});
    }
    ++steps_;
    FastSlamStepStats stats;
    stats.effective_sample_size = static_cast<double>(particles_.size());
    return stats;
  }
  const Pose2 odometry_delta = take_pending();
  ++updates_;
  const std::vector<Landmark> used = usable(observations);
  const std::vector<ParticleUpdate> updates =
      update_particles(timestamp_s, odometry_delta, used, view);
  // The best particle (the first of the heaviest) and the effective sample size.
  double max_log = -HUGE_VAL;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_[i].log_weight > max_log) {
      max_log = particles_[i].log_weight;
      best_ = i;
    }
  }
  const Weights weights = this->weights();
  FastSlamStepStats stats;
  stats.updated = true;
  stats.observations = used.size();
  stats.effective_sample_size = weights.effective_sample_size;
  stats.associated = updates[best_].associated;
  stats.new_landmarks = updates[best_].created;
  stats.removed_landmarks = updates[best_].removed;
  stats.merged_landmarks = updates[best_].merged;
  if (stats.effective_sample_size <
      options_.resample_threshold * static_cast<double>(particles_.size())) {
    resample(weights.normalized);
    stats.resampled = true;
  }
  ++steps_;
  return stats;
}

// Low-variance resampling (slam/resampling.h); the copies share the landmark tree and the path.
void FastSlam::resample(const std::vector<double>& weights) {
  Rng rng = make_rng(options_.seed, resampling_stream(steps_));
  const std::vector<std::size_t> sources = low_variance_resample(weights, rng);
  std::vector<FastSlamParticle> next;
  next.reserve(sources.size());
  std::size_t new_best = 0;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    next.push_back(particles_[sources[k]]);
    next.back().log_weight = 0.0;
    if (sources[k] == best_) new_best = k;
  }
  particles_ = std::move(next);
  best_ = new_best;
  ++resamplings_;
}

Trajectory FastSlam::best_trajectory() const {
  Trajectory trajectory;
  for (const auto* node = best_particle().path.get(); node != nullptr;
       node = node->previous.get()) {
    trajectory.push_back(node->pose);
  }
  std::reverse(trajectory.begin(), trajectory.end());
  return trajectory;
}

std::vector<LandmarkEstimate> FastSlam::best_landmarks() const {
  std::vector<LandmarkEstimate> landmarks;
  best_particle().landmarks.for_each([&](std::size_t, const LandmarkEstimate& landmark) {
    if (landmark.alive) landmarks.push_back(landmark);
  });
  return landmarks;
}

}  // namespace laserslam
