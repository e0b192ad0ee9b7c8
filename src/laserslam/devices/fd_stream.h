#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "laserslam/devices/byte_stream.h"

namespace laserslam {

// A ByteStream over a POSIX file descriptor (socket, tty, pty master), non-blocking with poll(2)
// for the timeouts. Owns and closes the descriptor.
class FdStream : public ByteStream {
 public:
  FdStream(int fd, std::string name);
  ~FdStream() override;
  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;

  std::size_t read_some(std::span<std::uint8_t> buffer, double timeout_s) override;
  void write_all(std::span<const std::uint8_t> bytes, double timeout_s) override;
  std::string name() const override { return name_; }
  int fd() const { return fd_; }
  // The line rate (baud) the terminal behind the descriptor is set to, 0 if it is no terminal.
  // On a pseudo-terminal's master this is the rate the driver set on the slave.
  int line_rate() const;

 private:
  int fd_;
  std::string name_;
  bool terminal_;  // a tty in raw mode reads 0 bytes, not EAGAIN, when nothing is there
};

// A TCP client connection; throws DeviceError naming host and port when refused or not
// established within timeout_s.
std::unique_ptr<FdStream> connect_tcp(const std::string& host, int port, double timeout_s);

// A serial port (or the slave side of a pseudo-terminal) in raw 8N1 mode at `baud`, no flow
// control (termios(3)). Throws DeviceError when it cannot be opened or the rate is not one of
// termios's standard rates.
class SerialPort : public FdStream {
 public:
  SerialPort(const std::string& path, int baud);
  // Changes the line rate (after the device agreed to switch).
  void set_baud(int baud);
  int baud() const { return baud_; }

 private:
  int baud_ = 0;
};

// Accepts TCP connections on a loopback port (the device emulators' side). Port 0 picks a free
// port; port() tells which.
class TcpListener {
 public:
  explicit TcpListener(int port, const std::string& address = "127.0.0.1");
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  int port() const { return port_; }
  // The next client, or nullptr when none connected within timeout_s.
  std::unique_ptr<FdStream> accept(double timeout_s);

 private:
  int fd_;
  int port_;
};

// A pseudo-terminal pair (posix_openpt(3)): the emulator keeps the master, a driver opens
// slave_path() as its serial port.
class PseudoTerminal {
 public:
  PseudoTerminal();
  std::unique_ptr<FdStream> take_master();
  const std::string& slave_path() const { return slave_path_; }

 private:
  std::unique_ptr<FdStream> master_;
  std::unique_ptr<FdStream> slave_keepalive_;
  std::string slave_path_;
};

}  // namespace laserslam
