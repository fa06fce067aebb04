#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace uav::render {

std::string ImageComparison::summary() const {
  if (!sameSize) return "image sizes differ";
  char text[160];
  std::snprintf(text, sizeof(text), "%zu bad pixels of %zu (%.4f%%), RMS %.3f, max diff %d",
                badPixels, pixels, 100.0 * badFraction, rms, maxChannelDiff);
  return text;
}

ImageComparison compareImages(const Image& actual, const Image& expected, int channelTolerance) {
  ImageComparison result;
  result.sameSize = actual.width == expected.width && actual.height == expected.height &&
                    actual.valid() && expected.valid();
  if (!result.sameSize) return result;
  result.pixels = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
  double sumSquares = 0.0;
  for (std::size_t i = 0; i < result.pixels; ++i) {
    bool bad = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(actual.rgb[3 * i + c]) - int(expected.rgb[3 * i + c]));
      sumSquares += double(diff) * diff;
      result.maxChannelDiff = std::max(result.maxChannelDiff, diff);
      bad = bad || diff > channelTolerance;
    }
    if (bad) ++result.badPixels;
  }
  result.badFraction = result.pixels ? double(result.badPixels) / double(result.pixels) : 0.0;
  result.rms = result.pixels ? std::sqrt(sumSquares / (3.0 * double(result.pixels))) : 0.0;
  return result;
}

Image diffImage(const Image& actual, const Image& expected, int channelTolerance) {
  if (actual.width != expected.width || actual.height != expected.height || !actual.valid() ||
      !expected.valid()) {
    return Image::filled(std::max(expected.width, 1), std::max(expected.height, 1), 255, 0, 0);
  }
  Image out{expected.width, expected.height, std::vector<std::uint8_t>(expected.rgb.size())};
  const std::size_t pixels = out.rgb.size() / 3;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* a = &actual.rgb[3 * i];
    const std::uint8_t* e = &expected.rgb[3 * i];
    int maxDiff = 0;
    for (int c = 0; c < 3; ++c) maxDiff = std::max(maxDiff, std::abs(int(a[c]) - int(e[c])));
    std::uint8_t* o = &out.rgb[3 * i];
    if (maxDiff > channelTolerance) {
      o[0] = 255;
      o[1] = 0;
      o[2] = 0;
    } else if (maxDiff > 0) {
      const int amplified = std::min(255, maxDiff * 10 + 100);
      o[0] = 0;
      o[1] = 0;
      o[2] = static_cast<std::uint8_t>(amplified);
    } else {
      // Grey, faded towards white, so the differences stand out.
      const int grey = (int(e[0]) * 3 + int(e[1]) * 6 + int(e[2])) / 10;
      const auto faded = static_cast<std::uint8_t>(255 - (255 - grey) / 3);
      o[0] = o[1] = o[2] = faded;
    }
  }
  return out;
}

}  // namespace uav::render
