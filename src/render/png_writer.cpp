#include "render/png_writer.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.h"

namespace {

// Deflate for stb_image_write: zlib at level 3 is about four times faster than stb's own
// compressor on figures (12 ms instead of 50 ms for 1024x1024) at the same size. zlib's output
// is fixed for a given version and level, so PNG bytes stay deterministic.
constexpr int kZlibLevel = 3;

unsigned char* zlibCompress(unsigned char* data, int length, int* outLength, int /*quality*/) {
  uLongf size = compressBound(static_cast<uLong>(length));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (out == nullptr) return nullptr;
  if (compress2(out, &size, data, static_cast<uLong>(length), kZlibLevel) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *outLength = static_cast<int>(size);
  return out;
}

}  // namespace

// The one translation unit with stb_image_write's implementation. STATIC keeps its symbols
// private, so they cannot clash with Debian's libstb (which Dear ImGui links for stb_truetype).
#define STBIW_ZLIB_COMPRESS zlibCompress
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

}  // namespace

std::vector<unsigned char> encodePng(const Image& image) {
  std::vector<unsigned char> bytes;
  if (!image.valid()) return bytes;
  bytes.reserve(image.rgb.size() / 4);
  // Deterministic: same pixels -> same bytes. Always the "Up" row filter: on figures (rows
  // mostly equal to the row above) it compresses as well as stb's per-row filter search, which
  // costs more than the deflate itself. The setting is private to this file (STATIC) and set
  // once, thread-safely, before the first encode.
  static const bool filterSet = (stbi_write_force_png_filter = 2, true);
  (void)filterSet;
  if (stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0) {
    bytes.clear();
  }
  return bytes;
}

void writePng(const std::string& path, const Image& image) {
  if (!image.valid()) {
    throw std::invalid_argument("writePng " + path + ": invalid image " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " with " + std::to_string(image.rgb.size()) + " bytes");
  }
  const std::vector<unsigned char> bytes = encodePng(image);
  // stb fails only where it cannot allocate: the output, not the input, is what cannot be made.
  if (bytes.empty()) throw io::OutputError(path + ": PNG encoding failed");
  io::writeFileAtomically(path, bytes.data(), bytes.size());
}

}  // namespace uav::render
