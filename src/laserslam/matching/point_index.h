#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace laserslam {

// Points in a hash grid of cell size `radius`, for neighbour queries within that radius.
class PointIndex {
 public:
  PointIndex(const std::vector<Eigen::Vector2d>& points, double radius) : cell_(radius) {
    for (std::size_t i = 0; i < points.size(); ++i) buckets_[key(points[i])].push_back(i);
  }
  // Calls f(index) for every point in the 3 × 3 cells about p (a superset of those within
  // the radius).
  template <typename F>
  void for_neighbours(const Eigen::Vector2d& p, F&& f) const {
    const std::int64_t cx = cell_of(p.x());
    const std::int64_t cy = cell_of(p.y());
    for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
      for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
        const auto it = buckets_.find(key(x, y));
        if (it == buckets_.end()) continue;
        for (const std::size_t j : it->second) f(j);
      }
    }
  }

 private:
  std::int64_t key(const Eigen::Vector2d& p) const { return key(cell_of(p.x()), cell_of(p.y())); }
  static std::int64_t key(std::int64_t x, std::int64_t y) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(x) << 32) ^ (y & 0xffffffff);
  }
  std::int64_t cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }

  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

}  // namespace laserslam
