// CARMEN logs (io/carmen_reader, io/line_reader, io/text_fields): every message type, plain and
// gzip, strict and with skip_bad_lines.
#include <zlib.h>

#include "fuzz/support/fuzz_support.h"
#include "laserslam/io/carmen_reader.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  seeds.add("all_types.log",
            "# hand-made: one line of every type CarmenReader knows\n"
            "PARAM robot_front_laser_max 50.0 nohost 0\n"
            "ODOM 1.0 2.0 0.5 0.1 0.0 0.0 1.0 host 1.0\n"
            "FLASER 5 1.0 2.0 3.0 4.0 5.0 1.0 2.0 0.5 1.0 2.0 0.5 1.5 host 1.5\n"
            "RLASER 3 1.0 2.0 3.0 1.0 2.0 0.5 1.0 2.0 0.5 1.6 host 1.6\n"
            "ROBOTLASER1 0 -1.5708 3.1416 1.5708 81.9 0.01 0 3 1.0 2.0 3.0 0 "
            "1.0 2.0 0.5 1.0 2.0 0.5 0.0 0.0 0.0 0.0 0.0 1.7 host 1.7\n"
            "RAWLASER1 0 -1.5708 3.1416 1.5708 81.9 0.01 0 3 1.0 2.0 3.0 0 1.8 host 1.8\n"
            "TRUEPOS 1.0 2.0 0.5 1.0 2.0 0.5 1.9 host 1.9\n"
            "IMU 0.1 0.2 9.8 1 0 0 0 0.3 0.2 0.1 0.01 0.02 0.03 2.0 host 2.0\n"
            "NMEAGGA 1 123519 47.5 N 11.5 E 1 8 0.9 545.4 545.4 46.9 0 0 2.1 host 2.1\n"
            "GIMBAL 0.3 2.2 host 2.2\n"
            "UNKNOWN 1 2 3\n");
  for (const char* log :
       {"intel/intel.raw.clf.gz", "csail/mit-csail.clf.gz", "aces/aces-corrected.log.gz",
        "fr079/fr079.rawodom-synthtime.clf.gz", "fr-clinic/fr-clinic.rawodom-synthtime.clf.gz"}) {
    const auto path = seeds.dataset(log);
    if (!path) continue;
    const std::string head = sample_lines(*path, 3);
    const std::string name = path->filename().string();
    seeds.add(name.substr(0, name.find('.')) + ".sample.log", head);
    // The same lines gzip-compressed: LineReader decodes by content.
    std::vector<char> packed(compressBound(static_cast<uLong>(head.size())) + 32);
    z_stream stream{};
    deflateInit2(&stream, Z_BEST_SPEED, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(head.data()));
    stream.avail_in = static_cast<uInt>(head.size());
    stream.next_out = reinterpret_cast<Bytef*>(packed.data());
    stream.avail_out = static_cast<uInt>(packed.size());
    deflate(&stream, Z_FINISH);
    seeds.add(name.substr(0, name.find('.')) + ".sample.log.gz",
              std::string_view(packed.data(), stream.total_out));
    deflateEnd(&stream);
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto path =
      fuzz::write_input("input.log", {reinterpret_cast<const char*>(data), size}).string();
  for (const bool skip_bad_lines : {false, true}) {
    fuzz::parse_or_reject([&] {
      CarmenReaderOptions options;
      options.skip_bad_lines = skip_bad_lines;
      CarmenReader reader(path, options);
      while (reader.next()) {
      }
    });
  }
  return 0;
}
