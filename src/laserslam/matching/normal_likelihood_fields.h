#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "laserslam/matching/oriented_points.h"

namespace laserslam {

// What a correlative search scores a scan against when the map is a point set: Gaussian
// likelihood fields exp(-d²/2σ²) of the map points (Olson 2009, Sec. III.A) on a raster of
// 0.75 σ, one per direction of the surface normal (45° sectors; a map point also serves the two
// sectors beside its own, so that normals up to about 67° apart meet) and one of the blobs. A
// scan point is scored in the field of the map points that face its way, so that the far face of
// a thin object never scores for the near one.
class NormalLikelihoodFields {
 public:
  static constexpr int kBins = 8;

  NormalLikelihoodFields(const OrientedPoints& map, double sigma_m);

  // The field a point of this normal (in the map frame) is scored in: its sector's, or the
  // blobs' for a zero normal.
  std::size_t field_of(const Eigen::Vector2d& normal) const;
  double at(std::size_t field, const Eigen::Vector2d& p) const;

 private:
  static int bin_of(const Eigen::Vector2d& normal);
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  void add(std::vector<float>& values, const Eigen::Vector2d& p, double sigma_m) const;

  double resolution_m_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  std::array<std::vector<float>, kBins + 1> fields_;
};

}  // namespace laserslam
