#include "renders/internal/image.h"

#include <png.h>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::renders::internal {

Colour Image::at(int column, int row) const {
  FB_CHECK(column >= 0 && column < width && row >= 0 && row < height);
  const std::size_t i = (static_cast<std::size_t>(row) * width + column) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void write_png(const Image& image, const std::string& path, bool fast) {
  FB_CHECK(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw base::InputError(path + ": cannot write PNG: " + why);
  }
}

}  // namespace faultbench::renders::internal
