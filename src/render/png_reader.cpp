#include "render/png_reader.h"

#include <cstring>

#include "io/errors.h"

// The one translation unit with stb_image's implementation; STATIC keeps its symbols private
// (Debian's libstb, linked for Dear ImGui, exports the same names). PNG only.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO_WRITE
#include <stb/stb_image.h>

namespace uav::render {

Image readPng(const std::string& path) {
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (pixels == nullptr) {
    const char* why = stbi_failure_reason();
    throw io::InputError({path + ": cannot read the PNG: " + (why ? why : "unknown reason")});
  }
  Image image{width, height, {}};
  image.rgb.resize(image.byteCount());
  std::memcpy(image.rgb.data(), pixels, image.rgb.size());
  stbi_image_free(pixels);
  return image;
}

}  // namespace uav::render
