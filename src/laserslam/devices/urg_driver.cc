#include "laserslam/devices/urg_driver.h"

#include <charconv>
#include <numbers>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

int field_number(const std::map<std::string, std::string>& fields, const std::string& key,
                 int fallback) {
  const auto found = fields.find(key);
  if (found == fields.end()) return fallback;
  int value = fallback;
  const std::string& text = found->second;
  std::size_t start = 0;
  while (start < text.size() && text[start] == ' ') ++start;
  std::from_chars(text.data() + start, text.data() + text.size(), value);
  return value;
}

std::string scip_request_line(const std::string& command) { return command + "\n"; }

}  // namespace

UrgParameters parse_urg_parameters(const ScipMessage& pp_answer) {
  const auto fields = scip_fields(pp_answer);
  UrgParameters p;
  if (const auto model = fields.find("MODL"); model != fields.end()) p.model = model->second;
  p.min_range_mm = field_number(fields, "DMIN", p.min_range_mm);
  p.max_range_mm = field_number(fields, "DMAX", p.max_range_mm);
  p.steps_per_revolution = field_number(fields, "ARES", p.steps_per_revolution);
  p.first_step = field_number(fields, "AMIN", p.first_step);
  p.last_step = field_number(fields, "AMAX", p.last_step);
  p.front_step = field_number(fields, "AFRT", p.front_step);
  p.motor_rpm = field_number(fields, "SCAN", p.motor_rpm);
  if (p.steps_per_revolution <= 0 || p.last_step < p.first_step || p.motor_rpm <= 0) {
    throw ProtocolError("PP: implausible sensor parameters");
  }
  return p;
}

UrgDriver::UrgDriver(StreamFactory connect, DeviceOptions options, std::string name)
    : connect_(std::move(connect)), options_(options), name_(std::move(name)) {}

ScipMessage UrgDriver::transact(const std::string& command, double timeout_s) {
  const std::string request = scip_request_line(command);
  stream_->write_all({reinterpret_cast<const std::uint8_t*>(request.data()), request.size()},
                     timeout_s);
  const double deadline = steady_seconds() + timeout_s;
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) throw DeviceError(name_ + ": no answer to '" + command + "'");
    ScipMessage message;
    try {
      message = parse_scip_message(*frame);
    } catch (const ProtocolError& error) {
      warn(std::string("dropped an answer: ") + error.what());
      continue;
    }
    if (message.echo == command) return message;
    // Scans of an MD still running (until our QT is answered), or stale answers.
  }
}

void UrgDriver::synchronise_time() {
  // §8.6: in adjust mode the sensor answers TM1 with its time; the host time half-way through
  // the exchange is the best match for it.
  if (transact("TM0", options_.answer_timeout_s).status != "00") {
    warn("TM0 refused: time stamps are mapped from the scans alone");
    return;
  }
  for (int i = 0; i < 3; ++i) {
    const double sent = host_seconds();
    const ScipMessage answer = transact("TM1", options_.answer_timeout_s);
    const double received = host_seconds();
    if (answer.status != "00" || answer.data_lines.empty()) break;
    const double device_s = stamp_.unwrap(decode_scip_value(answer.data_lines[0])) / 1000.0;
    clock_.observe(device_s, 0.5 * (sent + received));
  }
  transact("TM2", options_.answer_timeout_s);
}

void UrgDriver::start() {
  stream_ = connect_();
  reader_ = std::make_unique<TelegramReader>(*stream_, find_scip_message);
  reader_->set_problem_callback([this](const std::string& problem) { warn(problem); });
  clock_.reset();
  stamp_.reset();
  info_ = DeviceInfo{};
  transact("QT", options_.answer_timeout_s);
  // §2: "0" when switched, an error status when it already speaks SCIP 2.0 (UST): both fine.
  transact("SCIP2.0", options_.answer_timeout_s);
  const ScipMessage version = transact("VV", options_.answer_timeout_s);
  if (version.status != "00") throw ProtocolError(name_ + ": VV answered " + version.status);
  const auto fields = scip_fields(version);
  const auto get = [&fields](const char* key) {
    const auto found = fields.find(key);
    return found == fields.end() ? std::string() : found->second;
  };
  info_.model = get("PROD");
  info_.firmware = get("FIRM");
  info_.serial = get("SERI");
  info_.details["protocol"] = get("PROT");
  const ScipMessage pp = transact("PP", options_.answer_timeout_s);
  if (pp.status != "00") throw ProtocolError(name_ + ": PP answered " + pp.status);
  parameters_ = parse_urg_parameters(pp);
  scan_period_s_ = 60.0 / parameters_.motor_rpm;
  const ScipMessage status = transact("II", options_.answer_timeout_s);
  if (status.status == "00") {
    for (const auto& [key, value] : scip_fields(status)) info_.details[key] = value;
  } else {
    warn("II answered " + status.status);
  }
  if (options_.urg.sync_time) synchronise_time();
  const std::string laser = transact("BM", options_.answer_timeout_s).status;
  if (laser != "00" && laser != "02")
    throw ProtocolError(name_ + ": BM (laser on) answered " + laser);
  ScipScanRequest request;
  request.three_char = options_.urg.three_char;
  request.first_step = parameters_.first_step;
  request.last_step = parameters_.last_step;
  request.cluster = options_.urg.cluster;
  const ScipMessage ack = transact(encode_scip_scan_request(request), options_.answer_timeout_s);
  if (ack.status != "00") throw ProtocolError(name_ + ": MD answered " + ack.status);
}

LaserScan UrgDriver::to_scan(const ScipScan& scan, double arrival_s) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double step_rad = kTwoPi / parameters_.steps_per_revolution;
  LaserScan out;
  out.sensor = "urg";
  const int cluster = std::max(1, scan.request.cluster);
  // §5: step AFRT looks straight ahead; steps count counter-clockwise. A cluster's value belongs
  // to its middle.
  out.angle_min_rad =
      (scan.request.first_step - parameters_.front_step + 0.5 * (cluster - 1)) * step_rad;
  out.angle_increment_rad = cluster * step_rad;
  out.range_min_m = parameters_.min_range_mm / 1000.0;
  out.range_max_m = parameters_.max_range_mm / 1000.0;
  out.ranges_m.reserve(scan.ranges_mm.size());
  for (const std::uint32_t range : scan.ranges_mm) {
    // Values below DMIN are error codes (no echo, too near, ...): no-returns.
    out.ranges_m.push_back(static_cast<int>(range) < parameters_.min_range_mm
                               ? 0.0f
                               : static_cast<float>(range / 1000.0));
  }
  const double device_s = stamp_.unwrap(scan.timestamp_ms) / 1000.0;
  if (options_.clock == ScanClock::kDevice) {
    out.timestamp_s = device_s;
  } else {
    // The scan goes out after its sweep: arrival ~ stamp + one period (+ transfer delay).
    clock_.observe(device_s + scan_period_s_, arrival_s);
    out.timestamp_s = clock_.to_host(device_s);
  }
  return out;
}

std::optional<LaserScan> UrgDriver::next_scan(double timeout_s) {
  const double deadline = steady_seconds() + timeout_s;
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) return std::nullopt;
    try {
      const ScipMessage message = parse_scip_message(*frame);
      if (message.status != "99") {
        if (message.echo.rfind("MD", 0) == 0 || message.echo.rfind("MS", 0) == 0) {
          if (message.status != "00") {
            throw DeviceError(name_ + ": scan output stopped with status " + message.status);
          }
        }
        continue;
      }
      const ScipScan scan = parse_scip_scan(message);
      last_arrival_s_ = host_seconds() - (steady_seconds() - reader_->last_frame_time_s());
      return to_scan(scan, last_arrival_s_);
    } catch (const ProtocolError& error) {
      warn(std::string("dropped a scan: ") + error.what());
    }
  }
}

void UrgDriver::stop() noexcept {
  if (!stream_) return;
  try {
    transact("QT", 0.3);
  } catch (const std::exception&) {
    // Best effort.
  }
  reader_.reset();
  stream_.reset();
}

}  // namespace laserslam
