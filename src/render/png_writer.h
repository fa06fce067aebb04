#pragma once

#include <string>
#include <vector>

#include "render/image.h"

namespace uav::render {

/// Encodes `image` as an 8-bit RGB PNG (stb_image_write, fixed settings: the same pixels always
/// give the same bytes) and writes it whole or not at all (io::writeFileAtomically). Throws
/// io::OutputError naming the path when it cannot be written, std::invalid_argument for an
/// image without pixels.
void writePng(const std::string& path, const Image& image);

/// Encodes `image` as PNG bytes in memory (the exact bytes writePng writes).
std::vector<unsigned char> encodePng(const Image& image);

}  // namespace uav::render
