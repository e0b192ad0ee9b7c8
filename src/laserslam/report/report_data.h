#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "laserslam/geometry/trajectory.h"
#include "laserslam/io/image.h"
#include "laserslam/io/metrics.h"

namespace laserslam {

// What a run's report shows, as plain data: each job fills one in (pipelines/*_report.cc) and
// report_html.h turns it into a page. Nothing here knows which job made it.

// An occupancy map as the page shows it: one byte per cell, row 0 at the top (largest y), as
// in map.pgm. A byte holds round(254 · p) for an observed cell (nudged by one where rounding
// would move it across a threshold, so that the page classifies every cell as map.pgm does) or
// kUnknown.
struct ReportMap {
  static constexpr std::uint8_t kUnknown = 255;

  int width_cells = 0;
  int height_cells = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // lower-left corner of the lower-left cell
  std::vector<std::uint8_t> cells;                     // width · height
  double occupied_probability = 0.65;                  // the thresholds of map.pgm
  double free_probability = 0.45;
};

// The byte of an observed cell of probability `p` (see ReportMap).
std::uint8_t report_cell_byte(double p, double occupied_probability, double free_probability);

// What a trajectory is, for its colour and for the time line's cursor (the first kEstimate).
enum class TrajectoryRole { kEstimate, kOdometry, kTruth, kReference, kOther };

struct ReportTrajectory {
  std::string name;
  TrajectoryRole role = TrajectoryRole::kEstimate;
  Trajectory poses;
};

// A labelled point (marker, landmark, object centre) with what the page shows on hover.
struct ReportPoint {
  std::string label;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> reference_m;  // where it should be: drawn as an error line
  std::vector<std::pair<std::string, std::string>> details;  // "error" -> "0.12 m"
};

struct ReportPointSet {
  std::string name;
  std::string color;  // CSS colour
  std::vector<ReportPoint> points;
};

// Polylines (planned paths, object outlines), one layer.
struct ReportShapes {
  std::string name;
  std::string color;
  bool closed = false;
  std::vector<std::vector<Eigen::Vector2d>> polylines;
};

struct ReportLine {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

// A chart: lines over x (time, distance), or bars over `categories`. `timeline`: drawn as the
// run's time line (x is time in the trajectories' clock), with the events on it.
struct ReportSeries {
  std::string title;
  std::string x_label;  // with the unit: "time (s)"
  std::string y_label;
  bool bars = false;
  bool timeline = false;
  std::vector<std::string> categories;  // bars: one per x
  std::vector<ReportLine> lines;
};

// Something that happened at a time: a resampling, a loop closure (the node's pose and the pose
// it was matched to), a replanning.
struct ReportEvent {
  std::string kind;  // "resampling", "loop_closure", ...
  double timestamp_s = 0.0;
  std::optional<Pose2> pose;
  std::optional<Pose2> matched_pose;
  std::string label;
  // Loop closures: the weight the back end's robust loss left on the constraint, and whether
  // it counts as accepted (false: down-weighted; the page draws those apart).
  std::optional<double> weight;
  bool accepted = true;
};

struct RunReport {
  std::string title;    // "slam: mit-csail.clf.gz"
  std::string command;  // "slam", "headslam", ...
  // Runs with the same non-empty frame share one map view in `laserslam report` (same log or
  // same simulated world); otherwise they are shown side by side.
  std::string frame;
  std::optional<ReportMap> map;
  std::vector<ReportTrajectory> trajectories;
  std::vector<ReportPointSet> point_sets;
  std::vector<ReportShapes> shapes;
  Metrics metrics;
  std::vector<ReportSeries> series;
  std::vector<ReportEvent> events;
  // Figures the job drew itself (experiments), and its text report (Markdown, shown as text).
  std::vector<std::pair<std::string, RgbImage>> images;
  std::string notes;
};

// The unit a metrics key names by its suffix ("_m" -> "m", "_deg2" -> "deg²"); "" when none.
std::string metric_unit(const std::string& key);

}  // namespace laserslam
