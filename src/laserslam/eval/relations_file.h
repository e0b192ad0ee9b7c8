#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "laserslam/geometry/pose2.h"

namespace laserslam {

// One relation of the SLAM benchmark of Kümmerle et al. 2009: the reference relative motion
// δ*_ij = x_i⁻¹ ⊕ x_j from the pose at timestamp1 to the pose at timestamp2, expressed in the
// frame of the first pose.
struct Relation {
  double timestamp1_s = 0.0;
  double timestamp2_s = 0.0;
  Pose2 motion;
  std::size_t line = 0;  // line in the relations file, for error messages
};

struct RelationsFile {
  std::string path;
  std::vector<Relation> relations;
};

// Reads a relations file (plain or .gz): one relation a line, `t1 t2 x y z roll pitch yaw`;
// blank lines and lines starting with '#' are skipped. The evaluation is planar, so z, roll and
// pitch must be 0 (|value| <= 1e-6). Throws InputError naming file, line and field on a
// malformed line, and when the file holds no relation.
RelationsFile read_relations(const std::filesystem::path& path);

}  // namespace laserslam
