#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace laserslam {

// Decompresses the data of a ROS bag chunk into `out`, which is resized to `uncompressed_size`
// (the chunk header's `size`). `compression` is "none", "bz2" or "lz4" (the LZ4 frame format of
// roslz4). Returns an empty string on success, else what went wrong (for the caller's error).
std::string decompress_chunk(std::string_view compression, std::string_view data,
                             std::size_t uncompressed_size, std::vector<char>& out);

}  // namespace laserslam
