#pragma once

#include <filesystem>
#include <optional>

#include "laserslam/eval/marker_error.h"
#include "laserslam/pipelines/helmet/headslam_job.h"

namespace laserslam {

// Writes into `directory` (each file atomically): map.pgm + map.yaml + map.png (the map with the
// estimated path red, the true path green and the dead-reckoned odometry blue), trajectory.tum,
// odometry.tum, truth.tum (when the log has truth), markers.csv + marker_errors.png (when
// markers were evaluated), position_error.png (error against the truth over time, when known)
// and metrics.json.
void write_headslam_outputs(const std::filesystem::path& directory, const HeadSlamResult& result,
                            const HeadSlamOptions& options,
                            const std::optional<MarkerErrorReport>& markers);

// The map image with the paths drawn (what map.png holds), for reports.
RgbImage headslam_map_image(const HeadSlamResult& result, const HeadSlamOptions& options,
                            const std::vector<ReferenceMarker>& markers = {});

}  // namespace laserslam
