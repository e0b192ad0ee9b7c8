// Image readers (io/image_file): binary PGM and PNG (through libpng) on the same bytes.
#include "laserslam/io/image_file.h"

#include "fuzz/support/fuzz_support.h"

namespace laserslam::fuzz {

void write_seeds(SeedWriter& seeds) {
  GrayImage gray(5, 3, 205);
  gray.at(1, 1) = 0;
  gray.at(2, 2) = 254;
  write_pgm(seeds.path("gray.pgm"), gray);
  write_png(seeds.path("gray.png"), gray);
  RgbImage color(4, 2);
  color.set(1, 1, {220, 30, 30});
  write_png(seeds.path("color.png"), color);
  seeds.add("comment.pgm", std::string("P5\n# comment\n2 2\n255\n\x01\x02\x03\x04", 25));
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  const auto path = fuzz::write_input("image", {reinterpret_cast<const char*>(data), size});
  fuzz::parse_or_reject([&] { (void)read_pgm(path); });
  fuzz::parse_or_reject([&] { (void)read_png_gray(path); });
  fuzz::parse_or_reject([&] { (void)read_png_rgb(path); });
  return 0;
}
