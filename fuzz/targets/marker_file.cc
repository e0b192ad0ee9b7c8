// Reference marker files (io/marker_file).
#include "laserslam/io/marker_file.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  write_markers(seeds.path("written.markers"),
                {{"A", {1.0, 2.0}, 10.0}, {"B", {-3.5, 0.25}, 12.5}, {"A", {1.0, 2.0}, 20.0}});
  seeds.add("handmade.markers", "# id x y t\nA 1 2 10\nB 3 4 11\nA 20\n\nB 3 4 30\n");
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  laserslam::fuzz::parse_input_file("input.markers", data, size,
                                    [](const auto& path) { (void)laserslam::read_markers(path); });
  return 0;
}
