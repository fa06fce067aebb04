#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace uav::render {

/// An RGB8 image, rows top-down, no padding: pixel (x, y) is at rgb[3 * (y * width + x)].
struct Image {
  int width = 0;                  ///< px
  int height = 0;                 ///< px
  std::vector<std::uint8_t> rgb;  ///< 3 * width * height bytes

  /// A width x height image filled with one colour.
  static Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b);

  /// Bytes the pixel buffer must hold.
  std::size_t byteCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  }
  /// True when the sizes are positive and the buffer holds exactly width * height pixels.
  bool valid() const { return width > 0 && height > 0 && rgb.size() == byteCount(); }

  /// Pointer to pixel (x, y); no bounds check.
  std::uint8_t* pixel(int x, int y) { return rgb.data() + offset(x, y); }
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + offset(x, y); }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           3;
  }
};

inline Image Image::filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image{width, height, {}};
  image.rgb.resize(image.byteCount());
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    image.rgb[i] = r;
    image.rgb[i + 1] = g;
    image.rgb[i + 2] = b;
  }
  return image;
}

}  // namespace uav::render
