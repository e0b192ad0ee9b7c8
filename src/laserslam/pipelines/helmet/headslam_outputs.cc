#include "laserslam/pipelines/helmet/headslam_outputs.h"

#include <algorithm>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/chart.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/tum_file.h"
#include "laserslam/pipelines/helmet/headslam_job_report.h"
#include "laserslam/report/report_html.h"

namespace laserslam {
namespace {

constexpr Rgb kEstimateColor{220, 30, 30};
constexpr Rgb kTruthColor{20, 160, 40};
constexpr Rgb kOdometryColor{50, 90, 220};
constexpr Rgb kMarkerColor{240, 140, 0};
constexpr int kMinImageWidthPx = 640;

// The raster of the observed cells, grown to hold the paths too (odometry may leave the map).
MapRaster raster_with_paths(const HeadSlamResult& result, const MapExportOptions& options) {
  MapRaster raster = raster_for(result.grid, options);
  Cell low = raster.min_cell;
  Cell high{raster.min_cell.x + raster.width - 1, raster.min_cell.y + raster.height - 1};
  const int margin = options.margin_cells;
  for (const Trajectory* path : {&result.trajectory, &result.truth, &result.odometry}) {
    for (const StampedPose2& pose : *path) {
      const Cell cell = result.grid.cell_of(pose.pose.translation());
      low = {std::min(low.x, cell.x - margin), std::min(low.y, cell.y - margin)};
      high = {std::max(high.x, cell.x + margin), std::max(high.y, cell.y + margin)};
    }
  }
  raster.min_cell = low;
  raster.width = high.x - low.x + 1;
  raster.height = high.y - low.y + 1;
  return raster;
}

// position_error.png: the estimate's and the odometry's distance from the truth over time.
void write_position_error_png(const std::filesystem::path& path, const HeadSlamResult& result) {
  ChartSeries estimate{"SLAM estimate", kEstimateColor, {}, {}};
  ChartSeries odometry{"odometry", kOdometryColor, {}, {}};
  const double t0 = result.truth.front().timestamp_s;
  for (std::size_t i = 0; i < result.truth.size(); ++i) {
    const Eigen::Vector2d truth = result.truth[i].pose.translation();
    estimate.x.push_back(result.truth[i].timestamp_s - t0);
    estimate.y.push_back((result.trajectory[i].pose.translation() - truth).norm());
    odometry.x.push_back(result.truth[i].timestamp_s - t0);
    odometry.y.push_back((result.odometry[i].pose.translation() - truth).norm());
  }
  ChartOptions chart;
  chart.title = "Position error against the truth";
  chart.x_label = "time (s)";
  chart.y_label = "error (m)";
  chart.min_y_max = 0.1;
  write_png(path, line_chart({odometry, estimate}, chart));
}

}  // namespace

RgbImage headslam_map_image(const HeadSlamResult& result, const HeadSlamOptions& options,
                            const std::vector<ReferenceMarker>& markers) {
  const MapRaster raster = raster_with_paths(result, options.map_export);
  const RgbImage map = RgbImage::from_gray(probability_image(result.grid, raster));
  // Small maps (a room) are scaled up by a whole factor so that paths and labels stay legible.
  const int scale = std::max(1, kMinImageWidthPx / std::max(map.width, 1));
  const int legend_px = 14;
  RgbImage image(map.width * scale, map.height * scale + legend_px);
  for (int y = 0; y < image.height - legend_px; ++y) {
    for (int x = 0; x < image.width; ++x)
      image.set(x, y + legend_px, map.get(x / scale, y / scale));
  }
  const auto pixel = [&](const Eigen::Vector2d& point) {
    const Eigen::Vector2d p = raster.to_pixel(point);
    return Eigen::Vector2d(p.x() * scale, p.y() * scale + legend_px);
  };
  const auto draw_path = [&](const Trajectory& path, Rgb color) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Eigen::Vector2d a = pixel(path[i - 1].pose.translation());
      const Eigen::Vector2d b = pixel(path[i].pose.translation());
      image.draw_line(a.x(), a.y(), b.x(), b.y(), color, scale > 1 ? 2 : 1);
    }
  };
  draw_path(result.odometry, kOdometryColor);
  draw_path(result.truth, kTruthColor);
  draw_path(result.trajectory, kEstimateColor);
  for (const ReferenceMarker& marker : markers) {
    const Eigen::Vector2d p = pixel(marker.position_m);
    image.draw_disc(p.x(), p.y(), 2.5, kMarkerColor);
  }
  int x = 4;
  const auto legend = [&](const std::string& text, Rgb color) {
    for (int dy = 0; dy < 7; ++dy) image.draw_line(x, 4 + dy, x + 10, 4 + dy, color);
    draw_text(image, x + 14, 4, text, {40, 40, 40});
    x += 14 + text_width_px(text) + 12;
  };
  legend("estimate", kEstimateColor);
  if (!result.truth.empty()) legend("truth", kTruthColor);
  legend("odometry", kOdometryColor);
  if (!markers.empty()) legend("markers", kMarkerColor);
  return image;
}

void write_headslam_outputs(const std::filesystem::path& directory, const HeadSlamResult& result,
                            const HeadSlamOptions& options,
                            const std::optional<MarkerErrorReport>& markers) {
  const MapRaster raster = raster_for(result.grid, options.map_export);
  write_pgm(directory / "map.pgm", trinary_image(result.grid, raster, options.map_export));
  write_map_yaml(directory / "map.yaml", map_yaml_for(raster, "map.pgm"));
  std::vector<ReferenceMarker> surveyed;
  if (markers) {
    for (const MarkerErrorEntry& entry : markers->markers) {
      surveyed.push_back({entry.id, entry.surveyed_m, entry.timestamp_s});
    }
  }
  write_png(directory / "map.png", headslam_map_image(result, options, surveyed));
  write_tum(directory / "trajectory.tum", result.trajectory);
  write_tum(directory / "odometry.tum", result.odometry);
  if (!result.truth.empty()) {
    write_tum(directory / "truth.tum", result.truth);
    write_position_error_png(directory / "position_error.png", result);
  }
  if (markers) {
    AtomicFile csv(directory / "markers.csv");
    csv.stream() << "id,timestamp_s,surveyed_x_m,surveyed_y_m,estimated_x_m,estimated_y_m,"
                    "error_m,cumulative_error_m\n";
    std::vector<std::string> names;
    ChartSeries errors{"error at marker", kEstimateColor, {}, {}};
    for (const MarkerErrorEntry& e : markers->markers) {
      csv.stream() << e.id << "," << format_fixed(e.timestamp_s, 3) << ","
                   << format_fixed(e.surveyed_m.x(), 3) << "," << format_fixed(e.surveyed_m.y(), 3)
                   << "," << format_fixed(e.estimated_m.x(), 3) << ","
                   << format_fixed(e.estimated_m.y(), 3) << "," << format_fixed(e.error_m, 3) << ","
                   << format_fixed(e.cumulative_error_m, 3) << "\n";
      names.push_back(e.id);
      errors.y.push_back(e.error_m);
    }
    csv.commit();
    ChartOptions chart;
    chart.title = "Error at each marker (max " + format_fixed(markers->max_error_m, 2) +
                  " m, mean " + format_fixed(markers->mean_error_m, 2) + " m)";
    chart.x_label = "marker, in the order passed";
    chart.y_label = "error (m)";
    chart.min_y_max = 0.1;
    write_png(directory / "marker_errors.png", bar_chart(names, {errors}, chart));
  }
  write_report_html(directory, headslam_run_report(result, options, markers));
  result.metrics.write(directory);
}

}  // namespace laserslam
