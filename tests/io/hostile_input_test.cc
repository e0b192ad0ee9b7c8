// Inputs found by the fuzz targets (fuzz/regressions): sizes announced by a header that the
// data does not hold, numbers beyond their type's range, YAML of the wrong shape. Each must end
// in a one-line InputError, without allocating what the header announces.
#include <gtest/gtest.h>
#include <zlib.h>

#include <string>
#include <vector>

#include "laserslam/common/error.h"
#include "laserslam/io/bag_compression.h"
#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/image_file.h"
#include "laserslam/io/map_yaml.h"
#include "laserslam/io/options_yaml.h"
#include "support/bag_writer.h"
#include "support/input_error.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

using testing::input_error_of;
using testing::TemporaryDirectory;

constexpr std::size_t kGiB = std::size_t{1} << 30U;

TEST(BagChunkDecompression, DeclaredSizeBeyondTheDataIsRefusedBeforeAllocating) {
  const std::string plain(1000, 'x');
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    SCOPED_TRACE(compression);
    std::vector<char> out;
    const std::string problem =
        decompress_chunk(compression, testing::compress_chunk(compression, plain), kGiB, out);
    EXPECT_FALSE(problem.empty());
    EXPECT_LT(out.capacity(), std::size_t{16} << 20U);  // not the gigabyte the header claims
  }
  std::vector<char> out;
  EXPECT_EQ(decompress_chunk("none", plain, kGiB, out),
            "uncompressed chunk holds 1000 bytes, its header declares 1073741824");
  EXPECT_EQ(decompress_chunk("bz2", testing::compress_chunk("bz2", plain), kGiB, out),
            "bz2 data decompresses to 1000 bytes, the chunk declares 1073741824");
  EXPECT_EQ(decompress_chunk("zstd", plain, kGiB, out),
            "unknown compression 'zstd' (expected none, bz2 or lz4)");
}

TEST(BagChunkDecompression, Bz2StillReadsExactlyAndRefusesMore) {
  const std::string plain(3'000'000, 'y');  // grows the output buffer past its first megabyte
  const std::string packed = testing::compress_chunk("bz2", plain);
  std::vector<char> out;
  ASSERT_EQ(decompress_chunk("bz2", packed, plain.size(), out), "");
  EXPECT_EQ(std::string(out.begin(), out.end()), plain);
  EXPECT_EQ(decompress_chunk("bz2", packed, plain.size() - 1, out),
            "bz2 data decompresses to more than the chunk's declared size");
}

TEST(ImageFiles, PgmAnnouncingMorePixelsThanTheFileHoldsIsTruncated) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "big.pgm", "P5\n100000 100000\n255\nxy");
  EXPECT_EQ(input_error_of([&] { read_pgm(dir / "big.pgm"); }),
            (dir / "big.pgm").string() + ": PGM: pixel data truncated");
}

TEST(ImageFiles, AsciiPgmPixelAboveMaxvalIsAnError) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "p2.pgm", "P2\n2 1\n255\n7 2147483647\n");
  EXPECT_EQ(input_error_of([&] { read_pgm(dir / "p2.pgm"); }),
            (dir / "p2.pgm").string() + ": PGM: pixel above maxval");
}

// A 2 x 2 PNG whose IHDR announces width x height instead (CRC updated).
std::string png_announcing(std::uint32_t width, std::uint32_t height) {
  TemporaryDirectory dir;
  write_png(dir / "small.png", GrayImage(2, 2, 128));
  std::string png = testing::read_text_file(dir / "small.png");
  // IHDR: length (4), "IHDR" (4), width (4), height (4), ..., CRC over type and data.
  const std::size_t ihdr = png.find("IHDR");
  for (int i = 0; i < 4; ++i) {
    png[ihdr + 4 + i] = static_cast<char>((width >> (24 - 8 * i)) & 0xFFU);
    png[ihdr + 8 + i] = static_cast<char>((height >> (24 - 8 * i)) & 0xFFU);
  }
  const auto crc = crc32(0, reinterpret_cast<const Bytef*>(png.data() + ihdr), 17);
  for (int i = 0; i < 4; ++i) png[ihdr + 17 + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xFF);
  return png;
}

TEST(ImageFiles, PngAnnouncingMorePixelsThanItCanHoldIsRefused) {
  TemporaryDirectory dir;
  // Beyond laserslam's 2^28 pixels, and (4096 x 4096) beyond what deflate can unpack from ~80
  // bytes: neither allocates the announced size.
  for (const std::uint32_t side : {983040U, 4096U}) {
    testing::write_text_file(dir / "huge.png", png_announcing(side, side));
    EXPECT_EQ(input_error_of([&] { read_png_gray(dir / "huge.png"); }),
              (dir / "huge.png").string() + ": PNG: announces " + std::to_string(side) + " x " +
                  std::to_string(side) + " pixels, more than laserslam reads or the file can hold");
  }
  testing::write_text_file(dir / "ok.png", png_announcing(2, 2));
  EXPECT_EQ(read_png_gray(dir / "ok.png").pixels, std::vector<std::uint8_t>(4, 128));
}

TEST(CarmenReader, RangeBeyondFloatIsAnErrorNotInfinity) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "a.log", "FLASER 2 1.0 1e39 0 0 0 0 0 0 1.0 host 1.0\n");
  EXPECT_EQ(input_error_of([&] {
              CarmenReader reader((dir / "a.log").string());
              while (reader.next()) {
              }
            }),
            (dir / "a.log").string() + ":1: FLASER: range 1: '1e39' is out of range");
}

TEST(MapYaml, ModeThatIsNotAStringIsMalformed) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "m.yaml",
                           "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\nmode: {a: 1}\n");
  EXPECT_EQ(input_error_of([&] { read_map_yaml(dir / "m.yaml"); }),
            (dir / "m.yaml").string() + ":7: mode: malformed value");
}

struct FlatOptions {
  double gain = 1.0;
  template <typename Visitor>
  void visit(Visitor& v) {
    v("gain", gain);
  }
};

TEST(OptionsYaml, KeyThatIsNotAWordIsAnError) {
  TemporaryDirectory dir;
  testing::write_text_file(dir / "o.yaml", "? [gain]\n: 2\n");
  FlatOptions options;
  EXPECT_EQ(input_error_of([&] { load_options_file(dir / "o.yaml", options); }),
            (dir / "o.yaml").string() + ":1: (root): an option name must be a word");
}

}  // namespace
}  // namespace laserslam
