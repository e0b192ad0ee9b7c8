# The helmet paper's settings (`laserslam headslam --preset paper`; docs/helmet.md):
# GMapping with 100 particles, a new observation every 5 scans or after a rotation above
# 0.5 rad, GMapping's matcher (sigma 0.05) and motion model (srr 0.1, srt 0.2, str 0.1,
# stt 0.2), no-return beams carry no information, step detection at a fixed 1.35 m/s.
# Every option with its value; override one with --set key=value, e.g. --set slam.particles=30
odometry: step
step:
  mode: fixed_speed
  walking_speed_mps: 1.35
  weinberg_k: 0.5
  first_step_fraction: 0.5
  detector:
    gravity_mps2: 9.81
    walking_threshold_mps2: 1
    window_s: 0.6
    step_peak_mps2: 1
    min_step_interval_s: 0.3
ideal_noise:
  x_cm: 0
  y_cm: 0
  theta_deg: 0
  seed: 1
projection:
  laser_height_m: 1.7
  floor_margin_m: 0.15
  ceiling_height_m: 2.6
  ceiling_margin_m: 0.15
  mounting_roll_rad: 0
  mounting_pitch_rad: 0
  mounting_yaw_rad: 0
project_attitude: true
max_imu_gap_s: 0.1
skip_scans_without_imu: false
start_at_truth: true
start_x_m: 0
start_y_m: 0
start_theta_rad: 0
laser_sensor: ""
slam:
  particles: 100
  resample_threshold: 0.5
  seed: 1
  threads: 0
  motion_source: odometry
  tracking_linear_window_m: 0
  tracking_angular_window_rad: 0.3
  no_odometry_linear_window_m: 0.3
  no_odometry_angular_window_rad: 0.35
  refine_between_updates: false
  match_observed_only: false
  grid:
    resolution_m: 0.05
  range_data:
    max_usable_range_m: 4
    no_return_clear_distance_m: 0
  sensor_model:
    hit_probability: 0.7
    miss_probability: 0.4
    min_probability: 0.12
    max_probability: 0.97
    hit_clearance_m: 0
  distance_field:
    max_distance_m: 0.5
    occupied_probability: 0.6
    free_probability: 0.45
  points:
    max_range_m: 4
    min_spacing_m: 0
  matcher:
    sigma_m: 0.05
    outlier_weight: 0.1
    coarse_sigma_factor: 3
    max_iterations: 15
    search_linear_window_m: 0
    search_angular_window_rad: 0
    degeneracy_ratio: 0
    min_points: 10
  motion:
    translation_per_translation: 0.1
    translation_per_rotation_m_per_rad: 0.1
    rotation_per_translation_rad_per_m: 0.2
    rotation_per_rotation: 0.2
    lateral_fraction: 0.3
    min_translation_sigma_m: 0.002
    min_rotation_sigma_rad: 0.002
  update:
    linear_update_m: 0
    angular_update_rad: 0.5
    temporal_update_s: 0
    every_nth_scan: 5
  proposal:
    improved: true
    likelihood_gain: 0.2
    lattice_spread: 1.7320508075688772
    min_match_score: 0.1
map_export:
  occupied_probability: 0.65
  free_probability: 0.45
  margin_cells: 10
