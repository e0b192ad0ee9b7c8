#pragma once

// The CoLa commands the LMS1xx driver and emulator exchange (Telegram Listing 8014631):
// 4.1 "Log in" (sMN SetAccessMode), "Read firmware version" (sRN FirmwareVersion), "Read device
// state" (sRN SCdevicestate), "Read output range" (sRN LMPoutputRange), 4.2.6 "Start
// measurement" (sMN LMCstartmeas), 4.2.7 "Stop measurement" (sMN LMCstopmeas), "Log out"
// (sMN Run), "Measured value output" (sRN / sEN LMDscandata). Errors come as sFA with a code.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "laserslam/devices/cola_telegram.h"

namespace laserslam {

// The first two words of a telegram and where its data starts.
struct ColaHeader {
  std::string type;  // sRN, sRA, sSN, sFA, ...
  std::string name;  // FirmwareVersion; for sFA the error code as text
};

// Reads "<type> <name>"; for "sFA <code>" the code becomes the name. Throws ProtocolError.
ColaHeader parse_cola_header(std::span<const std::uint8_t> payload, ColaFormat format);
// The answer type a request gets: sRN -> sRA, sWN -> sWA, sMN -> sAN, sEN -> sEA.
std::string cola_answer_type(const std::string& request_type);
// SICK's text for an sFA error code (the listing's "Error messages" table).
std::string cola_error_text(int code);

// Payloads of the requests.
std::vector<std::uint8_t> cola_login_request(ColaFormat format, int user_level,
                                             std::uint32_t password_hash);
std::vector<std::uint8_t> cola_request(ColaFormat format, const std::string& type,
                                       const std::string& name);
std::vector<std::uint8_t> cola_scandata_events_request(ColaFormat format, bool enable);

// LMPoutputRange: the configured output sector.
struct ColaOutputRange {
  std::uint32_t angular_step_1e4deg = 0;
  std::int32_t start_angle_1e4deg = 0;
  std::int32_t stop_angle_1e4deg = 0;
};
ColaOutputRange parse_output_range_answer(std::span<const std::uint8_t> payload, ColaFormat format);
std::string parse_firmware_answer(std::span<const std::uint8_t> payload, ColaFormat format);
// The status value after the name of an answer (SetAccessMode 1 = ok, LMCstartmeas 0 = ok,
// SCdevicestate 0 busy / 1 ready / 2 error, sEA LMDscandata 1 = on).
int parse_status_answer(std::span<const std::uint8_t> payload, ColaFormat format);

}  // namespace laserslam

namespace laserslam {
// "sFA <code>": the answer to a request the device refuses or does not know.
std::vector<std::uint8_t> cola_error_answer(ColaFormat format, std::uint16_t code);
}  // namespace laserslam
