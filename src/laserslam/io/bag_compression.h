#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// The container a chunk comes from, which names its compressions.
enum class ChunkContainer {
  kRosBag,  // ROS 1 bag 2.0: "none", "bz2", "lz4" (the LZ4 frame format of roslz4)
  kMcap,    // MCAP: "" (none), "lz4" (LZ4 frame), "zstd" (Zstandard frame)
};

// Decompresses the data of a chunk into `out`, which is resized to `uncompressed_size` (the
// chunk header's). Returns an empty string on success, else what went wrong (for the caller's
// error), e.g. an unknown compression name. A declared size the data cannot hold is refused
// before it is allocated: a hostile header must not make a small file take a gigabyte.
std::string decompress_chunk(ChunkContainer container, std::string_view compression,
                             std::string_view data, std::size_t uncompressed_size,
                             std::vector<char>& out);

// Compresses `data` as one Zstandard frame (for MCAP chunks).
std::string zstd_compress(std::string_view data, int level);

}  // namespace laserslam
