#include "laserslam/devices/fd_stream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <utility>

#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

std::string error_text(int error) { return std::strerror(error); }

void set_non_blocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
    throw DeviceError(std::string("fcntl(O_NONBLOCK): ") + error_text(errno));
  }
}

int poll_timeout_ms(double timeout_s) {
  if (!(timeout_s > 0.0)) return 0;
  return static_cast<int>(std::ceil(std::min(timeout_s, 3600.0) * 1000.0));
}

// Waits until `fd` is ready for `events`; false on timeout.
bool wait_for(int fd, short events, double timeout_s) {
  pollfd entry{fd, events, 0};
  for (;;) {
    const int ready = ::poll(&entry, 1, poll_timeout_ms(timeout_s));
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) throw DeviceError(std::string("poll: ") + error_text(errno));
  }
}

constexpr std::array<std::pair<int, speed_t>, 11> kRates = {{{1200, B1200},
                                                             {2400, B2400},
                                                             {4800, B4800},
                                                             {9600, B9600},
                                                             {19200, B19200},
                                                             {38400, B38400},
                                                             {57600, B57600},
                                                             {115200, B115200},
                                                             {230400, B230400},
                                                             {460800, B460800},
                                                             {500000, B500000}}};

speed_t termios_speed(int baud) {
  for (const auto& [rate, speed] : kRates) {
    if (rate == baud) return speed;
  }
  throw DeviceError("unsupported serial rate " + std::to_string(baud) + " baud");
}

void make_raw(int fd, speed_t speed, const std::string& name) {
  termios settings{};
  if (::tcgetattr(fd, &settings) != 0) {
    throw DeviceError(name + ": not a terminal (" + error_text(errno) + ")");
  }
  ::cfmakeraw(&settings);
  settings.c_cflag |= CLOCAL | CREAD;
  settings.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  settings.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  settings.c_cc[VMIN] = 0;
  settings.c_cc[VTIME] = 0;
  ::cfsetispeed(&settings, speed);
  ::cfsetospeed(&settings, speed);
  if (::tcsetattr(fd, TCSANOW, &settings) != 0) {
    throw DeviceError(name + ": tcsetattr: " + error_text(errno));
  }
}

}  // namespace

FdStream::FdStream(int fd, std::string name)
    : fd_(fd), name_(std::move(name)), terminal_(fd >= 0 && ::isatty(fd) == 1) {}

int FdStream::line_rate() const {
  termios settings{};
  if (::tcgetattr(fd_, &settings) != 0) return 0;
  const speed_t speed = ::cfgetospeed(&settings);
  for (const auto& [rate, candidate] : kRates) {
    if (candidate == speed) return rate;
  }
  return 0;
}

FdStream::~FdStream() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t FdStream::read_some(std::span<std::uint8_t> buffer, double timeout_s) {
  if (buffer.empty()) return 0;
  for (;;) {
    const ssize_t count = ::read(fd_, buffer.data(), buffer.size());
    if (count > 0) return static_cast<std::size_t>(count);
    if (count == 0 && !terminal_) throw DeviceError(name_ + ": connection closed by the device");
    if (count < 0 && errno == EINTR) continue;
    if (count < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      throw DeviceError(name_ + ": read: " + error_text(errno));
    }
    if (timeout_s <= 0.0 || !wait_for(fd_, POLLIN, timeout_s)) return 0;
    timeout_s = 0.0;  // data (or an error, or the end) is there now: read it once more
  }
}

void FdStream::write_all(std::span<const std::uint8_t> bytes, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!bytes.empty()) {
    // send() with MSG_NOSIGNAL: a peer that closed must give EPIPE, not kill us with SIGPIPE.
    ssize_t count = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (count < 0 && errno == ENOTSOCK) count = ::write(fd_, bytes.data(), bytes.size());
    if (count > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(count));
      continue;
    }
    if (count < 0 && errno == EINTR) continue;
    if (count < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      throw DeviceError(name_ + ": write: " + error_text(errno));
    }
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0 || !wait_for(fd_, POLLOUT, left)) {
      throw DeviceError(name_ + ": write timed out (the device does not read)");
    }
  }
}

std::unique_ptr<FdStream> connect_tcp(const std::string& host, int port, double timeout_s) {
  const std::string name = "tcp " + host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int resolved = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (resolved != 0 || found == nullptr) {
    throw DeviceError(name + ": cannot resolve host (" + ::gai_strerror(resolved) + ")");
  }
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof(address));
  ::freeaddrinfo(found);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw DeviceError(name + ": socket: " + error_text(errno));
  auto stream = std::make_unique<FdStream>(fd, name);
  set_non_blocking(fd);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    if (errno != EINPROGRESS) throw DeviceError(name + ": connect: " + error_text(errno));
    if (!wait_for(fd, POLLOUT, timeout_s)) throw DeviceError(name + ": connect timed out");
    int error = 0;
    socklen_t length = sizeof(error);
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
    if (error != 0) throw DeviceError(name + ": connect: " + error_text(error));
  }
  return stream;
}

SerialPort::SerialPort(const std::string& path, int baud)
    : FdStream(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC), path) {
  if (fd() < 0) throw DeviceError(path + ": cannot open serial port (" + error_text(errno) + ")");
  set_baud(baud);
  ::tcflush(fd(), TCIOFLUSH);
}

void SerialPort::set_baud(int baud) {
  make_raw(fd(), termios_speed(baud), name());
  baud_ = baud;
}

TcpListener::TcpListener(int port, const std::string& address) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw DeviceError(std::string("socket: ") + error_text(errno));
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in bound{};
  bound.sin_family = AF_INET;
  bound.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, address.c_str(), &bound.sin_addr) != 1) {
    ::close(fd_);
    throw DeviceError("not an IPv4 address: " + address);
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&bound), sizeof(bound)) != 0 ||
      ::listen(fd_, 4) != 0) {
    const int error = errno;
    ::close(fd_);
    throw DeviceError("cannot listen on " + address + ":" + std::to_string(port) + " (" +
                      error_text(error) + ")");
  }
  socklen_t length = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
  set_non_blocking(fd_);
}

TcpListener::~TcpListener() { ::close(fd_); }

std::unique_ptr<FdStream> TcpListener::accept(double timeout_s) {
  if (!wait_for(fd_, POLLIN, timeout_s)) return nullptr;
  const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (client < 0) return nullptr;
  auto stream = std::make_unique<FdStream>(client, "tcp client of port " + std::to_string(port_));
  set_non_blocking(client);
  const int one = 1;
  ::setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return stream;
}

PseudoTerminal::PseudoTerminal() {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    throw DeviceError(std::string("cannot create a pseudo-terminal: ") + error_text(errno));
  }
  master_ = std::make_unique<FdStream>(master, "pty master");
  std::array<char, 128> path{};
  if (::ptsname_r(master, path.data(), path.size()) != 0) {
    throw DeviceError(std::string("ptsname: ") + error_text(errno));
  }
  slave_path_ = path.data();
  set_non_blocking(master);
  // Raw mode before any driver opens the slave: with the default line discipline the emulator's
  // output would be echoed back to it as if the driver had sent it.
  const int slave = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0) throw DeviceError(slave_path_ + ": " + error_text(errno));
  make_raw(slave, B38400, slave_path_);
  // Kept open for the pty's life: with no slave open, reads on the master fail (EIO) between
  // two driver sessions. What the emulator writes meanwhile is flushed by the next driver.
  slave_keepalive_ = std::make_unique<FdStream>(slave, slave_path_);
}

std::unique_ptr<FdStream> PseudoTerminal::take_master() { return std::move(master_); }

}  // namespace laserslam
