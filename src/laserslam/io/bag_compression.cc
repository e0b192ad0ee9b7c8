#include "laserslam/io/bag_compression.h"

#include <bzlib.h>
#include <lz4frame.h>
#include <zstd.h>
#include <zstd_errors.h>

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

std::string zstd_decompress(std::string_view data, std::vector<char>& out) {
  const std::size_t size = ZSTD_decompress(out.data(), out.size(), data.data(), data.size());
  if (ZSTD_isError(size) != 0U) {
    if (ZSTD_getErrorCode(size) == ZSTD_error_dstSize_tooSmall)
      return "zstd data decompresses to more than the chunk's declared size";
    return std::string("zstd data corrupt (") + ZSTD_getErrorName(size) + ")";
  }
  if (size != out.size()) {
    return "zstd data decompresses to " + std::to_string(size) + " bytes, the chunk declares " +
           std::to_string(out.size());
  }
  return {};
}

std::string copy_uncompressed(std::string_view data, std::vector<char>& out) {
  if (data.size() != out.size()) {
    return "uncompressed chunk holds " + std::to_string(data.size()) + " bytes, its header " +
           "declares " + std::to_string(out.size());
  }
  if (!data.empty()) std::memcpy(out.data(), data.data(), data.size());
  return {};
}

std::string bz2_decompress(std::string_view data, std::vector<char>& out) {
  if (data.size() > UINT_MAX || out.size() > UINT_MAX) return "bz2 chunk too large";
  auto out_size = static_cast<unsigned>(out.size());
  // bzlib takes non-const pointers but does not write through the source.
  const int status =
      BZ2_bzBuffToBuffDecompress(out.data(), &out_size, const_cast<char*>(data.data()),
                                 static_cast<unsigned>(data.size()), 0, 0);
  if (status != BZ_OK) return bz2_problem(status);
  if (out_size != out.size()) {
    return "bz2 data decompresses to " + std::to_string(out_size) + " bytes, the chunk declares " +
           std::to_string(out.size());
  }
  return {};
}

}  // namespace

std::string decompress_chunk(ChunkContainer container, std::string_view compression,
                             std::string_view data, std::size_t uncompressed_size,
                             std::vector<char>& out) {
  out.resize(uncompressed_size);
  if (container == ChunkContainer::kRosBag) {
    if (compression == "none") return copy_uncompressed(data, out);
    if (compression == "bz2") return bz2_decompress(data, out);
    if (compression == "lz4") return lz4_decompress(data, out);
    return "unknown compression '" + std::string(compression) + "' (expected none, bz2 or lz4)";
  }
  if (compression.empty()) return copy_uncompressed(data, out);
  if (compression == "zstd") return zstd_decompress(data, out);
  if (compression == "lz4") return lz4_decompress(data, out);
  return "unknown compression '" + std::string(compression) +
         "' (expected \"\" (none), lz4 or zstd)";
}

std::string zstd_compress(std::string_view data, int level) {
  std::string out(ZSTD_compressBound(data.size()), '\0');
  const std::size_t size = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  if (ZSTD_isError(size) != 0U) throw std::runtime_error(ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

}  // namespace laserslam
