#include "laserslam/devices/urg_emulator.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "laserslam/devices/device_error.h"
#include "laserslam/devices/scan_resampling.h"

namespace laserslam {
namespace {

constexpr std::uint32_t kNoEchoCode = 1;  // values below DMIN are error codes

std::string text_of(std::span<const std::uint8_t> bytes) {
  std::string line(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

std::string message(const std::string& echo, const std::string& status,
                    std::vector<std::string> lines = {}, bool fields = false) {
  return encode_scip_message({echo, status, std::move(lines)}, fields);
}

}  // namespace

UrgEmulatorOptions UrgEmulator::urg_04lx() {
  UrgEmulatorOptions o;
  o.parameters.model = "URG-04LX(Hokuyo Automatic Co.,Ltd.)";
  return o;
}

UrgEmulatorOptions UrgEmulator::ust_10lx() {
  UrgEmulatorOptions o;
  o.parameters = {"UST-10LX", 20, 30000, 1440, 0, 1080, 540, 2400};
  o.product = "Hokuyo UST-10LX";
  o.firmware = "1.0.0";
  o.serial = "H1234567";
  return o;
}

UrgEmulator::UrgEmulator(UrgEmulatorOptions options) : options_(std::move(options)) {}

FrameMatch UrgEmulator::find_request(std::span<const std::uint8_t> bytes) const {
  // A command is one line ending in LF or CR (§7); empty lines between are skipped.
  FrameMatch match;
  std::size_t start = 0;
  while (start < bytes.size() && (bytes[start] == '\n' || bytes[start] == '\r')) ++start;
  match.skipped = start;
  for (std::size_t i = start; i < bytes.size(); ++i) {
    if (bytes[i] == '\n' || bytes[i] == '\r') {
      match.status = FrameMatch::Status::kFrame;
      match.length = i + 1 - start;
      return match;
    }
  }
  return match;
}

void UrgEmulator::new_session() {
  streaming_ = false;
  time_adjust_ = false;
}

std::uint32_t UrgEmulator::device_clock_ms(double device_s) const {
  return (options_.clock_start_ms + static_cast<std::uint32_t>(std::llround(device_s * 1000.0))) &
         0xFFFFFF;
}

void UrgEmulator::set_latest_scan(const LaserScan& scan, double device_s) {
  latest_ = scan;
  latest_device_s_ = device_s;
  now_device_s_ = device_s;
}

bool UrgEmulator::is_poll(std::span<const std::uint8_t> request) const {
  const std::string line = text_of(request);
  return line.rfind("GD", 0) == 0 || line.rfind("GS", 0) == 0 || line.rfind("TM1", 0) == 0;
}

std::vector<std::uint32_t> UrgEmulator::step_ranges(const LaserScan& scan,
                                                    const ScipScanRequest& request) const {
  const UrgParameters& p = options_.parameters;
  const double step_rad = 2.0 * std::numbers::pi / p.steps_per_revolution;
  std::vector<std::uint32_t> ranges;
  for (int first = request.first_step; first <= request.last_step; first += request.cluster) {
    // A cluster reports the nearest valid reading of its steps.
    std::uint32_t value = 0;
    for (int step = first; step < first + request.cluster && step <= request.last_step; ++step) {
      const long beam = nearest_beam(scan, (step - p.front_step) * step_rad);
      if (beam < 0 || !scan.is_hit(static_cast<std::size_t>(beam))) continue;
      const auto mm = static_cast<std::uint32_t>(
          std::lround(scan.ranges_m[static_cast<std::size_t>(beam)] * 1000.0));
      if (static_cast<int>(mm) < p.min_range_mm || static_cast<int>(mm) > p.max_range_mm) continue;
      if (value == 0 || mm < value) value = mm;
    }
    ranges.push_back(value == 0 ? kNoEchoCode : value);
  }
  return ranges;
}

std::string UrgEmulator::time_answer(const std::string& line) {
  const char code = line.size() > 2 ? line[2] : '?';
  if (code == '0') {
    const bool was = time_adjust_;
    time_adjust_ = true;
    laser_on_ = false;
    return message(line, was ? "02" : "00");
  }
  if (code == '2') {
    const bool was = time_adjust_;
    time_adjust_ = false;
    return message(line, was ? "00" : "03");
  }
  if (code == '1') {
    if (!time_adjust_) return message(line, "04");
    return message(line, "00", {encode_scip_value(device_clock_ms(now_device_s_), 4)});
  }
  return message(line, "01");
}

std::string UrgEmulator::scan_answer(const std::string& line) {
  ScipScanRequest request;
  try {
    request = parse_scip_scan_request(line);
  } catch (const ProtocolError&) {
    return message(line, "01");
  }
  const UrgParameters& p = options_.parameters;
  if (request.last_step > p.last_step || request.first_step < p.first_step) {
    return message(line, "04");
  }
  if (request.cluster < 1) request.cluster = 1;
  if (!request.continuous) {
    if (!latest_) return message(line, "10");
    std::vector<std::string> lines = encode_scip_scan_data(
        device_clock_ms(latest_device_s_), step_ranges(*latest_, request), request.three_char);
    return message(line, "00", std::move(lines));
  }
  laser_on_ = true;
  streaming_ = true;
  stream_request_ = request;
  remaining_scans_ = request.scans;
  skipped_ = 0;
  return message(line, "00");
}

std::string UrgEmulator::answer_line(const std::string& line) {
  const std::string command = line.substr(0, std::min<std::size_t>(2, line.size()));
  if (options_.unknown_commands.count(command) || options_.unknown_commands.count(line)) {
    return message(line, "0E");
  }
  if (line == "SCIP2.0") return encode_scip_message({line, "0", {}}, false, false);
  if (command == "VV") {
    return message(line, "00",
                   {"VEND:" + options_.vendor, "PROD:" + options_.product,
                    "FIRM:" + options_.firmware, "PROT:SCIP 2.0", "SERI:" + options_.serial},
                   true);
  }
  const UrgParameters& p = options_.parameters;
  if (command == "PP") {
    return message(
        line, "00",
        {"MODL:" + p.model, "DMIN:" + std::to_string(p.min_range_mm),
         "DMAX:" + std::to_string(p.max_range_mm), "ARES:" + std::to_string(p.steps_per_revolution),
         "AMIN:" + std::to_string(p.first_step), "AMAX:" + std::to_string(p.last_step),
         "AFRT:" + std::to_string(p.front_step), "SCAN:" + std::to_string(p.motor_rpm)},
        true);
  }
  if (command == "II") {
    char time[16];
    std::snprintf(time, sizeof(time), "%06X", device_clock_ms(now_device_s_));
    return message(line, "00",
                   {"MODL:" + p.model, std::string("LASR:") + (laser_on_ ? "ON" : "OFF"),
                    "SCSP:Initial(" + std::to_string(p.motor_rpm) + "[rpm])",
                    std::string("MESM:") + (streaming_ ? "Measuring" : "IDLE"), "SBPS:19200[bps]",
                    std::string("TIME:") + time, "STAT:Sensor works well."},
                   true);
  }
  if (command == "BM") {
    const bool was = laser_on_;
    laser_on_ = true;
    return message(line, was ? "02" : "00");
  }
  if (command == "QT" || command == "RS") {
    laser_on_ = false;
    streaming_ = false;
    return message(line, "00");
  }
  if (command == "TM") return time_answer(line);
  if (command == "MD" || command == "MS" || command == "GD" || command == "GS") {
    return scan_answer(line);
  }
  return message(line, "0E");
}

std::vector<std::uint8_t> UrgEmulator::answer(std::span<const std::uint8_t> request) {
  const std::string text = answer_line(text_of(request));
  return {text.begin(), text.end()};
}

std::vector<std::uint8_t> UrgEmulator::scan_telegram(const LaserScan& scan, double device_s) {
  set_latest_scan(scan, device_s);
  ScipScanRequest echo = stream_request_;
  if (stream_request_.scans > 0) {
    echo.scans = --remaining_scans_;
    if (remaining_scans_ <= 0) streaming_ = false;
  }
  const std::string text =
      message(encode_scip_scan_request(echo), "99",
              encode_scip_scan_data(device_clock_ms(device_s), step_ranges(scan, stream_request_),
                                    stream_request_.three_char));
  return {text.begin(), text.end()};
}

void UrgEmulator::corrupt(std::vector<std::uint8_t>& telegram) const {
  // The sum of the last data block (the byte before its LF and the closing LF).
  if (telegram.size() > 3) telegram[telegram.size() - 3] ^= 0x01;
}

std::vector<std::uint8_t> UrgEmulator::garbage() const {
  const std::string noise = "#?noise\n\n";
  return {noise.begin(), noise.end()};
}

}  // namespace laserslam
