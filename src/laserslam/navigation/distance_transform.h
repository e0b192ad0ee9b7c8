#pragma once

#include <cstdint>
#include <vector>

namespace laserslam {

// Exact Euclidean distance transform of a binary raster (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012): for every cell the squared distance, in cells, from
// its centre to the centre of the nearest blocked cell. O(width · height). Cells of a raster
// without any blocked cell get a huge value.
std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& blocked, int width,
                                              int height);

}  // namespace laserslam
