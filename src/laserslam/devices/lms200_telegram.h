#pragma once

// SICK LMS200 serial telegrams ("Telegrams for Configuring and Operating the LMS2xx Laser
// Measurement Systems", 8007954, chapter 3 "Telegram structure"): STX (02h), address (the LMS's
// for requests, 80h + address for its answers), length (16 bits, low byte first: command +
// data (+ status) bytes), command, data, status (answers only), CRC-16 (low byte first) over
// everything from STX on, computed as the listing's section "CRC16 checksum" prescribes.
// The LMS acknowledges each request with ACK (06h) or NAK (15h) before its answer.

#include <cstdint>
#include <span>
#include <vector>

#include "laserslam/devices/telegram_reader.h"

namespace laserslam {

inline constexpr std::uint8_t kLms200Ack = 0x06;
inline constexpr std::uint8_t kLms200Nak = 0x15;
inline constexpr std::uint8_t kLms200HostAddress = 0x80;

std::uint16_t lms200_crc(std::span<const std::uint8_t> bytes);

// A telegram: address, command + data (+ status for answers), with STX, length and CRC.
std::vector<std::uint8_t> encode_lms200_telegram(std::uint8_t address,
                                                 std::span<const std::uint8_t> body);

// Fuzz entry point. A lone ACK or NAK at the start is a one-byte frame of its own.
FrameMatch find_lms200_frame(std::span<const std::uint8_t> bytes);

struct Lms200Telegram {
  std::uint8_t address = 0;
  std::uint8_t command = 0;
  std::vector<std::uint8_t> data;  // answers: without the status byte
  std::uint8_t status = 0;         // answers only
};

// Splits a whole frame from find_lms200_frame (not ACK/NAK); `is_answer` says whether the last
// body byte is a status byte. Throws ProtocolError.
Lms200Telegram parse_lms200_telegram(std::span<const std::uint8_t> frame, bool is_answer);

}  // namespace laserslam
