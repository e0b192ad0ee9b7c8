#pragma once

#include <Eigen/Core>

#include "laserslam/common/random.h"
#include "laserslam/geometry/pose2.h"

namespace laserslam {

// Odometry noise as GMapping models it (motionmodel.cpp): standard deviations that grow
// linearly with the motion. Our names say what each term does; GMapping's names are beside
// them. GMapping's documentation and its code disagree on srt/str: we follow the code
// (str scales the translation noise by the rotation, srt the rotation noise by the distance).
struct MotionModelOptions {
  double translation_per_translation = 0.1;         // srr: m of sigma per m travelled
  double translation_per_rotation_m_per_rad = 0.1;  // str (code): m of sigma per rad turned
  double rotation_per_translation_rad_per_m = 0.2;  // srt (code): rad of sigma per m travelled
  double rotation_per_rotation = 0.2;               // stt: rad of sigma per rad turned
  double lateral_fraction = 0.3;  // sideways noise per m forward, as a fraction of srr (0.3)
  double min_translation_sigma_m = 0.002;  // floors, so that standing still is not certain
  double min_rotation_sigma_rad = 0.002;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("translation_per_translation", translation_per_translation);
    v("translation_per_rotation_m_per_rad", translation_per_rotation_m_per_rad);
    v("rotation_per_translation_rad_per_m", rotation_per_translation_rad_per_m);
    v("rotation_per_rotation", rotation_per_rotation);
    v("lateral_fraction", lateral_fraction);
    v("min_translation_sigma_m", min_translation_sigma_m);
    v("min_rotation_sigma_rad", min_rotation_sigma_rad);
  }
  void validate() const;
};

// A pose with its uncertainty in the map frame, as (x, y, theta).
struct PoseGaussian {
  Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

class MotionModel {
 public:
  explicit MotionModel(const MotionModelOptions& options = {});

  // Standard deviations of the noise of motion `delta` (in the frame of its start), as
  // (forward, sideways, rotation).
  Eigen::Vector3d sigmas(const Pose2& delta) const;
  // The pose reached from `start` by the odometry motion `delta`: start ⊕ delta, with the
  // noise rotated into the map frame.
  PoseGaussian predict(const Pose2& start, const Pose2& delta) const;
  // A draw of start ⊕ (delta + noise).
  Pose2 sample(const Pose2& start, const Pose2& delta, Rng& rng) const;

 private:
  MotionModelOptions options_;
};

}  // namespace laserslam
