#pragma once

#include <filesystem>
#include <vector>

#include "laserslam/common/progress.h"
#include "laserslam/io/metrics.h"
#include "laserslam/landmarks/landmark_extractor.h"
#include "laserslam/sensors/measurement.h"

namespace laserslam {

struct ScanLandmarks {
  std::size_t scan = 0;
  double timestamp_s = 0.0;
  std::optional<Pose2> laser_pose;  // as logged (map or odometry frame)
  std::vector<Landmark> landmarks;  // laser frame
};

struct LandmarksJobResult {
  std::vector<ScanLandmarks> scans;
  Metrics metrics;
};

// Every scan of the source through the landmark extractor. Throws InputError when the log holds
// no laser scans.
LandmarksJobResult run_landmarks_job(MeasurementSource& source,
                                     const LandmarkExtractorOptions& options,
                                     const ProgressCallback& progress = {});

// landmarks.csv (scan, time, kind, position in the laser frame and, when the scan has a logged
// pose, in that pose's frame, covariance, shape) and metrics.json.
void write_landmarks_outputs(const std::filesystem::path& directory,
                             const LandmarksJobResult& result);

}  // namespace laserslam
