#pragma once

#include <string>
#include <vector>

#include "laserslam/pipelines/helmet/headslam_job.h"

namespace laserslam {

// The helmet paper's settings (configs/headslam-paper.yaml, `--preset paper`): GMapping with 100
// particles, a new observation every 5 scans or after a rotation above 0.5 rad, GMapping's matcher
// and motion model, no-return beams ignored, fixed walking speed 1.35 m/s.
HeadSlamOptions headslam_paper_options();

// laserslam's own defaults (configs/headslam.yaml; what `laserslam headslam` runs): step-length
// odometry, no-return beams as free-space evidence, degeneracy-aware matching, fewer particles.
HeadSlamOptions headslam_laserslam_options();

// "paper" or "laserslam"; throws ConfigError naming `key` otherwise.
HeadSlamOptions headslam_preset(const std::string& name, const std::string& key = "--preset");
const std::vector<std::string>& headslam_preset_names();

}  // namespace laserslam
