// PNG files of rendered images (written as 8-bit RGB: backgrounds are opaque).
#pragma once

#include <string>

#include "render/image/image.h"

namespace gengrasp::render {

// Writes `image` as a PNG, atomically. Throws InputError naming the path.
void write_png(const Image& image, const std::string& path);

// Reads a PNG (or any image OpenCV reads) as RGBA. Throws InputError naming the path.
Image read_png(const std::string& path);

}  // namespace gengrasp::render
