#pragma once

#include <filesystem>

#include "laserslam/common/progress.h"
#include "laserslam/grid/map_export.h"
#include "laserslam/io/metrics.h"
#include "laserslam/pipelines/outputs/run_recording.h"
#include "laserslam/sensors/measurement.h"
#include "laserslam/slam/known_pose_mapper.h"

namespace laserslam {

struct MapJobOptions {
  KnownPoseMapperOptions mapper;
  MapExportOptions map_export;
  RunRecordingOptions run_mcap;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("mapper", mapper);
    v("map_export", map_export);
    v("run_mcap", run_mcap);
  }
  void validate() const;
};

struct MapJobResult {
  KnownPoseMapper mapper;
  Metrics metrics;
};

// source → (identity preprocessing) → logged laser poses → KnownPoseMapper. Throws InputError
// when the log holds no scan or a scan has no logged pose.
MapJobResult run_map_job(MeasurementSource& source, const MapJobOptions& options,
                         const ProgressCallback& progress = {});

// map.pgm, map.yaml, map.png (trajectory drawn), trajectory.tum and metrics.json.
void write_map_job_outputs(const std::filesystem::path& directory, const MapJobResult& result,
                           const MapJobOptions& options);

}  // namespace laserslam
