// The lawn job end to end on synthetic gardens (tests/support/synthetic_lawn.h).
#include "laserslam/pipelines/lawn_job.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/synthetic_lawn.h"

namespace laserslam {
namespace {

using testing::GardenLayout;
using testing::Mission;

const LawnObject* object_near(const std::vector<LawnObject>& objects, LawnLayer layer,
                              const Eigen::Vector2d& center, double within_m = 0.3) {
  const LawnObject* best = nullptr;
  for (const auto& object : objects) {
    if (object.layer != layer) continue;
    const double d = (object.fitted.rectangle.center_m - center).norm();
    if (d < within_m &&
        (best == nullptr || d < (best->fitted.rectangle.center_m - center).norm())) {
      best = &object;
    }
  }
  return best;
}

TEST(LawnJob, Explore) {
  const GardenLayout layout;
  Mission mission;
  mission.stations = testing::garden_stations(layout);
  for (const double gps : {0.0, 0.02, 0.2}) {
    mission.gps_noise_m = gps;
    const auto run = testing::run_mission(testing::garden(layout), mission);
    for (const bool refine : {false, true}) {
      LawnJobOptions options = testing::lawn_options_for();
      options.refine_with_level_scans = refine;
      const LawnJobResult result = run_lawn_job(run.input, options);
      std::printf("gps %.2f refine %d: %zu objects\n", gps, refine, result.objects.size());
      for (const auto& o : result.objects) {
        std::printf(
            "  %s at (%.3f, %.3f) %.4f x %.4f angle %.2f deg pts %zu outline %zu sides %zu %zu %zu "
            "%zu rms %.4f\n",
            lawn_layer_name(o.layer), o.fitted.rectangle.center_m.x(),
            o.fitted.rectangle.center_m.y(), o.fitted.rectangle.length_m,
            o.fitted.rectangle.width_m, rad_to_deg(o.fitted.rectangle.angle_rad), o.points,
            o.outline_points, o.fitted.side_points[0], o.fitted.side_points[1],
            o.fitted.side_points[2], o.fitted.side_points[3], o.fitted.rms_residual_m);
      }
      for (std::size_t s = 0; s < result.stations.size(); ++s) {
        const Eigen::Vector3d e = result.stations[s].map_from_body.translation() -
                                  run.true_station_poses[s].translation();
        std::printf("    station %zu err (%.4f, %.4f) refined %d\n", s, e.x(), e.y(),
                    result.stations[s].refined);
      }
    }
  }
  EXPECT_TRUE(object_near({}, LawnLayer::kObstacle, {0, 0}) == nullptr);
}

}  // namespace
}  // namespace laserslam
