# Options of `laserslam slam` with their defaults (docs/slam.md; GMapping's names in brackets).
# Override one with --set key=value, e.g. --set slam.particles=50
method: graph                         # graph: submaps + loop closure | filter: particle filter
slam:
  particles: 30                       # [particles]
  resample_threshold: 0.5             # [resampleThreshold] resample when N_eff < this · N
  seed: 1                             # every random draw derives from it
  threads: 0                          # 0 = all cores; never changes a result
  motion_source: odometry             # odometry | none (constant velocity + scan matching)
  tracking_linear_window_m: 0         # correlative search around the odometry prediction
  tracking_angular_window_rad: 0.3
  no_odometry_linear_window_m: 0.3    # ... and without odometry
  no_odometry_angular_window_rad: 0.35
  refine_between_updates: true        # false: scans between updates at update pose + odometry
  grid:
    resolution_m: 0.05                # [delta]
  range_data:
    max_usable_range_m: 30            # [maxUrange]
    no_return_clear_distance_m: 5     # no-return beams clear free space this far
  sensor_model:
    hit_probability: 0.7
    miss_probability: 0.4
    min_probability: 0.12
    max_probability: 0.97
    hit_clearance_m: 0
  distance_field:
    max_distance_m: 0.5               # the likelihood field is kept this far from obstacles
    occupied_probability: 0.6         # cells at or above: obstacles for matching
    free_probability: 0.45
  points:
    max_range_m: 30                   # [maxRange] beams used for matching
    min_spacing_m: 0.1                # thinning of end points (GMapping: every [lskip]-th beam)
  matcher:
    sigma_m: 0.05                     # [sigma]
    outlier_weight: 0.1
    coarse_sigma_factor: 3
    max_iterations: 15                # [iterations]
    search_linear_window_m: 0
    search_angular_window_rad: 0
    degeneracy_ratio: 0.01            # directions below this share of information: degenerate
    min_points: 10
  motion:
    translation_per_translation: 0.1          # [srr]
    translation_per_rotation_m_per_rad: 0.1   # [str] (as GMapping's code uses it)
    rotation_per_translation_rad_per_m: 0.2   # [srt] (idem)
    rotation_per_rotation: 0.2                # [stt]
    lateral_fraction: 0.3
    min_translation_sigma_m: 0.002
    min_rotation_sigma_rad: 0.002
  update:
    linear_update_m: 1.0              # [linearUpdate]
    angular_update_rad: 0.5           # [angularUpdate]
    temporal_update_s: 0              # [temporalUpdate] <= 0 disables
    every_nth_scan: 0                 # 0 disables
  proposal:
    improved: true                    # false: classic motion-model proposal
    likelihood_gain: 0.2              # tempering of the scan likelihood [~ 1/ogain]
    lattice_spread: 1.732050808
    min_match_score: 0.1              # below: fall back to the classic proposal
local_slam:                           # the graph method's front end (scan-to-submap matching)
  node_policy:
    linear_update_m: 0.4              # a scan becomes a node after this much path
    angular_update_rad: 0.2           # ... or turn
  submaps:
    nodes_per_submap: 30
  min_match_score: 0.15
  second_hypothesis: true             # also match from constant velocity when odometry disagrees
  second_hypothesis_window_share: 0.5 # ... by more than this share of the search window
  second_hypothesis_min_gain: 0.3     # ... and keep it when it scores this much more
back_end_enabled: true                # filter method: run the graph back end behind the filter
back_end:                             # loop closure and the pose graph (docs/slam.md)
  optimize_every_n_nodes: 25          # solved in the background every K nodes, and at the end
  background: true
  intra_submap_loss: dcs              # none | huber | cauchy | dcs
  intra_submap_loss_scale: 5
  threads: 0
  loop_closure:
    enabled: true
    max_candidate_distance_m: 15      # submaps searched: a member node within this of the node
    max_candidates_per_node: 3
    local_window_nodes: 30            # the front end's own neighbourhood, not searched
    linear_window_floor_m: 1          # search window: floor + share of the path since last tied
    linear_window_per_m: 0.03
    angular_window_floor_rad: 0.2
    angular_window_per_m: 0.004
    min_search_score: 0.35
    min_match_score: 0.35
    ambiguity_ratio: 0.9              # another pose scoring this close: ambiguous, dropped
    corroborating_matches: 2          # a large correction needs this many others agreeing
    information_scale: 0.1
    loss: dcs                         # none | huber | cauchy | dcs
    loss_scale: 3
refinement:                           # scan-to-map refinement after the estimate (no GMapping equivalent)
  enabled: true
  passes: 2
  matching_information_scale: 0.1
  min_match_score: 0.3
  translation_sigma_per_m: 0.05
  rotation_sigma_per_rad: 0.5
  rotation_sigma_per_m: 0.1
  translation_sigma_floor_m: 0.002
  rotation_sigma_floor_rad: 0.002
map_export:
  occupied_probability: 0.65
  free_probability: 0.45
  margin_cells: 10
laser_sensor: ""                      # FLASER, RLASER, a ROS topic; "" = the first one seen
