#pragma once

#include <string>

#include "render/image.h"

namespace uav::render {

/// Reads a PNG (any bit depth or colour type stb_image accepts) as RGB8; alpha is dropped
/// (not composited). Throws io::InputError naming the file and why it cannot be read.
Image readPng(const std::string& path);

}  // namespace uav::render
