// SLAM benchmark relations files (eval/relations_file), plain or gzip.
#include "laserslam/eval/relations_file.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  seeds.add(
      "handmade.relations",
      "# t1 t2 x y z roll pitch yaw\n1.0 2.0 0.5 -0.1 0 0 0 0.05\n\n2.0 3.5 1 2 0 0 0 -3.1\n");
  for (const char* file : {"intel/intel.relations", "aces/aces.relations",
                           "csail/mit-csail.relations", "fr079/fr079.relations"}) {
    if (const auto path = seeds.dataset(file)) {
      seeds.add(path->filename().string() + ".sample", sample_lines(*path, 1, 30));
    }
  }
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  laserslam::fuzz::parse_input_file("input.relations", data, size, [](const auto& path) {
    (void)laserslam::read_relations(path);
  });
  return 0;
}
