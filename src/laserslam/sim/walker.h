#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "laserslam/common/random.h"
#include "laserslam/sim/motion.h"
#include "laserslam/sim/path.h"

namespace laserslam {

// A person walking with a laser and an IMU on the head (the helmet system).
struct WalkerOptions {
  double speed_mps = 1.2;          // nominal walking speed
  double speed_variation = 0.1;    // each leg's speed is drawn from speed·(1 ± variation)
  double step_frequency_hz = 1.8;  // at the nominal speed; scales with sqrt(speed)
  double head_height_m = 1.7;      // height of the head frame (the laser) above the floor
  // Gait: the head rises and falls once per step and sways sideways once per stride (two
  // steps); amplitudes are half peak-to-peak at the nominal step length and scale with it.
  double bob_amplitude_m = 0.02;
  double sway_amplitude_m = 0.015;
  double gait_roll_deg = 1.0;   // once per stride
  double gait_pitch_deg = 1.0;  // once per step
  double gait_yaw_deg = 1.5;    // once per stride
  // Free head motion about each axis (a sum of three slow sinusoids with random phases); the
  // view is kept along the walking direction up to these amplitudes.
  double head_yaw_deg = 2.0;
  double head_pitch_deg = 1.5;
  double head_roll_deg = 1.0;
  double head_motion_frequency_hz = 0.3;
  double head_pitch_offset_deg = 0.0;  // constant nod (positive looks down)
  double pause_s = 3.0;                // standing pause at stop waypoints that ask for one
  bool look_around = false;            // sweep the head left and right during pauses
  double look_around_deg = 60.0;
  double turn_rate_deg_s = 90.0;  // turning on the spot
  double turn_radius_m = 0.6;     // tightest radius of curvature walking round a corner
  double ramp_time_s = 1.0;       // time to reach walking speed or to stop
  double start_pause_s = 2.0;     // standing still at the start (IMU alignment)
  double end_pause_s = 1.0;

  template <typename Visitor>
  void visit(Visitor& v) {
    v("speed_mps", speed_mps);
    v("speed_variation", speed_variation);
    v("step_frequency_hz", step_frequency_hz);
    v("head_height_m", head_height_m);
    v("bob_amplitude_m", bob_amplitude_m);
    v("sway_amplitude_m", sway_amplitude_m);
    v("gait_roll_deg", gait_roll_deg);
    v("gait_pitch_deg", gait_pitch_deg);
    v("gait_yaw_deg", gait_yaw_deg);
    v("head_yaw_deg", head_yaw_deg);
    v("head_pitch_deg", head_pitch_deg);
    v("head_roll_deg", head_roll_deg);
    v("head_motion_frequency_hz", head_motion_frequency_hz);
    v("head_pitch_offset_deg", head_pitch_offset_deg);
    v("pause_s", pause_s);
    v("look_around", look_around);
    v("look_around_deg", look_around_deg);
    v("turn_rate_deg_s", turn_rate_deg_s);
    v("turn_radius_m", turn_radius_m);
    v("ramp_time_s", ramp_time_s);
    v("start_pause_s", start_pause_s);
    v("end_pause_s", end_pause_s);
  }
  void validate() const;
};

// A point of a walking route. At a stop the walker halts, turns on the spot towards the next
// leg and stands for `pause_s` (0: only as long as the turn takes). Corners sharper than 120°
// are always stops; other waypoints are walked through on a rounded corner.
struct WalkWaypoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool stop = false;
  double pause_s = 0.0;
};

// The walk as a continuous motion of the head frame (x forward, y left, z up; the laser and
// IMU mounts are relative to it). Position: the body's floor path, plus lateral sway and the
// vertical bob at head height. Attitude: M = Rz(yaw)·Ry(pitch)·Rx(roll) with yaw = walking
// direction + gait + free head motion (+ look-around), pitch and roll from gait and free head
// motion. The gait phase advances with distance walked, so standing means no bob.
class WalkerMotion : public Motion {
 public:
  WalkerMotion(const std::vector<WalkWaypoint>& route, const WalkerOptions& options, Rng rng,
               double start_time_s = 0.0);

  double start_time_s() const override { return start_time_s_; }
  double end_time_s() const override { return end_time_s_; }
  Eigen::Isometry3d base_pose(double timestamp_s) const override;

  // The nominal body path on the floor (no sway), its direction, and whether the walker walks.
  Eigen::Vector2d body_position(double timestamp_s) const;
  double body_heading(double timestamp_s) const;
  double walking_speed(double timestamp_s) const;
  // Times the body path passes within radius_m of `point` (one per pass, at closest approach).
  std::vector<double> pass_times(const Eigen::Vector2d& point, double radius_m) const;
  double path_length_m() const { return path_length_m_; }
  std::size_t legs() const { return legs_.size(); }

 private:
  // A stand at `at` from time t, turning from one heading to the other (and looking around if
  // asked) for at least pause_s; returns when it ends.
  double add_stand(double t, double phase, const Eigen::Vector2d& at, double from, double to,
                   double pause_s, bool look);
  struct BodyState {
    Eigen::Vector2d position;
    double heading;
    double speed;
    double gait_phase;   // rad, 2π per step
    double gait_weight;  // 0 standing .. 1 at cruise speed
    double step_scale;   // this leg's step length / nominal step length
    double look_yaw;
  };
  struct Leg {
    double start_s;
    SmoothPath path;
    SpeedProfile profile;
    double phase0;
    double step_length_m;
  };
  struct Stand {
    double start_s;
    double end_s;
    Eigen::Vector2d position;
    double heading0;
    double heading1;
    double turn_s;
    double phase;
    bool look_around;
  };
  BodyState body(double t) const;
  double free_head(int axis, double t) const;

  WalkerOptions options_;
  double start_time_s_;
  double end_time_s_ = 0.0;
  double path_length_m_ = 0.0;
  double nominal_step_m_;
  std::vector<Leg> legs_;
  std::vector<Stand> stands_;
  // Free head motion: three sinusoids per axis (yaw, pitch, roll).
  std::array<std::array<double, 3>, 3> head_frequency_hz_{};
  std::array<std::array<double, 3>, 3> head_phase_rad_{};
};

}  // namespace laserslam
