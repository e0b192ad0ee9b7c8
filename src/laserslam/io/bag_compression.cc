#include "laserslam/io/bag_compression.h"

#include <bzlib.h>
#include <lz4frame.h>
#include <zstd.h>
#include <zstd_errors.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>
#include <stdexcept>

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

struct ZstdContext {
  ZSTD_DStream* stream = ZSTD_createDStream();
  ~ZstdContext() { ZSTD_freeDStream(stream); }
};

// Streams the Zstandard data into `out`, which grows as output arrives (as bz2 above): zstd's
// RLE blocks expand 4 bytes to 128 KiB, so a declared size cannot be checked against the data's
// size, only against what the data really gives.
std::string zstd_decompress(std::string_view data, std::size_t declared, std::vector<char>& out) {
  const ZstdContext zstd;
  if (zstd.stream == nullptr) return "cannot create a zstd decompression context";
  const std::size_t capacity = declared + 1;
  out.resize(std::min<std::size_t>(capacity, std::size_t{1} << 20U));
  ZSTD_inBuffer in{data.data(), data.size(), 0};
  ZSTD_outBuffer to{out.data(), out.size(), 0};
  while (true) {
    const std::size_t hint = ZSTD_decompressStream(zstd.stream, &to, &in);
    if (ZSTD_isError(hint) != 0U) {
      return std::string("zstd data corrupt (") + ZSTD_getErrorName(hint) + ")";
    }
    if (hint == 0 && in.pos == in.size) break;  // the last frame is complete
    if (to.pos == to.size) {
      if (to.size == capacity)
        return "zstd data decompresses to more than the chunk's declared size";
      out.resize(std::min(capacity, 2 * out.size()));
      to = {out.data(), out.size(), to.pos};
    } else if (in.pos == in.size) {
      return "zstd data cut short (frame incomplete)";
    }
  }
  out.resize(to.pos);
  if (to.pos != declared) {
    return "zstd data decompresses to " + std::to_string(to.pos) + " bytes, the chunk declares " +
           std::to_string(declared);
  }
  return {};
}

}  // namespace

std::string decompress_chunk(ChunkContainer container, std::string_view compression,
                             std::string_view data, std::size_t uncompressed_size,
                             std::vector<char>& out) {
  const bool ros_bag = container == ChunkContainer::kRosBag;
  const bool none = ros_bag ? compression == "none" : compression.empty();
  if (!none && compression != "lz4" && compression != (ros_bag ? "bz2" : "zstd")) {
    if (ros_bag) {
      return "unknown compression '" + std::string(compression) + "' (expected none, bz2 or lz4)";
    }
    return "unknown compression '" + std::string(compression) +
           "' (expected \"\" (none), lz4 or zstd)";
  }
  // The declared size is checked against what the data can hold before it is allocated: a
  // corrupt header must not make a small file take a gigabyte. LZ4 expands a byte to at most
  // 255 (a match length grows by 255 per byte), so more than that is corrupt; bz2 and zstd grow
  // their buffer as the data decompresses.
  if (none && data.size() != uncompressed_size) {
    return "uncompressed chunk holds " + std::to_string(data.size()) + " bytes, its header " +
           "declares " + std::to_string(uncompressed_size);
  }
  if (compression == "lz4" && uncompressed_size / 255 > data.size()) {
    return "lz4 data of " + std::to_string(data.size()) + " bytes cannot hold the " +
           std::to_string(uncompressed_size) + " bytes its chunk declares";
  }
  if (compression == "bz2") return bz2_decompress(data, uncompressed_size, out);
  if (compression == "zstd") return zstd_decompress(data, uncompressed_size, out);
  out.resize(uncompressed_size);
  if (none) {
    if (!data.empty()) std::memcpy(out.data(), data.data(), data.size());
    return {};
  }
  return lz4_decompress(data, out);
}

std::string zstd_compress(std::string_view data, int level) {
  std::string out(ZSTD_compressBound(data.size()), '\0');
  const std::size_t size = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  if (ZSTD_isError(size) != 0U) throw std::runtime_error(ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

}  // namespace laserslam
