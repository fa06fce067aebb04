#pragma once

#include <optional>
#include <string>

#include "render/image.h"

namespace uav::render {

/// Reads a PNG (any bit depth or colour type stb_image accepts) as RGB8; alpha is dropped
/// (not composited). Returns nullopt on failure; `error` (if given) names the file and cause.
std::optional<Image> readPng(const std::string& path, std::string* error = nullptr);

}  // namespace uav::render
