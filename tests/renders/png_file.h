#pragma once
// A PNG file read back with libpng, for the tests that check what a plot or a render drew.

#include <png.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace faultbench::renders {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
  bool ok = false;                // a valid PNG was read

  std::size_t count(std::uint8_t r, std::uint8_t g, std::uint8_t b, int tolerance = 0) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      if (std::abs(rgb[i] - r) <= tolerance && std::abs(rgb[i + 1] - g) <= tolerance &&
          std::abs(rgb[i + 2] - b) <= tolerance) {
        ++n;
      }
    }
    return n;
  }
};

inline PngImage read_png(const std::string& path) {
  PngImage out;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  out.ok = png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) != 0;
  return out;
}

}  // namespace faultbench::renders
