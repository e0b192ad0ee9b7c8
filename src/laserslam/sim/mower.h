#pragma once

#include <Eigen/Core>
#include <vector>

#include "laserslam/sim/motion.h"

namespace laserslam {

// The lawn mower of the "2D mapping with 3D perception" system: it drives from scan point to
// scan point, stops, scans level, then tilts the laser on a gimbal through the tilt steps
// (one scan at each), tilts back and drives on.
struct MowerOptions {
  double speed_mps = 0.5;
  double turn_rate_deg_s = 30.0;
  double ramp_time_s = 1.0;
  std::vector<double> tilt_steps_deg = {5.0, 10.0, 15.0, 20.0, 25.0, 30.0};
  double tilt_rate_deg_s = 20.0;    // gimbal speed
  double settle_s = 0.3;            // wait after each gimbal move before scanning
  bool scan_while_driving = false;  // also level scans at the laser's rate between scan points
  // Scans at the laser's rate all the time (turns, drives and gimbal moves too), as the
  // scanner itself streams: what an emulated device serves (`sim --serve lms200`).
  bool scan_continuously = false;
  double start_pause_s = 2.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("speed_mps", speed_mps);
    v("turn_rate_deg_s", turn_rate_deg_s);
    v("ramp_time_s", ramp_time_s);
    v("tilt_steps_deg", tilt_steps_deg);
    v("tilt_rate_deg_s", tilt_rate_deg_s);
    v("settle_s", settle_s);
    v("scan_while_driving", scan_while_driving);
    v("scan_continuously", scan_continuously);
    v("start_pause_s", start_pause_s);
  }
  void validate() const;
};

struct MowerScan {
  double timestamp_s = 0.0;
  double tilt_rad = 0.0;
  std::size_t scan_point = 0;  // index into the scan points; SIZE_MAX while driving
};

class MowerMotion : public Motion {
 public:
  // `scan_period_s`: time one scan takes (the gimbal holds still meanwhile).
  MowerMotion(const std::vector<Eigen::Vector2d>& scan_points, const MowerOptions& options,
              double scan_period_s, double start_time_s = 0.0);

  double start_time_s() const override { return start_time_s_; }
  double end_time_s() const override { return end_time_s_; }
  Eigen::Isometry3d base_pose(double timestamp_s) const override;
  double gimbal_tilt_rad(double timestamp_s) const override;

  Pose2 planar_pose(double timestamp_s) const;
  const std::vector<MowerScan>& scans() const { return scans_; }
  double path_length_m() const { return path_length_m_; }

 private:
  struct Phase {
    double start_s;
    double end_s;
    Eigen::Vector2d from;
    Eigen::Vector2d to;  // equal to `from` when standing or turning
    double heading0;
    double heading1;
    double speed;  // cruise speed of a drive, 0 otherwise
  };
  struct TiltMove {
    double start_s;
    double end_s;
    double from_rad;
    double to_rad;
  };
  struct Cursor {  // where the route's timeline stands while it is built
    double t;
    double heading;
  };
  // The leg from one scan point to the next: turn on the spot, drive (scanning if asked).
  Cursor drive(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double scan_period_s,
               Cursor at);
  double scan_at_point(std::size_t i, double scan_period_s, double t);

  MowerOptions options_;
  double start_time_s_;
  double end_time_s_ = 0.0;
  double path_length_m_ = 0.0;
  std::vector<Phase> phases_;
  std::vector<TiltMove> tilts_;
  std::vector<MowerScan> scans_;
};

}  // namespace laserslam
