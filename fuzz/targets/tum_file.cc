// TUM trajectory files (io/tum_file).
#include "laserslam/io/tum_file.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  write_tum(seeds.path("written.tum"),
            {{1.0, {0.0, 0.0, 0.0}}, {1.5, {1.0, 2.0, 0.5}}, {2.0, {2.0, 3.0, -3.0}}});
  seeds.add("handmade.tum",
            "# t x y z qx qy qz qw\n1.0 1 2 0 0 0 0.7071 0.7071\n\n2.0 1 2 0 0 0 0 1\n");
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  laserslam::fuzz::parse_input_file("input.tum", data, size,
                                    [](const auto& path) { (void)laserslam::read_tum(path); });
  return 0;
}
