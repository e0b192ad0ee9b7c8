// ROS bag chunk decompression (io/bag_compression): byte 0 picks none / bz2 / lz4 (or an unknown
// name), bytes 1-3 the declared uncompressed size (little-endian, up to 16 MiB), the rest is the
// compressed data.
#include "laserslam/io/bag_compression.h"

#include "fuzz/support/fuzz_support.h"
#include "support/bag_writer.h"

namespace laserslam::fuzz {
namespace {

constexpr const char* kCompressions[] = {"none", "bz2", "lz4", "zstd"};

std::string seed(std::uint8_t compression, std::string_view plain) {
  std::string bytes(1, static_cast<char>(compression));
  for (int shift = 0; shift < 24; shift += 8) {
    bytes.push_back(static_cast<char>((plain.size() >> shift) & 0xFFU));
  }
  return bytes + testing::compress_chunk(kCompressions[compression], plain);
}

}  // namespace

void write_seeds(SeedWriter& seeds) {
  const std::string plain = "chunk records: header length, header, data length, data. " +
                            std::string(200, 'x') + "0123456789";
  for (std::uint8_t c = 0; c < 3; ++c)
    seeds.add(std::string(kCompressions[c]) + ".chunk", seed(c, plain));
}

}  // namespace laserslam::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laserslam;
  if (size < 4) return 0;
  const char* compression = fuzz::kCompressions[data[0] % 4];
  const std::size_t uncompressed = data[1] | (data[2] << 8U) | (data[3] << 16U);
  std::vector<char> out;
  const std::string error = decompress_chunk(
      compression, {reinterpret_cast<const char*>(data) + 4, size - 4}, uncompressed, out);
  if (error.find('\n') != std::string::npos || (error.empty() && out.size() != uncompressed)) {
    std::fprintf(stderr, "bag_compression: bad result [%s]\n", error.c_str());
    std::abort();
  }
  return 0;
}
