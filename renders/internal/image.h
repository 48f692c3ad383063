#pragma once
// An RGB image in memory and its PNG file (libpng): what a render produces.

#include <cstdint>
#include <string>
#include <vector>

#include "renders/internal/plot.h"

namespace faultbench::renders::internal {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major from the top-left corner, 3 bytes a pixel

  Colour at(int column, int row) const;  // FB_CHECKs that the pixel is inside
};

// Writes `image` as an 8-bit RGB PNG; `fast` trades size for speed (frames of a sequence).
// Throws base::InputError naming the file when it cannot.
void write_png(const Image& image, const std::string& path, bool fast = false);

}  // namespace faultbench::renders::internal
