#include "laserslam/devices/scip_protocol.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

constexpr std::size_t kMaxMessageBytes = std::size_t{64} * 1024;
constexpr std::size_t kBlockCharacters = 64;

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) break;
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

int parse_digits(std::string_view text, const char* what) {
  int value = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
  if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size()) {
    throw ProtocolError(std::string("SCIP: bad ") + what + " '" + std::string(text) + "'");
  }
  return value;
}

}  // namespace

char scip_checksum(std::string_view bytes) {
  unsigned sum = 0;
  for (const char c : bytes) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string encode_scip_value(std::uint32_t value, int characters) {
  std::string text(static_cast<std::size_t>(characters), '0');
  for (int i = characters - 1; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = static_cast<char>((value & 0x3F) + 0x30);
    value >>= 6;
  }
  return text;
}

std::uint32_t decode_scip_value(std::string_view characters) {
  std::uint32_t value = 0;
  for (const char c : characters) {
    const int bits = static_cast<unsigned char>(c) - 0x30;
    if (bits < 0 || bits > 0x3F) throw ProtocolError("SCIP: character outside the encoding");
    value = (value << 6) | static_cast<std::uint32_t>(bits);
  }
  return value;
}

FrameMatch find_scip_message(std::span<const std::uint8_t> bytes) {
  FrameMatch match;
  std::size_t start = 0;
  while (start < bytes.size() && (bytes[start] == '\n' || bytes[start] == '\r')) ++start;
  match.skipped = start;
  for (std::size_t i = start + 1; i < bytes.size(); ++i) {
    if (bytes[i] == '\n' && bytes[i - 1] == '\n') {
      match.status = FrameMatch::Status::kFrame;
      match.length = i + 1 - start;
      return match;
    }
    if (i - start > kMaxMessageBytes) {
      match.status = FrameMatch::Status::kCorrupt;
      match.length = i - start;
      match.error = "SCIP answer without its closing empty line";
      return match;
    }
  }
  return match;
}

ScipMessage parse_scip_message(std::span<const std::uint8_t> frame) {
  const std::string_view text(reinterpret_cast<const char*>(frame.data()), frame.size());
  const std::vector<std::string> lines = split_lines(text);
  if (lines.size() < 2) throw ProtocolError("SCIP: answer without a status line");
  ScipMessage message;
  message.echo = lines[0];
  const std::string& status = lines[1];
  if (status.size() == 3) {
    if (scip_checksum(status.substr(0, 2)) != status[2]) {
      throw ProtocolError("SCIP: status checksum mismatch after '" + message.echo + "'");
    }
    message.status = status.substr(0, 2);
  } else if (status.size() == 1 || status.size() == 2) {
    message.status = status;  // SCIP2.0 switch (§2) and SCIP1.1 answers carry no sum
  } else {
    throw ProtocolError("SCIP: bad status line after '" + message.echo + "'");
  }
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.empty()) continue;
    if (line.size() < 2) throw ProtocolError("SCIP: data line without a sum");
    std::string body = line.substr(0, line.size() - 1);
    const char sum = line.back();
    if (scip_checksum(body) != sum) {
      if (body.back() == ';' &&
          scip_checksum(std::string_view(body).substr(0, body.size() - 1)) == sum) {
        body.pop_back();
      } else {
        throw ProtocolError("SCIP: checksum mismatch in a data line of '" + message.echo + "'");
      }
    }
    message.data_lines.push_back(std::move(body));
  }
  return message;
}

std::string encode_scip_message(const ScipMessage& message, bool field_lines, bool status_has_sum) {
  std::string text = message.echo + "\n" + message.status;
  if (status_has_sum) text += scip_checksum(message.status);
  text += "\n";
  for (const std::string& line : message.data_lines) {
    text += line;
    if (field_lines) text += ';';
    text += scip_checksum(line);
    text += '\n';
  }
  text += '\n';
  return text;
}

std::map<std::string, std::string> scip_fields(const ScipMessage& message) {
  std::map<std::string, std::string> fields;
  for (const std::string& line : message.data_lines) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    fields[line.substr(0, colon)] = line.substr(colon + 1);
  }
  return fields;
}

std::string encode_scip_scan_request(const ScipScanRequest& r) {
  char text[32];
  const char* code = r.continuous ? (r.three_char ? "MD" : "MS") : (r.three_char ? "GD" : "GS");
  if (r.continuous) {
    std::snprintf(text, sizeof(text), "%s%04d%04d%02d%01d%02d", code, r.first_step, r.last_step,
                  r.cluster, r.interval, r.scans);
  } else {
    std::snprintf(text, sizeof(text), "%s%04d%04d%02d", code, r.first_step, r.last_step, r.cluster);
  }
  return text;
}

ScipScanRequest parse_scip_scan_request(std::string_view line) {
  if (line.size() < 12) throw ProtocolError("SCIP: short scan command '" + std::string(line) + "'");
  ScipScanRequest r;
  const std::string_view code = line.substr(0, 2);
  if (code == "MD" || code == "MS") {
    r.continuous = true;
  } else if (code == "GD" || code == "GS") {
    r.continuous = false;
  } else {
    throw ProtocolError("SCIP: not a scan command '" + std::string(line) + "'");
  }
  r.three_char = code[1] == 'D';
  r.first_step = parse_digits(line.substr(2, 4), "start step");
  r.last_step = parse_digits(line.substr(6, 4), "end step");
  r.cluster = parse_digits(line.substr(10, 2), "cluster count");
  if (r.continuous) {
    if (line.size() < 15) throw ProtocolError("SCIP: short MD command '" + std::string(line) + "'");
    r.interval = parse_digits(line.substr(12, 1), "scan interval");
    r.scans = parse_digits(line.substr(13, 2), "number of scans");
  }
  if (r.last_step < r.first_step) throw ProtocolError("SCIP: end step before start step");
  return r;
}

ScipScan parse_scip_scan(const ScipMessage& message) {
  ScipScan scan;
  // The echo may carry a string after ';' (§7 "String Characters").
  scan.request = parse_scip_scan_request(message.echo.substr(0, message.echo.find(';')));
  const bool data_status =
      scan.request.continuous ? message.status == "99" : message.status == "00";
  if (!data_status) throw ProtocolError("SCIP: scan answer with status " + message.status);
  if (message.data_lines.empty() || message.data_lines[0].size() != 4) {
    throw ProtocolError("SCIP: scan without its time stamp");
  }
  scan.timestamp_ms = decode_scip_value(message.data_lines[0]);
  std::string data;
  for (std::size_t i = 1; i < message.data_lines.size(); ++i) data += message.data_lines[i];
  const std::size_t width = scan.request.three_char ? 3 : 2;
  const int cluster = std::max(1, scan.request.cluster);
  const std::size_t expected = static_cast<std::size_t>(
      (scan.request.last_step - scan.request.first_step + cluster) / cluster);
  if (data.size() != expected * width) {
    throw ProtocolError("SCIP: " + std::to_string(data.size() / width) + " values, expected " +
                        std::to_string(expected));
  }
  scan.ranges_mm.reserve(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    scan.ranges_mm.push_back(decode_scip_value(std::string_view(data).substr(i * width, width)));
  }
  return scan;
}

std::vector<std::string> encode_scip_scan_data(std::uint32_t timestamp_ms,
                                               const std::vector<std::uint32_t>& ranges_mm,
                                               bool three_char) {
  std::vector<std::string> lines = {encode_scip_value(timestamp_ms & 0xFFFFFF, 4)};
  std::string data;
  const int width = three_char ? 3 : 2;
  const std::uint32_t limit = three_char ? 0x3FFFF : 0xFFF;
  for (const std::uint32_t range : ranges_mm)
    data += encode_scip_value(std::min(range, limit), width);
  for (std::size_t start = 0; start < data.size(); start += kBlockCharacters) {
    lines.push_back(data.substr(start, kBlockCharacters));
  }
  return lines;
}

}  // namespace laserslam
