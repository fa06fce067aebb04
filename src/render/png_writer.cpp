#include "render/png_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

// The one translation unit with stb_image_write's implementation. STATIC keeps its symbols
// private, so they cannot clash with Debian's libstb (which Dear ImGui links for stb_truetype).
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace uav::render {
namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

bool fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

}  // namespace

std::vector<unsigned char> encodePng(const Image& image) {
  std::vector<unsigned char> bytes;
  if (!image.valid()) return bytes;
  bytes.reserve(image.rgb.size() / 4);
  // stb's encoder is deterministic: same pixels, same settings -> same bytes. Its settings
  // (compression level 8, adaptive filter) are private to this file (STATIC) and never changed.
  if (stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0) {
    bytes.clear();
  }
  return bytes;
}

bool writePng(const std::string& path, const Image& image, std::string* error) {
  if (!image.valid()) {
    return fail(error, "writePng " + path + ": invalid image " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + " with " +
                           std::to_string(image.rgb.size()) + " bytes");
  }
  const std::vector<unsigned char> bytes = encodePng(image);
  if (bytes.empty()) return fail(error, "writePng " + path + ": PNG encoding failed");
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) {
    return fail(error, "writePng: cannot open " + tmp + ": " + std::strerror(errno));
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    return fail(error, "writePng: cannot write " + tmp + ": " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return fail(error, "writePng: cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
  return true;
}

}  // namespace uav::render
