#pragma once

#include <stdexcept>

namespace laserslam {

// The link to a device failed: refused, closed by the peer, timed out, a serial port that cannot
// be opened. A DeviceSource reconnects after it (with back-off); nothing is printed here.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bytes that break a protocol: a bad checksum, a telegram that does not parse, an answer that
// is not the one asked for. Decoders throw it so that a fuzz target can call them on any bytes.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace laserslam
