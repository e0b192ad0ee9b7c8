#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/geometry/trajectory.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/landmarks/landmark_extractor.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/fastslam.h"
#include "laserslam/slam/known_pose_mapper.h"

namespace laserslam {

struct FastSlamJobOptions {
  LandmarkExtractorOptions landmarks;
  FastSlamOptions fastslam;
  // The occupancy grid drawn under the landmarks: the scans at the final best path.
  KnownPoseMapperOptions mapper;
  MapExportOptions map_export;
  RunRecordingOptions run_mcap;
  // Landmark map errors count an estimate as matched within this distance of a true landmark.
  double landmark_match_distance_m = 1.0;

  FastSlamJobOptions();
  template <typename Visitor>
  void visit(Visitor& v) {
    v("landmarks", landmarks);
    v("fastslam", fastslam);
    v("mapper", mapper);
    v("map_export", map_export);
    v("run_mcap", run_mcap);
    v("landmark_match_distance_m", landmark_match_distance_m);
  }
  void validate() const;
};

struct FastSlamJobResult {
  Trajectory estimate;  // best particle's path, base frame, one pose per scan
  Trajectory odometry;  // the odometry, started at the same pose
  Trajectory truth;     // TRUEPOS / simulator truth, when the log has it
  std::vector<LandmarkEstimate> landmarks;
  OccupancyGrid map;
  Metrics metrics;
};

// source → per scan: odometry change, CSS corners + poles → FastSLAM. The odometry comes from
// each scan's logged odometry pose (CARMEN FLASER/ROBOTLASER1) or, failing that, from ODOM
// messages. The filter starts at the first true pose when the log has ground truth (so its
// errors need no alignment), else at the first odometry pose. With `landmark_truth`, the
// metrics include the landmark map's errors. Throws InputError when the log holds no scan or no
// odometry.
FastSlamJobResult run_fastslam_job(MeasurementSource& source, const FastSlamJobOptions& options,
                                   const std::vector<Landmark>* landmark_truth = nullptr,
                                   const ProgressCallback& progress = {});

// trajectory.tum, odometry.tum, landmarks.json, map.png (grid, landmarks, paths), grid.pgm/yaml/png
// (map_server) and metrics.json.
void write_fastslam_outputs(const std::filesystem::path& directory, const FastSlamJobResult& result,
                            const FastSlamJobOptions& options,
                            const std::vector<Landmark>* landmark_truth = nullptr);

}  // namespace laserslam
