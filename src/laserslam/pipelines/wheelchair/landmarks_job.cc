#include "laserslam/pipelines/wheelchair/landmarks_job.h"

#include <chrono>
#include <sstream>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"
#include "laserslam/io/carmen_writer.h"
#include "laserslam/io/number_format.h"

namespace laserslam {

LandmarksJobResult run_landmarks_job(MeasurementSource& source,
                                     const LandmarkExtractorOptions& options,
                                     const ProgressCallback& progress) {
  const LandmarkExtractor extractor(options);
  const auto start = std::chrono::steady_clock::now();
  LandmarksJobResult result;
  LandmarkCounts totals;
  while (auto measurement = source.next()) {
    const auto* scan = std::get_if<LaserScan>(&*measurement);
    if (scan == nullptr) continue;
    const LandmarkExtraction extraction = extractor.extract(*scan);
    totals.contours += extraction.counts.contours;
    totals.css_corners += extraction.counts.css_corners;
    totals.rejected_corners += extraction.counts.rejected_corners;
    totals.merged_corners += extraction.counts.merged_corners;
    totals.corners += extraction.counts.corners;
    totals.poles += extraction.counts.poles;
    result.scans.push_back(
        {result.scans.size(), scan->timestamp_s, scan->laser_pose, extraction.landmarks});
    if (progress && result.scans.size() % 32 == 0) {
      progress({result.scans.size(), 0, source.fraction_consumed()});
    }
  }
  if (result.scans.empty()) throw InputError(source.name(), 0, "", "log holds no laser scans");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double scans = static_cast<double>(result.scans.size());
  Metrics& m = result.metrics;
  m.set("scans", result.scans.size());
  m.set("contours", totals.contours);
  m.set("css_candidates", totals.css_corners);
  m.set("corners_rejected", totals.rejected_corners);
  m.set("corners_merged", totals.merged_corners);
  m.set("corners", totals.corners);
  m.set("poles", totals.poles);
  m.set("corners_per_scan", static_cast<double>(totals.corners) / scans);
  m.set("poles_per_scan", static_cast<double>(totals.poles) / scans);
  m.set("wall_time_s", wall_s);
  m.set("time_per_scan_ms", 1000.0 * wall_s / scans);
  return result;
}

void write_landmarks_outputs(const std::filesystem::path& directory,
                             const LandmarksJobResult& result) {
  std::ostringstream csv;
  csv << "scan,timestamp_s,kind,x_laser_m,y_laser_m,x_m,y_m,cov_xx_m2,cov_xy_m2,cov_yy_m2,shape\n";
  for (const ScanLandmarks& scan : result.scans) {
    for (const Landmark& l : scan.landmarks) {
      csv << scan.scan << ',' << format_number(scan.timestamp_s) << ',' << kind_name(l.kind) << ','
          << format_number(l.position_m.x()) << ',' << format_number(l.position_m.y()) << ',';
      if (scan.laser_pose) {
        const Eigen::Vector2d p = *scan.laser_pose * l.position_m;
        csv << format_number(p.x()) << ',' << format_number(p.y());
      } else {
        csv << ',';
      }
      csv << ',' << format_number(l.covariance(0, 0)) << ',' << format_number(l.covariance(0, 1))
          << ',' << format_number(l.covariance(1, 1)) << ',' << format_number(l.shape) << '\n';
    }
  }
  write_file_atomically(directory / "landmarks.csv", csv.str());
  result.metrics.write(directory);
}

}  // namespace laserslam
