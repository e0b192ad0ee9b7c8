#include "laserslam/devices/device_options.h"

#include <cmath>

#include "laserslam/common/validate.h"

namespace laserslam {

void ReconnectOptions::validate() const {
  require_positive(initial_delay_s, "initial_delay_s");
  require(max_delay_s >= initial_delay_s, "max_delay_s", "must be >= initial_delay_s");
  require_non_negative(max_attempts, "max_attempts");
  require_positive(stall_timeout_s, "stall_timeout_s");
}

void Lms1xxOptions::validate() const {
  require_in_range(user_level, 0, 4, "user_level");
  require_non_negative(range_min_m, "range_min_m");
  require(range_max_m > range_min_m, "range_max_m", "must be > range_min_m");
}

void Lms200Options::validate() const {
  const auto rate_ok = [](int b) { return b == 9600 || b == 19200 || b == 38400 || b == 500000; };
  require(rate_ok(baud), "baud", "must be 9600, 19200, 38400 or 500000");
  require(rate_ok(initial_baud), "initial_baud", "must be 9600, 19200, 38400 or 500000");
  require_in_range(address, 0, 255, "address");
  require(angle_deg == 100 || angle_deg == 180, "angle_deg", "must be 100 or 180");
  const bool resolution_ok = resolution_deg == 1.0 || resolution_deg == 0.5 ||
                             (resolution_deg == 0.25 && angle_deg == 100);
  require(resolution_ok, "resolution_deg", "must be 1 or 0.5 (0.25 with angle_deg 100)");
}

void UrgOptions::validate() const {
  require_positive(baud, "baud");
  require_in_range(cluster, 1, 99, "cluster");
}

void DeviceOptions::validate() const {
  require_positive(connect_timeout_s, "connect_timeout_s");
  require_positive(answer_timeout_s, "answer_timeout_s");
  validate_nested(reconnect, "reconnect");
  validate_nested(lms1xx, "lms1xx");
  validate_nested(lms200, "lms200");
  validate_nested(urg, "urg");
}

}  // namespace laserslam
