#include "laserslam/devices/lms1xx_driver.h"

#include <algorithm>

#include "laserslam/common/seconds_text.h"
#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

std::string describe(std::span<const std::uint8_t> payload) {
  std::string text;
  for (const std::uint8_t byte : payload.first(std::min<std::size_t>(payload.size(), 40))) {
    text += (byte >= 0x20 && byte < 0x7F) ? static_cast<char>(byte) : '.';
  }
  return text;
}

}  // namespace

Lms1xxDriver::Lms1xxDriver(StreamFactory connect, DeviceOptions options, std::string name)
    : connect_(std::move(connect)),
      options_(options),
      format_(options_.lms1xx.format),
      name_(std::move(name)) {}

void Lms1xxDriver::send(const std::vector<std::uint8_t>& payload) {
  stream_->write_all(encode_cola_frame(format_, payload), options_.answer_timeout_s);
}

std::optional<std::vector<std::uint8_t>> Lms1xxDriver::transact(
    const std::vector<std::uint8_t>& request, double timeout_s, std::string* refusal) {
  const ColaHeader asked = parse_cola_header(request, format_);
  const std::string expected = cola_answer_type(asked.type);
  send(request);
  const double deadline = steady_seconds() + timeout_s;
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) {
      throw DeviceError(name_ + ": no answer to '" + asked.type + " " + asked.name + "' within " +
                        seconds_text(timeout_s));
    }
    const auto payload = cola_frame_payload(format_, *frame);
    const ColaHeader header = parse_cola_header(payload, format_);
    if (header.type == "sFA") {
      if (refusal) {
        *refusal = "'" + asked.type + " " + asked.name + "' refused: sFA " + header.name + " (" +
                   cola_error_text(std::stoi(header.name == "?" ? "6" : header.name)) + ")";
      }
      return std::nullopt;
    }
    if (header.type == expected && header.name == asked.name) {
      return std::vector<std::uint8_t>(payload.begin(), payload.end());
    }
    // Scans of an earlier session, events (sSN LIDoutputstate): not the answer.
  }
}

std::vector<std::uint8_t> Lms1xxDriver::require_answer(const std::vector<std::uint8_t>& request) {
  std::string refusal;
  auto answer = transact(request, options_.answer_timeout_s, &refusal);
  if (!answer) throw ProtocolError(name_ + ": " + refusal);
  return *answer;
}

void Lms1xxDriver::read_optional_state() {
  // Reads that only inform: a device that does not know them says sFA, and we go on.
  std::string refusal;
  if (auto answer = transact(cola_request(format_, "sRN", "FirmwareVersion"),
                             options_.answer_timeout_s, &refusal)) {
    info_.firmware = parse_firmware_answer(*answer, format_);
  } else {
    warn(refusal);
  }
  if (auto answer = transact(cola_request(format_, "sRN", "SCdevicestate"),
                             options_.answer_timeout_s, &refusal)) {
    static constexpr const char* kStates[] = {"busy", "ready", "error"};
    const int state = parse_status_answer(*answer, format_);
    info_.details["device_state"] =
        state >= 0 && state <= 2 ? kStates[state] : std::to_string(state);
  } else {
    warn(refusal);
  }
  if (auto answer = transact(cola_request(format_, "sRN", "LMPoutputRange"),
                             options_.answer_timeout_s, &refusal)) {
    const ColaOutputRange range = parse_output_range_answer(*answer, format_);
    // In SICK's angles, 1/10000 deg as the device sent them.
    info_.details["output_start_angle_1e4deg"] = std::to_string(range.start_angle_1e4deg);
    info_.details["output_stop_angle_1e4deg"] = std::to_string(range.stop_angle_1e4deg);
    info_.details["output_angular_step_1e4deg"] = std::to_string(range.angular_step_1e4deg);
  } else {
    warn(refusal);
  }
}

void Lms1xxDriver::start() {
  stream_ = connect_();
  reader_ = std::make_unique<TelegramReader>(*stream_, cola_frame_finder(format_));
  reader_->set_problem_callback([this](const std::string& problem) { warn(problem); });
  clock_.reset();
  scan_time_.reset();
  send_time_.reset();
  poll_pending_ = false;
  info_ = DeviceInfo{};
  info_.model = "SICK LMS1xx";
  const auto login = require_answer(
      cola_login_request(format_, options_.lms1xx.user_level, options_.lms1xx.password_hash));
  if (parse_status_answer(login, format_) != 1) {
    throw ProtocolError(name_ + ": log-in refused (SetAccessMode answered " + describe(login) +
                        ")");
  }
  read_optional_state();
  if (parse_status_answer(require_answer(cola_request(format_, "sMN", "LMCstartmeas")), format_) !=
      0) {
    throw ProtocolError(name_ + ": LMCstartmeas refused");
  }
  require_answer(cola_request(format_, "sMN", "Run"));  // log out, back to measurement
  if (!options_.lms1xx.poll) require_answer(cola_scandata_events_request(format_, true));
}

LaserScan Lms1xxDriver::to_scan(const LmdScanData& telegram, double arrival_s) {
  LaserScan scan =
      laser_scan_from_lmd(telegram, {options_.lms1xx.range_min_m, options_.lms1xx.range_max_m});
  scan.sensor = "lms1xx";
  const double scan_s =
      static_cast<double>(scan_time_.unwrap(telegram.time_since_startup_us)) / 1e6;
  const double sent_s =
      static_cast<double>(send_time_.unwrap(telegram.time_of_transmission_us)) / 1e6;
  if (options_.clock == ScanClock::kDevice) {
    scan.timestamp_s = scan_s;
  } else {
    clock_.observe(sent_s, arrival_s);
    scan.timestamp_s = clock_.to_host(scan_s);
  }
  if (telegram.scan_frequency_1e2hz > 0) scan_period_s_ = 100.0 / telegram.scan_frequency_1e2hz;
  return scan;
}

std::optional<LaserScan> Lms1xxDriver::next_scan(double timeout_s) {
  if (options_.lms1xx.poll && !poll_pending_) {
    send(cola_request(format_, "sRN", "LMDscandata"));
    poll_pending_ = true;
  }
  const double deadline = steady_seconds() + timeout_s;
  for (;;) {
    const double left = deadline - steady_seconds();
    auto frame = left > 0.0 ? reader_->next(left) : std::nullopt;
    if (!frame) return std::nullopt;
    const auto payload = cola_frame_payload(format_, *frame);
    const ColaHeader header = parse_cola_header(payload, format_);
    if (header.name != "LMDscandata" || (header.type != "sSN" && header.type != "sRA")) continue;
    try {
      last_telegram_ = parse_lmd_scandata(payload, format_);
    } catch (const ProtocolError& error) {
      warn(std::string("dropped a malformed LMDscandata: ") + error.what());
      continue;
    }
    poll_pending_ = false;
    last_arrival_s_ = host_seconds() - (steady_seconds() - reader_->last_frame_time_s());
    return to_scan(*last_telegram_, last_arrival_s_);
  }
}

void Lms1xxDriver::stop() noexcept {
  if (!stream_) return;
  // A device that never sent a telegram in this session (a start that timed out) has nothing
  // to stop and would only cost the four time-outs below.
  if (!reader_ || reader_->statistics().frames == 0) {
    reader_.reset();
    stream_.reset();
    return;
  }
  constexpr double kTimeout = 0.3;  // best effort: the link may be gone
  const auto attempt = [&](const std::vector<std::uint8_t>& request) {
    try {
      transact(request, kTimeout, nullptr);
    } catch (const std::exception&) {
      // No answer, or the link is gone: the next step is still worth a try.
    }
  };
  if (!options_.lms1xx.poll) attempt(cola_scandata_events_request(format_, false));
  attempt(cola_login_request(format_, options_.lms1xx.user_level, options_.lms1xx.password_hash));
  attempt(cola_request(format_, "sMN", "LMCstopmeas"));
  attempt(cola_request(format_, "sMN", "Run"));  // log out
  reader_.reset();
  stream_.reset();
}

}  // namespace laserslam
