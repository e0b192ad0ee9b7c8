#include "laserslam/slam/rbpf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "laserslam/common/error.h"
#include "support/synthetic_world.h"

namespace laserslam {
namespace {

using testing::DriveOptions;
using testing::SyntheticLog;

// The office loop (about 56 m, a scan every 20 cm) with biased, noisy odometry.
const SyntheticLog& loop_log() {
  static const SyntheticLog log = [] {
    DriveOptions drive;
    drive.step_m = 0.2;
    drive.rotation_step_rad = 0.1;
    return testing::office_loop_log(drive);
  }();
  return log;
}

RbpfOptions small_filter(std::size_t particles) {
  RbpfOptions options;
  options.particles = particles;
  options.seed = 42;
  // The loop is small (24 m, a scan every 0.2 m): update twice as often as GMapping's 1 m /
  // 0.5 rad defaults, which suit building-sized logs (with them this loop ends 0.10 m off).
  options.update.linear_update_m = 0.5;
  options.update.angular_update_rad = 0.25;
  return options;
}

// Runs the filter on the first `scans` scans (all when 0); `odometry` false: no odometry given.
std::unique_ptr<Rbpf> run(const RbpfOptions& options, std::size_t scans = 0, bool odometry = true) {
  auto filter = std::make_unique<Rbpf>(options);
  const auto& log = loop_log().scans;
  const std::size_t n = scans == 0 ? log.size() : std::min(scans, log.size());
  for (std::size_t i = 0; i < n; ++i) {
    filter->add_scan(log[i], odometry ? log[i].odometry_pose : std::nullopt);
  }
  return filter;
}

Trajectory first(const Trajectory& trajectory, std::size_t n) {
  return {trajectory.begin(), trajectory.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(Rbpf, ClosesTheLoopFarBetterThanOdometry) {
  const auto filter = run(small_filter(8));
  const Trajectory trajectory = filter->trajectory();
  ASSERT_EQ(trajectory.size(), loop_log().truth.size());
  const double slam_error = testing::aligned_rms_error_m(trajectory, loop_log().truth);
  const double odometry_error = testing::aligned_rms_error_m(loop_log().odometry, loop_log().truth);
  EXPECT_LT(slam_error, odometry_error / 5.0) << "odometry " << odometry_error;
  EXPECT_LT(slam_error, 0.1) << "within two cells";
  // Back at the start the pose agrees with where the loop began (relative to the first pose).
  const Pose2 truth_end = loop_log().truth.front().pose.inverse() * loop_log().truth.back().pose;
  const Pose2 slam_end = trajectory.front().pose.inverse() * trajectory.back().pose;
  EXPECT_LT((truth_end.translation() - slam_end.translation()).norm(), 0.1);
}

TEST(Rbpf, SameSeedSameResultWhateverTheThreadCount) {
  RbpfOptions options = small_filter(4);
  options.resample_threshold = 0.9;  // resample often, so that resampling is covered
  options.threads = 1;
  const auto one = run(options, 80);
  options.threads = 2;
  const auto two = run(options, 80);
  const auto again = run(options, 80);
  ASSERT_GT(one->statistics().resamplings, 0U);
  for (const Rbpf* other : {two.get(), again.get()}) {
    const Trajectory a = one->trajectory();
    const Trajectory b = other->trajectory();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].pose.x(), b[i].pose.x()) << "scan " << i;
      EXPECT_EQ(a[i].pose.y(), b[i].pose.y()) << "scan " << i;
      EXPECT_EQ(a[i].pose.theta(), b[i].pose.theta()) << "scan " << i;
    }
    ASSERT_EQ(one->statistics().neff.size(), other->statistics().neff.size());
    for (std::size_t i = 0; i < one->statistics().neff.size(); ++i) {
      EXPECT_EQ(one->statistics().neff[i].neff, other->statistics().neff[i].neff);
    }
  }
  options.seed = 43;
  const auto different = run(options, 80);
  EXPECT_NE(one->particles()[0].pose.x(), different->particles()[0].pose.x())
      << "the seed matters (else the comparison above proves nothing)";
}

TEST(Rbpf, ResamplesOnlyWhenNeffFallsBelowTheThreshold) {
  RbpfOptions options = small_filter(6);
  options.resample_threshold = 0.7;
  const auto filter = run(options, 100);
  const RbpfStatistics& statistics = filter->statistics();
  std::size_t resampled = 0;
  for (std::size_t i = 1; i < statistics.neff.size(); ++i) {  // 0: the first scan
    const NeffSample& sample = statistics.neff[i];
    EXPECT_GE(sample.neff, 1.0 - 1e-9);
    EXPECT_LE(sample.neff, 6.0 + 1e-9);
    EXPECT_EQ(sample.resampled, sample.neff < 0.7 * 6.0) << "update " << i;
    resampled += sample.resampled ? 1 : 0;
  }
  EXPECT_EQ(resampled, statistics.resamplings);
  EXPECT_GT(resampled, 0U);
  EXPECT_LT(resampled, statistics.updates - 1) << "selective: not at every update";
  // After the last update the weights are normalised (and uniform right after a resampling).
  double sum = 0.0;
  for (const Particle& particle : filter->particles()) sum += std::exp(particle.log_weight);
  EXPECT_NEAR(sum, 1.0, 1e-9);

  options.resample_threshold = 0.0;
  EXPECT_EQ(run(options, 100)->statistics().resamplings, 0U) << "threshold 0: never";
}

TEST(Rbpf, ParticlesShareTheirMaps) {
  // Memory the particles hold together (each tile counted once, however many share it)
  // against the memory of N separate maps.
  const auto together = [](const Rbpf& filter) {
    double bytes = 0.0;
    for (const Particle& particle : filter.particles()) {
      bytes += particle.grid.shared_tile_bytes() + particle.field.shared_tile_bytes();
    }
    return bytes;
  };
  // A short-range laser (the helmet's 4 m URG): each update writes only the tiles near the
  // robot, as on a building-sized log.
  RbpfOptions options = small_filter(1);
  options.range_data.max_usable_range_m = 4.0;
  const auto single = run(options, 120);
  const double one_map = together(*single);
  const std::size_t n = 8;
  options.particles = n;
  const auto filter = run(options, 120);
  ASSERT_GT(filter->statistics().resamplings, 0U);
  const double all = together(*filter);
  // Copy-on-write saves only what the particles still share: tiles written since their last
  // common ancestor are each particle's own (measured: about 0.7 N maps here, with the
  // particles diverging over 24 m between resamplings).
  EXPECT_LT(all, 0.8 * static_cast<double>(n) * one_map)
      << "one map " << one_map << " B, " << n << " particles " << all << " B";

  // Resampling copies particles; a copy shares every tile and owns none until it writes.
  const Particle& original = filter->particles().front();
  const Particle copy = original;
  EXPECT_EQ(copy.grid.unique_tile_bytes(), 0U);
  EXPECT_EQ(copy.field.unique_tile_bytes(), 0U);
  EXPECT_EQ(copy.grid.allocated_tile_count(), original.grid.allocated_tile_count());
}

TEST(Rbpf, MapsWithoutOdometry) {
  // Constant-velocity prediction plus scan matching (helmet, handheld): no odometry at all.
  RbpfOptions options = small_filter(4);
  options.motion_source = MotionSource::kNone;
  const std::size_t scans = 120;  // about 24 m, round the first corner
  const auto filter = run(options, scans, false);
  const Trajectory truth = first(loop_log().truth, scans);
  const double slam_error = testing::aligned_rms_error_m(filter->trajectory(), truth);
  const double odometry_error =
      testing::aligned_rms_error_m(first(loop_log().odometry, scans), truth);
  EXPECT_LT(slam_error, 0.1) << "within two cells";
  EXPECT_LT(slam_error, odometry_error) << "better than the odometry it never saw";
  EXPECT_GT(filter->statistics().tracked_scans, scans * 9 / 10);
}

TEST(Rbpf, RejectsNonsenseOptions) {
  RbpfOptions options;
  options.particles = 0;
  EXPECT_THROW(Rbpf{options}, ConfigError);
  options = {};
  options.resample_threshold = 1.5;
  EXPECT_THROW(Rbpf{options}, ConfigError);
}

}  // namespace
}  // namespace laserslam
