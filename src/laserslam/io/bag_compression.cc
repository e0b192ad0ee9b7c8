#include "laserslam/io/bag_compression.h"

#include <bzlib.h>
#include <lz4frame.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>

namespace laserslam {
namespace {

std::string bz2_problem(int status) {
  switch (status) {
    case BZ_DATA_ERROR_MAGIC:
      return "bz2 data corrupt (no bz2 stream magic)";
    case BZ_DATA_ERROR:
      return "bz2 data corrupt (checksum or stream error)";
    case BZ_UNEXPECTED_EOF:
      return "bz2 data cut short";
    case BZ_OUTBUFF_FULL:
      return "bz2 data decompresses to more than the chunk's declared size";
    case BZ_MEM_ERROR:
      return "out of memory decompressing bz2 data";
    default:
      return "bz2 error " + std::to_string(status);
  }
}

// Streams the bz2 data into `out`, which grows as output arrives: a corrupt declared size costs
// memory only as far as the data really decompresses. One byte of room beyond the declared size
// tells "more than declared" from "exactly".
std::string bz2_decompress(std::string_view data, std::size_t declared, std::vector<char>& out) {
  if (data.size() > UINT_MAX || declared >= UINT_MAX) return "bz2 chunk too large";
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) return bz2_problem(BZ_MEM_ERROR);
  // bzlib takes non-const pointers but does not write through the source.
  stream.next_in = const_cast<char*>(data.data());
  stream.avail_in = static_cast<unsigned>(data.size());
  const std::size_t capacity = declared + 1;
  out.resize(std::min<std::size_t>(capacity, std::size_t{1} << 20U));
  std::size_t produced = 0;
  int status = BZ_OK;
  while (status == BZ_OK) {
    stream.next_out = out.data() + produced;
    stream.avail_out = static_cast<unsigned>(out.size() - produced);
    status = BZ2_bzDecompress(&stream);
    produced = out.size() - stream.avail_out;
    if (status != BZ_OK) break;
    if (produced == out.size()) {
      if (out.size() == capacity) status = BZ_OUTBUFF_FULL;
      out.resize(std::min(capacity, 2 * out.size()));
    } else if (stream.avail_in == 0) {
      status = BZ_UNEXPECTED_EOF;
    }
  }
  BZ2_bzDecompressEnd(&stream);
  if (status != BZ_STREAM_END) return bz2_problem(status);
  if (produced > declared) return bz2_problem(BZ_OUTBUFF_FULL);
  out.resize(produced);
  if (produced != declared) {
    return "bz2 data decompresses to " + std::to_string(produced) + " bytes, the chunk declares " +
           std::to_string(declared);
  }
  return {};
}

struct Lz4Context {
  LZ4F_dctx* context = nullptr;
  ~Lz4Context() { LZ4F_freeDecompressionContext(context); }
};

std::string lz4_decompress(std::string_view data, std::vector<char>& out) {
  Lz4Context lz4;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&lz4.context, LZ4F_VERSION))) {
    return "cannot create an lz4 decompression context";
  }
  std::size_t in_at = 0;
  std::size_t out_at = 0;
  std::size_t hint = 1;
  while (in_at < data.size()) {
    std::size_t out_size = out.size() - out_at;
    std::size_t in_size = data.size() - in_at;
    hint = LZ4F_decompress(lz4.context, out.data() + out_at, &out_size, data.data() + in_at,
                           &in_size, nullptr);
    if (LZ4F_isError(hint))
      return std::string("lz4 data corrupt (") + LZ4F_getErrorName(hint) + ")";
    in_at += in_size;
    out_at += out_size;
    if (hint == 0) break;  // frame complete
    if (in_size == 0 && out_size == 0) {
      return "lz4 data decompresses to more than the chunk's declared size";
    }
  }
  if (hint != 0) return "lz4 data cut short (frame incomplete)";
  if (out_at != out.size()) {
    return "lz4 data decompresses to " + std::to_string(out_at) + " bytes, the chunk declares " +
           std::to_string(out.size());
  }
  return {};
}

}  // namespace

std::string decompress_chunk(std::string_view compression, std::string_view data,
                             std::size_t uncompressed_size, std::vector<char>& out) {
  if (compression != "none" && compression != "bz2" && compression != "lz4") {
    return "unknown compression '" + std::string(compression) + "' (expected none, bz2 or lz4)";
  }
  // The declared size is checked against what the data can hold before it is allocated: a
  // corrupt header must not make a small file take a gigabyte. LZ4 expands a byte to at most
  // 255 (a match length grows by 255 per byte), so more than that is corrupt.
  if (compression == "none" && data.size() != uncompressed_size) {
    return "uncompressed chunk holds " + std::to_string(data.size()) + " bytes, its header " +
           "declares " + std::to_string(uncompressed_size);
  }
  if (compression == "lz4" && uncompressed_size / 255 > data.size()) {
    return "lz4 data of " + std::to_string(data.size()) + " bytes cannot hold the " +
           std::to_string(uncompressed_size) + " bytes its chunk declares";
  }
  if (compression == "bz2") return bz2_decompress(data, uncompressed_size, out);
  out.resize(uncompressed_size);
  if (compression == "none") {
    if (!data.empty()) std::memcpy(out.data(), data.data(), data.size());
    return {};
  }
  return lz4_decompress(data, out);
}

}  // namespace laserslam
