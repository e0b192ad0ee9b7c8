#pragma once

#include <map>
#include <string>

namespace laserslam {

// A live sensor named by a URI (docs/devices.md):
//   lms1xx://192.168.0.1:2111            SICK LMS1xx/LMS5xx/TiM, CoLa over TCP (default port 2111)
//   lms200:///dev/ttyUSB0?baud=38400     SICK LMS200 on a serial port
//   urg:///dev/ttyACM0                   Hokuyo URG, SCIP 2.0 on a serial (USB) port
//   urg://192.168.0.10:10940             Hokuyo UST, SCIP 2.0 over TCP (default port 10940)
// Query parameters set device options: ?clock=device, ?format=ascii, ?baud=..., see
// apply_uri_options().
struct SensorUri {
  std::string scheme;  // lms1xx, lms200, urg
  std::string host;    // empty for a serial device
  int port = 0;
  std::string path;  // serial device
  std::map<std::string, std::string> query;

  bool is_serial() const { return host.empty(); }
  std::string text;  // as given, for messages
};

// Parses `text`; throws ConfigError (key "--sensor") naming what is wrong.
SensorUri parse_sensor_uri(const std::string& text);

}  // namespace laserslam
