#pragma once

#include <filesystem>
#include <string>

#include "laserslam/io/image.h"

namespace laserslam {

// Binary PGM (P5) and PNG (libpng). Writers are atomic (temp file + rename); readers throw
// InputError naming the file.
void write_pgm(const std::filesystem::path& path, const GrayImage& image);
GrayImage read_pgm(const std::filesystem::path& path);

void write_png(const std::filesystem::path& path, const GrayImage& image);
void write_png(const std::filesystem::path& path, const RgbImage& image);
// The PNG file's bytes, in memory (reports embed them).
std::string encode_png(const RgbImage& image);
// Reads any 8-bit PNG and converts it to gray (luminance) or RGB.
GrayImage read_png_gray(const std::filesystem::path& path);
RgbImage read_png_rgb(const std::filesystem::path& path);

}  // namespace laserslam
