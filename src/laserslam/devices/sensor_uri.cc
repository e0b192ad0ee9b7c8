#include "laserslam/devices/sensor_uri.h"

#include <charconv>

#include "laserslam/common/error.h"

namespace laserslam {
namespace {

[[noreturn]] void reject(const std::string& text, const std::string& why) {
  throw ConfigError("--sensor", "'" + text + "': " + why +
                                    " (expected lms1xx://HOST[:PORT], lms200:///dev/TTY, "
                                    "urg:///dev/TTY or urg://HOST[:PORT])");
}

int default_port(const std::string& scheme) {
  if (scheme == "lms1xx") return 2111;  // SICK CoLa port
  if (scheme == "urg") return 10940;    // Hokuyo UST-10LX
  return 0;
}

void parse_query(const std::string& text, const std::string& query, SensorUri& uri) {
  std::size_t start = 0;
  while (start < query.size()) {
    std::size_t end = query.find('&', start);
    if (end == std::string::npos) end = query.size();
    const std::string item = query.substr(start, end - start);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0) reject(text, "query item '" + item + "'");
    uri.query[item.substr(0, equals)] = item.substr(equals + 1);
    start = end + 1;
  }
}

}  // namespace

SensorUri parse_sensor_uri(const std::string& text) {
  SensorUri uri;
  uri.text = text;
  const std::size_t separator = text.find("://");
  if (separator == std::string::npos) reject(text, "no scheme");
  uri.scheme = text.substr(0, separator);
  if (uri.scheme != "lms1xx" && uri.scheme != "lms200" && uri.scheme != "urg") {
    reject(text, "unknown sensor type '" + uri.scheme + "'");
  }
  std::string rest = text.substr(separator + 3);
  if (const std::size_t question = rest.find('?'); question != std::string::npos) {
    parse_query(text, rest.substr(question + 1), uri);
    rest = rest.substr(0, question);
  }
  if (rest.empty()) reject(text, "no host or device");
  if (rest[0] == '/') {
    if (uri.scheme == "lms1xx") reject(text, "the LMS1xx is reached over TCP, not a serial port");
    uri.path = rest;
    return uri;
  }
  if (uri.scheme == "lms200") reject(text, "the LMS200 is a serial device (lms200:///dev/...)");
  const std::size_t colon = rest.rfind(':');
  uri.host = rest.substr(0, colon);
  uri.port = default_port(uri.scheme);
  if (colon != std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    const auto parsed = std::from_chars(port.data(), port.data() + port.size(), uri.port);
    if (parsed.ec != std::errc() || parsed.ptr != port.data() + port.size() || uri.port <= 0 ||
        uri.port > 65535) {
      reject(text, "bad port '" + port + "'");
    }
  }
  if (uri.host.empty()) reject(text, "no host");
  return uri;
}

}  // namespace laserslam
