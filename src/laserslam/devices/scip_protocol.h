#pragma once

// Hokuyo SCIP 2.0 ("Communication Protocol Specification for SCIP2.0 Standard", C-42-03320B):
//  - §6 "Data encoding": each character carries 6 bits as (bits + 30h); values take 2, 3 or 4
//    characters, high bits first (2-character: up to 4095, 3-character: up to 262143 mm,
//    4-character: the 24-bit time stamp in ms).
//  - §7 "Communication format": a command line ends with LF; the answer echoes it, then the
//    status (2 characters + sum), then data lines of at most 64 characters + sum, and ends with
//    an empty line. The sum of a line is (sum of its bytes & 3Fh) + 30h; on the "KEY:VALUE;"
//    lines of VV/PP/II it covers the bytes before the ';'.
//  - §8.1 MD/MS (continuous), §8.2 GD/GS (one scan): "MD" start step (4 digits), end step (4),
//    cluster count (2), scan interval (1), number of scans (2, 00 = until QT). Each scan comes
//    with status 99, the time stamp line, then the data blocks.
//  - §8.6 TM: 0 enter time adjust mode, 1 read the sensor's time, 2 leave it.
//  - §9: errors 0A-0I; an undefined command gets 0D/0E.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

char scip_checksum(std::string_view bytes);
std::string encode_scip_value(std::uint32_t value, int characters);
// Throws ProtocolError for a character outside 30h..6Fh.
std::uint32_t decode_scip_value(std::string_view characters);

// A whole answer: from the echo to the empty line. Fuzz entry point. Empty lines before an
// answer are skipped.
FrameMatch find_scip_message(std::span<const std::uint8_t> bytes);

struct ScipMessage {
  std::string echo;                     // the command line as the sensor echoed it
  std::string status;                   // "00", "99", "0E", or "0" (SCIP2.0 switch)
  std::vector<std::string> data_lines;  // without their sums (checked); ';' removed
};

// Fuzz entry point: splits and checks every sum. Throws ProtocolError.
ScipMessage parse_scip_message(std::span<const std::uint8_t> frame);
// The bytes of an answer: echo, status (+ sum unless `status_has_sum` is false), each data line
// + its sum (`field_lines`: "KEY:VALUE;" + sum), the closing empty line.
std::string encode_scip_message(const ScipMessage& message, bool field_lines = false,
                                bool status_has_sum = true);

// "KEY:VALUE" data lines of VV, PP and II as a map.
std::map<std::string, std::string> scip_fields(const ScipMessage& message);

struct ScipScanRequest {
  bool continuous = true;  // MD/MS or GD/GS
  bool three_char = true;  // MD/GD or MS/GS
  int first_step = 0;
  int last_step = 0;
  int cluster = 1;
  int interval = 0;  // scans skipped between two sent (MD/MS)
  int scans = 0;     // 0: until QT (MD/MS)
};
std::string encode_scip_scan_request(const ScipScanRequest& request);
// Parses an MD/MS/GD/GS command line (the echo of a scan); throws ProtocolError.
ScipScanRequest parse_scip_scan_request(std::string_view line);

struct ScipScan {
  ScipScanRequest request;
  std::uint32_t timestamp_ms = 0;        // 24 bits
  std::vector<std::uint32_t> ranges_mm;  // one per cluster of steps
};
// Fuzz entry point: the scan in an MD/MS (status 99) or GD/GS (status 00) answer.
ScipScan parse_scip_scan(const ScipMessage& message);
// The data lines of a scan (time stamp line, then 64-character blocks).
std::vector<std::string> encode_scip_scan_data(std::uint32_t timestamp_ms,
                                               const std::vector<std::uint32_t>& ranges_mm,
                                               bool three_char);

}  // namespace laserslam
