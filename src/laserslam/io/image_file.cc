#include "laserslam/io/image_file.h"

#include <png.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"

namespace laserslam {
namespace {

void skip_pgm_whitespace_and_comments(std::istream& in) {
  while (true) {
    const int c = in.peek();
    if (c == '#') {
      std::string ignored;
      std::getline(in, ignored);
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      in.get();
    } else {
      return;
    }
  }
}

int read_pgm_header_number(std::istream& in, const std::string& path, const char* field) {
  skip_pgm_whitespace_and_comments(in);
  int value = -1;
  if (!(in >> value) || value < 0) throw InputError(path, 0, "PGM", std::string("bad ") + field);
  return value;
}

// libpng's simplified API encodes into memory; the bytes are then written atomically.
void write_png_rows(const std::filesystem::path& path, int width, int height, png_uint_32 format,
                    const std::uint8_t* pixels) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr) == 0) {
    throw OutputError(path.string(), std::string("PNG encoding failed: ") + image.message);
  }
  std::string buffer(size, '\0');
  if (png_image_write_to_memory(&image, buffer.data(), &size, 0, pixels, 0, nullptr) == 0) {
    throw OutputError(path.string(), std::string("PNG encoding failed: ") + image.message);
  }
  buffer.resize(size);
  write_file_atomically(path, buffer);
}

struct DecodedPng {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

DecodedPng read_png_as_rgb(const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    throw InputError(path.string(), 0, "PNG", image.message);
  }
  image.format = PNG_FORMAT_RGB;
  // libpng accepts up to 1e6 x 1e6 pixels; a header announcing more than this (a 16k x 16k
  // map), or more than the file's bytes can hold (deflate expands at most 1032:1, a 1-bit pixel
  // takes 1/8 byte), is refused before the pixels' memory is allocated.
  constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 28U;
  std::error_code error;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, error);
  const std::uint64_t pixels = static_cast<std::uint64_t>(image.width) * image.height;
  if (pixels > kMaxPixels || pixels > 8 * 1032 * file_bytes) {
    png_image_free(&image);
    throw InputError(path.string(), 0, "PNG",
                     "announces " + std::to_string(image.width) + " x " +
                         std::to_string(image.height) +
                         " pixels, more than laserslam reads or the file can hold");
  }
  DecodedPng decoded;
  decoded.width = static_cast<int>(image.width);
  decoded.height = static_cast<int>(image.height);
  decoded.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, decoded.rgb.data(), 0, nullptr) == 0) {
    const std::string message = image.message;
    png_image_free(&image);
    throw InputError(path.string(), 0, "PNG", message);
  }
  return decoded;
}

}  // namespace

void write_pgm(const std::filesystem::path& path, const GrayImage& image) {
  AtomicFile file(path);
  file.stream() << "P5\n" << image.width << " " << image.height << "\n255\n";
  file.stream().write(reinterpret_cast<const char*>(image.pixels.data()),
                      static_cast<std::streamsize>(image.pixels.size()));
  file.commit();
}

GrayImage read_pgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "no such file");
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") {
    throw InputError(path.string(), 0, "PGM", "not a PGM file (magic '" + magic + "')");
  }
  const int width = read_pgm_header_number(in, path.string(), "width");
  const int height = read_pgm_header_number(in, path.string(), "height");
  const int max_value = read_pgm_header_number(in, path.string(), "maxval");
  if (max_value <= 0 || max_value > 255) {
    throw InputError(path.string(), 0, "PGM", "only 8-bit PGM is supported");
  }
  // Every pixel takes at least a byte of the file: a header announcing more is cut short or
  // corrupt, and must not allocate its announced size.
  std::error_code error;
  const auto file_bytes = std::filesystem::file_size(path, error);
  if (static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height) > file_bytes) {
    throw InputError(path.string(), 0, "PGM", "pixel data truncated");
  }
  GrayImage image(width, height);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    in.read(reinterpret_cast<char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
    if (in.gcount() != static_cast<std::streamsize>(image.pixels.size())) {
      throw InputError(path.string(), 0, "PGM", "pixel data truncated");
    }
  } else {
    for (auto& pixel : image.pixels) {
      const int value = read_pgm_header_number(in, path.string(), "pixel");
      if (value > max_value) throw InputError(path.string(), 0, "PGM", "pixel above maxval");
      pixel = static_cast<std::uint8_t>(value * 255 / max_value);
    }
  }
  return image;
}

void write_png(const std::filesystem::path& path, const GrayImage& image) {
  write_png_rows(path, image.width, image.height, PNG_FORMAT_GRAY, image.pixels.data());
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  write_png_rows(path, image.width, image.height, PNG_FORMAT_RGB, image.pixels.data());
}

RgbImage read_png_rgb(const std::filesystem::path& path) {
  DecodedPng decoded = read_png_as_rgb(path);
  RgbImage image;
  image.width = decoded.width;
  image.height = decoded.height;
  image.pixels = std::move(decoded.rgb);
  return image;
}

GrayImage read_png_gray(const std::filesystem::path& path) {
  const RgbImage rgb = read_png_rgb(path);
  GrayImage gray(rgb.width, rgb.height);
  for (std::size_t i = 0; i < gray.pixels.size(); ++i) {
    const int luminance =
        (299 * rgb.pixels[3 * i] + 587 * rgb.pixels[3 * i + 1] + 114 * rgb.pixels[3 * i + 2]) /
        1000;
    gray.pixels[i] = static_cast<std::uint8_t>(luminance);
  }
  return gray;
}

}  // namespace laserslam
