// Single images as PNG files (libpng), e.g. the output of an OffscreenRenderer.
#pragma once

#include <cstdint>
#include <string>

namespace forcesim::render {

// Writes width * height * 3 RGB bytes, rows top-down, as an 8-bit RGB PNG at `path`
// (replacing it). width, height [pixels] must be positive. Throws SimError naming the path
// on a bad size, a null image, or when libpng cannot write the file.
void WritePng(const std::string& path, int width, int height, const uint8_t* rgb_top_down);

}  // namespace forcesim::render