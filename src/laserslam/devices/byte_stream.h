#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace laserslam {

// A bidirectional byte link to a device: a TCP connection, a serial port, a pseudo-terminal.
// Drivers and emulators speak their protocols over it and never know which one it is.
class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Reads what has arrived (at most buffer.size() bytes), waiting up to timeout_s for the first
  // byte. Returns 0 when nothing came in time. Throws DeviceError when the peer closed the link
  // or it failed.
  virtual std::size_t read_some(std::span<std::uint8_t> buffer, double timeout_s) = 0;
  // Writes every byte or throws DeviceError (closed, failed, or not drained within timeout_s).
  virtual void write_all(std::span<const std::uint8_t> bytes, double timeout_s) = 0;
  // For messages: "tcp 127.0.0.1:2111", "/dev/ttyUSB0".
  virtual std::string name() const = 0;
};

}  // namespace laserslam
