#include "laserslam/matching/normal_likelihood_fields.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace laserslam {

NormalLikelihoodFields::NormalLikelihoodFields(const OrientedPoints& map, double sigma_m)
    : resolution_m_(0.75 * sigma_m) {
  if (map.points.empty()) return;
  Eigen::Vector2d low = map.points.front();
  Eigen::Vector2d high = map.points.front();
  for (const auto& point : map.points) {
    low = low.cwiseMin(point);
    high = high.cwiseMax(point);
  }
  const double margin = 3.0 * sigma_m;
  origin_ = low - Eigen::Vector2d::Constant(margin);
  width_ = static_cast<int>(std::ceil((high.x() - low.x() + 2 * margin) / resolution_m_)) + 1;
  height_ = static_cast<int>(std::ceil((high.y() - low.y() + 2 * margin) / resolution_m_)) + 1;
  for (auto& field : fields_) {
    field.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0F);
  }
  for (std::size_t i = 0; i < map.points.size(); ++i) {
    if (OrientedPoints::is_blob(map.normals[i])) {
      add(fields_[kBins], map.points[i], sigma_m);
      continue;
    }
    const int b = bin_of(map.normals[i]);
    for (const int d : {-1, 0, 1}) {
      add(fields_[static_cast<std::size_t>((b + d + kBins) % kBins)], map.points[i], sigma_m);
    }
  }
}

void NormalLikelihoodFields::add(std::vector<float>& values, const Eigen::Vector2d& p,
                                 double sigma_m) const {
  const int reach = static_cast<int>(std::ceil(3.0 * sigma_m / resolution_m_));
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_m_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_m_));
  for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
    for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
      const Eigen::Vector2d center = origin_ + resolution_m_ * Eigen::Vector2d(x + 0.5, y + 0.5);
      const double d2 = (center - p).squaredNorm();
      const auto value = static_cast<float>(std::exp(-0.5 * d2 / (sigma_m * sigma_m)));
      float& cell = values[index(x, y)];
      cell = std::max(cell, value);
    }
  }
}

int NormalLikelihoodFields::bin_of(const Eigen::Vector2d& normal) {
  const double angle = std::atan2(normal.y(), normal.x());
  const int bin = static_cast<int>(std::lround(angle / (2.0 * std::numbers::pi / kBins)));
  return ((bin % kBins) + kBins) % kBins;
}

std::size_t NormalLikelihoodFields::field_of(const Eigen::Vector2d& normal) const {
  return OrientedPoints::is_blob(normal) ? kBins : static_cast<std::size_t>(bin_of(normal));
}

double NormalLikelihoodFields::at(std::size_t field, const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_m_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_m_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
  return fields_[field][index(x, y)];
}

}  // namespace laserslam
