# Options of `laserslam eval` with their defaults (docs/eval.md). Override one with
# --set key=value, e.g. --set relations.lookup.timestamp_tolerance_s=0.001
trajectory:            # the estimated trajectory
  log_pose: logged     # logged | odometry: which pose of a log's scans (TUM files: ignored)
  scan_sensor: ""      # scans of this sensor give the poses; "" = the first scan's sensor
  log:
    carmen:
      skip_bad_lines: false
reference:             # the reference trajectory of the absolute trajectory error
  log_pose: logged
  scan_sensor: ""
relations:
  lookup:
    timestamp_tolerance_s: 0.0001   # a pose matches a relation's stamp within this
    interpolate: false              # true: interpolate stamps with no matching pose
    max_interpolation_gap_s: 0.5    # ... between neighbours at most this far apart
  skip_missing: false               # true: skip and count relations with unmatched stamps
  error_frame: reference            # reference (Kuemmerle et al. 2009) | estimate (Cartographer)
ate:
  lookup:
    timestamp_tolerance_s: 0.0001
    interpolate: false
    max_interpolation_gap_s: 0.5
  require_all: false                # true: every reference pose must have an estimated pose
