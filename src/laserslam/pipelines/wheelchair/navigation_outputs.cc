// Output files of a closed-loop navigation run (navigation_run.h).
#include <nlohmann/json.hpp>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/outputs/map_plot.h"
#include "laserslam/pipelines/wheelchair/navigation_report.h"
#include "laserslam/pipelines/wheelchair/navigation_run.h"
#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

nlohmann::ordered_json points_json(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::ordered_json array = nlohmann::ordered_json::array();
  for (const auto& p : points) array.push_back({p.x(), p.y()});
  return array;
}

std::string plans_json(const NavigationRunResult& result) {
  nlohmann::ordered_json plans;
  plans["start"] = {result.task.start.x(), result.task.start.y(), result.task.start.theta()};
  plans["goal"] = {result.task.goal.x(), result.task.goal.y()};
  plans["shortest_path"] = points_json(result.shortest_waypoints);
  plans["plans"] = nlohmann::ordered_json::array();
  for (const auto& path : result.planned_paths) plans["plans"].push_back(points_json(path));
  return plans.dump(1) + "\n";
}

std::string landmarks_json(const NavigationRunResult& result) {
  nlohmann::ordered_json landmarks;
  landmarks["frame"] = "map";
  landmarks["landmarks"] = nlohmann::ordered_json::array();
  for (const auto& l : result.landmarks) {
    landmarks["landmarks"].push_back({{"kind", std::string(kind_name(l.kind))},
                                      {"x_m", l.mean.x()},
                                      {"y_m", l.mean.y()},
                                      {"hits", l.hits}});
  }
  return landmarks.dump(1) + "\n";
}

// The true site in light grey, the prior map darker, the laser map's obstacles in black.
void draw_maps(MapPlot& plot, const NavigationRunResult& result, const NavigationSite& site) {
  plot.draw_image(site.truth.image, site.truth.resolution_m, site.truth.origin_m, {200, 200, 200});
  plot.draw_image(site.prior.image, site.prior.resolution_m, site.prior.origin_m, {150, 150, 150});
  const auto bounds = result.laser_map.known_bounds();
  if (!bounds) return;
  for (int y = bounds->first.y; y <= bounds->second.y; ++y) {
    for (int x = bounds->first.x; x <= bounds->second.x; ++x) {
      if (result.laser_map.is_known({x, y}) && result.laser_map.probability({x, y}) > 0.65) {
        plot.draw_disc(result.laser_map.cell_center({x, y}), 0.6, {0, 0, 0});
      }
    }
  }
}

// True landmarks as green rings, mapped ones as dots (blue corners, orange poles); earlier
// plans light blue, the last dark blue, the shortest path green; the driven path (truth)
// green, the estimate red; start and goal as crosses.
void draw_run(MapPlot& plot, const NavigationRunResult& result, const NavigationSite& site) {
  for (const auto& l : site.landmarks) plot.draw_ring(l.position_m, 3.0, {40, 160, 40});
  for (const auto& l : result.landmarks) {
    plot.draw_disc(l.mean, 2.0,
                   l.kind == LandmarkKind::kCorner ? Rgb{30, 60, 220} : Rgb{230, 140, 0});
  }
  plot.draw_path(result.shortest_waypoints, {120, 200, 120}, 1);
  for (std::size_t i = 0; i + 1 < result.planned_paths.size(); ++i) {
    plot.draw_path(result.planned_paths[i], {150, 190, 255}, 1);
  }
  if (!result.planned_paths.empty()) plot.draw_path(result.planned_paths.back(), {20, 40, 200}, 2);
  plot.draw_trajectory(result.truth, {20, 150, 20}, 2);
  plot.draw_trajectory(result.estimate, {220, 30, 30}, 1);
  plot.draw_cross(result.task.start.translation(), 6.0, {0, 0, 0});
  plot.draw_cross(result.task.goal, 6.0, {220, 0, 220});
  plot.draw_ring(result.task.goal, 8.0, {220, 0, 220});
}

}  // namespace

void write_navigation_outputs(const std::filesystem::path& directory,
                              const NavigationRunResult& result, const NavigationSite& site) {
  CarmenWriter log(directory / "laser.log");
  log.write_comment("laserslam navigate: closed-loop run (scans, odometry, simulator truth)");
  for (const Measurement& measurement : result.log) log.write(measurement);
  log.commit();
  write_tum(directory / "trajectory.tum", result.estimate);
  if (!result.truth.empty()) write_tum(directory / "truth.tum", result.truth);
  write_tum(directory / "odometry.tum", result.odometry);
  write_file_atomically(directory / "plans.json", plans_json(result));
  write_file_atomically(directory / "landmarks.json", landmarks_json(result));
  write_report_html(directory, navigation_run_report(result, site));
  const double resolution = 0.1;
  const Eigen::Vector2d low = site.truth.origin_m;
  const Eigen::Vector2d high =
      low +
      Eigen::Vector2d(site.truth.image.width, site.truth.image.height) * site.truth.resolution_m;
  MapPlot plot(low, high, resolution);
  draw_maps(plot, result, site);
  draw_run(plot, result, site);
  plot.write(directory / "navigation.png");
  result.metrics.write(directory);
}

}  // namespace laserslam
