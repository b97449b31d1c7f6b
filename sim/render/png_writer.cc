#include "sim/render/png_writer.h"

#include <png.h>

#include <cstring>

#include "sim/robot_layout.h"

namespace forcesim::render {

void WritePng(const std::string& path, int width, int height, const uint8_t* rgb_top_down) {
  if (width <= 0 || height <= 0)
    throw sim::SimError(path + ": PNG: size " + std::to_string(width) + "x" + std::to_string(height) +
                        " must be positive");
  if (!rgb_top_down) throw sim::SimError(path + ": PNG: no pixels");
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // A positive row stride means the first row in memory is the top one.
  const png_int_32 row_stride = 3 * width;
  const int ok = png_image_write_to_file(&image, path.c_str(), 0, rgb_top_down, row_stride, nullptr);
  const std::string message = image.message;
  png_image_free(&image);
  if (!ok) throw sim::SimError(path + ": PNG: cannot write: " + message);
}

}  // namespace forcesim::render