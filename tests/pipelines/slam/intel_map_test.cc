// Real data: the Intel Research Lab log at its corrected poses gives a crisp map. The check is a
// property a blurred map fails (shown below by perturbing the poses): straight walls one to two
// cells thick, continuously observed, and an occupied-cell count within a band.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/pipelines/slam/map_job.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

// A straight wall segment from the Intel map (map frame of the corrected log, metres).
struct Wall {
  Eigen::Vector2d from;
  Eigen::Vector2d to;
};

const std::vector<Wall>& intel_walls() {
  static const std::vector<Wall> walls = {
      {{-6.575, -14.8}, {-6.575, -10.3}}, {{-1.875, -13.1}, {-1.875, -10.5}},
      {{-9.825, -18.1}, {-9.825, -12.8}}, {{14.125, -18.6}, {14.125, -14.6}},
      {{3.3, -17.775}, {7.9, -17.775}},   {{-9.6, -16.175}, {-6.6, -16.175}},
      {{7.9, -8.325}, {10.9, -8.325}},
  };
  return walls;
}

struct WallProfile {
  double median_thickness_cells = 0.0;
  double coverage = 0.0;  // fraction of positions along the wall with an occupied cell
};

// Walks along the wall one cell at a time and counts occupied cells across it (±0.3 m).
WallProfile profile(const OccupancyGrid& grid, const Wall& wall) {
  const MapExportOptions options;
  const double step = grid.resolution_m();
  const Eigen::Vector2d along = (wall.to - wall.from).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  const int samples = static_cast<int>((wall.to - wall.from).norm() / step);
  std::vector<int> thickness;
  int covered = 0;
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d centre = wall.from + i * step * along;
    int count = 0;
    for (int j = -6; j <= 6; ++j) {
      const Cell cell = grid.cell_of(centre + j * step * across);
      count += cell_state(grid, cell, options) == CellState::kOccupied ? 1 : 0;
    }
    if (count > 0) {
      ++covered;
      thickness.push_back(count);
    }
  }
  WallProfile result;
  result.coverage = static_cast<double>(covered) / (samples + 1);
  if (!thickness.empty()) {
    std::nth_element(thickness.begin(), thickness.begin() + static_cast<long>(thickness.size() / 2),
                     thickness.end());
    result.median_thickness_cells = thickness[thickness.size() / 2];
  }
  return result;
}

// The corrected log, optionally with Gaussian noise on every logged pose (a blurred map).
class PerturbedLog : public MeasurementSource {
 public:
  PerturbedLog(const std::filesystem::path& path, double sigma_m, double sigma_rad)
      : reader_(path.string()), sigma_m_(sigma_m), sigma_rad_(sigma_rad), rng_(make_rng(5, 0)) {}
  std::optional<Measurement> next() override {
    auto measurement = reader_.next();
    if (measurement && sigma_m_ > 0.0) {
      if (auto* scan = std::get_if<LaserScan>(&*measurement); scan && scan->laser_pose) {
        const Pose2& p = *scan->laser_pose;
        scan->laser_pose = Pose2(p.x() + sigma_m_ * standard_normal(rng_),
                                 p.y() + sigma_m_ * standard_normal(rng_),
                                 p.theta() + sigma_rad_ * standard_normal(rng_));
      }
    }
    return measurement;
  }
  std::string name() const override { return reader_.name(); }

 private:
  CarmenReader reader_;
  double sigma_m_;
  double sigma_rad_;
  Rng rng_;
};

std::size_t occupied_cells(const MapJobResult& result) {
  return static_cast<std::size_t>(result.metrics.number("occupied_cells"));
}

TEST(IntelMap, CorrectedPosesGiveThinContinuousWalls) {
  LASERSLAM_REQUIRE_DATASET(log, "intel/intel-corrected.log.gz");
  PerturbedLog source(log, 0.0, 0.0);
  const MapJobResult result = run_map_job(source, MapJobOptions{});
  EXPECT_EQ(result.mapper.scans_inserted(), 910U);
  // 13.4k occupied cells at 5 cm when measured; a smeared map has far more, a washed-out one
  // far fewer.
  EXPECT_GE(occupied_cells(result), 11000U);
  EXPECT_LE(occupied_cells(result), 16000U);
  for (const Wall& wall : intel_walls()) {
    const WallProfile p = profile(result.mapper.grid(), wall);
    EXPECT_GE(p.median_thickness_cells, 1.0) << wall.from.transpose();
    EXPECT_LE(p.median_thickness_cells, 2.0) << wall.from.transpose();
    EXPECT_GE(p.coverage, 0.85) << wall.from.transpose();
  }
}

TEST(IntelMap, TheWallCheckFailsOnABlurredMap) {
  LASERSLAM_REQUIRE_DATASET(log, "intel/intel-corrected.log.gz");
  PerturbedLog source(log, 0.10, 0.03);
  const MapJobResult result = run_map_job(source, MapJobOptions{});
  int thin_walls = 0;
  for (const Wall& wall : intel_walls()) {
    const WallProfile p = profile(result.mapper.grid(), wall);
    thin_walls += (p.median_thickness_cells <= 2.0 && p.coverage >= 0.85) ? 1 : 0;
  }
  EXPECT_LE(thin_walls, 2) << "pose noise of 10 cm / 1.7° must smear most walls";
}

}  // namespace
}  // namespace laserslam
