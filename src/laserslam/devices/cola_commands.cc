#include "laserslam/devices/cola_commands.h"

#include <array>

#include "laserslam/devices/device_error.h"

namespace laserslam {

ColaHeader parse_cola_header(std::span<const std::uint8_t> payload, ColaFormat format) {
  ColaReader reader(payload, format);
  ColaHeader header;
  header.type = reader.word();
  if (header.type == "sFA") {
    // "sFA <code>": the code as a number token (ASCII) or 16 big-endian bits (binary).
    header.name = reader.at_end() ? "?" : std::to_string(reader.u16());
    return header;
  }
  header.name = reader.word();
  return header;
}

std::string cola_answer_type(const std::string& request_type) {
  if (request_type == "sRN") return "sRA";
  if (request_type == "sWN") return "sWA";
  if (request_type == "sMN") return "sAN";
  if (request_type == "sEN") return "sEA";
  return "?";
}

std::string cola_error_text(int code) {
  static constexpr std::array<const char*, 13> kTexts = {"no error",
                                                         "access denied (log in first)",
                                                         "unknown method",
                                                         "unknown variable",
                                                         "local condition failed",
                                                         "invalid data",
                                                         "unknown error",
                                                         "buffer overflow",
                                                         "buffer underflow",
                                                         "unknown type",
                                                         "variable write access denied",
                                                         "unknown command for nameserver",
                                                         "unknown CoLa command"};
  if (code >= 0 && code < static_cast<int>(kTexts.size())) return kTexts[code];
  return "error " + std::to_string(code);
}

std::vector<std::uint8_t> cola_login_request(ColaFormat format, int user_level,
                                             std::uint32_t password_hash) {
  ColaWriter writer(format, "sMN", "SetAccessMode");
  if (format == ColaFormat::kAscii) {
    // "sMN SetAccessMode 03 F4724744": the level as two digits, the hash as 8 hex digits.
    const std::string text = " 0" + std::to_string(user_level) + " ";
    std::vector<std::uint8_t> payload = writer.payload();
    payload.insert(payload.end(), text.begin(), text.end());
    char hash[9];
    static constexpr char kHex[] = "0123456789ABCDEF";
    for (int i = 0; i < 8; ++i) hash[i] = kHex[(password_hash >> (28 - 4 * i)) & 0xF];
    payload.insert(payload.end(), hash, hash + 8);
    return payload;
  }
  writer.u8(static_cast<std::uint8_t>(user_level)).u32(password_hash);
  return writer.payload();
}

std::vector<std::uint8_t> cola_request(ColaFormat format, const std::string& type,
                                       const std::string& name) {
  return ColaWriter(format, type, name).payload();
}

std::vector<std::uint8_t> cola_scandata_events_request(ColaFormat format, bool enable) {
  return ColaWriter(format, "sEN", "LMDscandata").u8(enable ? 1 : 0).payload();
}

namespace {

ColaReader reader_after_name(std::span<const std::uint8_t> payload, ColaFormat format) {
  ColaReader reader(payload, format);
  reader.word();
  reader.word();
  return reader;
}

}  // namespace

ColaOutputRange parse_output_range_answer(std::span<const std::uint8_t> payload,
                                          ColaFormat format) {
  ColaReader reader = reader_after_name(payload, format);
  if (reader.u16() < 1) throw ProtocolError("LMPoutputRange without a sector");
  ColaOutputRange range;
  range.angular_step_1e4deg = reader.u32();
  range.start_angle_1e4deg = reader.i32();
  range.stop_angle_1e4deg = reader.i32();
  return range;
}

std::string parse_firmware_answer(std::span<const std::uint8_t> payload, ColaFormat format) {
  ColaReader reader = reader_after_name(payload, format);
  std::string version = reader.flex_string();
  while (!version.empty() && (version.back() == ' ' || version.back() == '\0')) version.pop_back();
  return version;
}

int parse_status_answer(std::span<const std::uint8_t> payload, ColaFormat format) {
  ColaReader reader = reader_after_name(payload, format);
  return reader.u8();
}

}  // namespace laserslam

namespace laserslam {

std::vector<std::uint8_t> cola_error_answer(ColaFormat format, std::uint16_t code) {
  std::vector<std::uint8_t> payload = {'s', 'F', 'A', ' '};
  if (format == ColaFormat::kBinary) {
    payload.push_back(static_cast<std::uint8_t>(code >> 8));
    payload.push_back(static_cast<std::uint8_t>(code));
  } else {
    const std::string text = std::to_string(code);
    payload.insert(payload.end(), text.begin(), text.end());
  }
  return payload;
}

}  // namespace laserslam
