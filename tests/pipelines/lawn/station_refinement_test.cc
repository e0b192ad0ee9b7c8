// Station refinement: stations whose GPS positions are off by several centimetres are placed
// relative to each other by matching their scans, and GPS keeps the set where it belongs.
#include "laserslam/pipelines/lawn/station_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace laserslam {
namespace {

// The walls of a 12 × 10 m yard seen from `at` (within 8 m, 1 cm range-like noise), moved by
// the station's GPS error: what the station's scans show at its GPS pose.
StationPoints station_at(const Eigen::Vector2d& at, const Eigen::Vector2d& gps_error,
                         unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  StationPoints station;
  station.center = at + gps_error;
  station.sigma_m = 0.1;
  station.sigma_rad = 0.001;
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls = {
      {{0, 0}, {12, 0}}, {{12, 0}, {12, 10}}, {{12, 10}, {0, 10}}, {{0, 10}, {0, 0}}};
  for (const auto& [a, b] : walls) {
    const double length = (b - a).norm();
    for (double s = 0.0; s <= length; s += 0.03) {
      const Eigen::Vector2d p = a + s / length * (b - a);
      if ((p - at).norm() > 8.0) continue;
      const Eigen::Vector2d beam = (p - at).normalized();
      station.points.points.push_back(p + noise(rng) * beam + gps_error);
      station.points.sensors.push_back(station.center);
    }
  }
  return station;
}

TEST(StationRefinement, PlacesStationsRelativeToEachOtherToAFewMillimetres) {
  const std::vector<Eigen::Vector2d> truth = {{2, 2}, {5, 2}, {8, 2}, {10, 5}, {8, 8}, {4, 8}};
  const std::vector<Eigen::Vector2d> errors = {{0.08, -0.05},  {-0.06, 0.07}, {0.05, 0.09},
                                               {-0.09, -0.04}, {0.02, -0.08}, {-0.04, 0.05}};
  std::vector<StationPoints> stations;
  for (std::size_t s = 0; s < truth.size(); ++s)
    stations.push_back(station_at(truth[s], errors[s], static_cast<unsigned>(s + 1)));
  // Plain least squares and with the pairs reweighted robustly: the same on consistent matches.
  for (const double robust : {0.0, 0.03}) {
    StationRefinementOptions options;
    options.robust_pair_m = robust;
    const StationRefinement refined =
        refine_stations(stations, ScanMatcher(station_matcher_options()), options);
    ASSERT_EQ(refined.corrections.size(), truth.size());
    // Errors relative to the set's mean error: GPS spreads them over centimetres...
    const auto spread = [&](const std::vector<Eigen::Vector2d>& estimates) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (std::size_t s = 0; s < truth.size(); ++s) mean += estimates[s] - truth[s];
      mean /= static_cast<double>(truth.size());
      double worst = 0.0;
      for (std::size_t s = 0; s < truth.size(); ++s)
        worst = std::max(worst, (estimates[s] - truth[s] - mean).norm());
      return std::pair{worst, mean.norm()};
    };
    std::vector<Eigen::Vector2d> before;
    std::vector<Eigen::Vector2d> after;
    for (std::size_t s = 0; s < truth.size(); ++s) {
      before.push_back(stations[s].center);
      after.push_back(stations[s].center + refined.corrections[s].translation());
      EXPECT_GT(refined.matched_pairs[s], 0U) << s;
    }
    EXPECT_GT(spread(before).first, 0.08);
    // ...matching brings them within millimetres of one another, and the set stays about where
    // GPS put it (the mean error, under 2 cm here, is not matching's to remove).
    EXPECT_LT(spread(after).first, 0.01) << robust;
    EXPECT_LT(spread(after).second, 0.03) << robust;
  }
}

TEST(StationRefinement, AStationWithNothingInCommonKeepsItsGpsPose) {
  std::vector<StationPoints> stations = {station_at({2, 2}, {0.05, 0.0}, 1),
                                         station_at({4, 2}, {-0.05, 0.0}, 2)};
  stations.push_back(station_at({2, 2}, {0.0, 0.0}, 3));
  stations.back().center = {100.0, 100.0};  // far from the others: never paired
  for (auto& p : stations.back().points.points) p += Eigen::Vector2d(98.0, 98.0);
  for (auto& p : stations.back().points.sensors) p = stations.back().center;
  const StationRefinement refined =
      refine_stations(stations, ScanMatcher(station_matcher_options()), {});
  EXPECT_EQ(refined.matched_pairs[2], 0U);
  EXPECT_LT(refined.corrections[2].translation().norm(), 1e-9);
  EXPECT_GT(refined.matched_pairs[0], 0U);
}

}  // namespace
}  // namespace laserslam
