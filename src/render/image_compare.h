#pragma once

#include <cstddef>
#include <string>

#include "render/image.h"

namespace uav::render {

/// Result of comparing an actual image with an expected one, RGB only.
struct ImageComparison {
  bool sameSize = false;      ///< false: nothing else is meaningful
  std::size_t pixels = 0;     ///< pixels compared
  std::size_t badPixels = 0;  ///< pixels with some channel differing by more than the tolerance
  double badFraction = 0.0;   ///< badPixels / pixels, in [0, 1]
  double rms = 0.0;           ///< RMS channel difference over all channels, in 0..255 units
  int maxChannelDiff = 0;     ///< largest channel difference, 0..255

  /// True when the images match under a tolerance: at most `maxBadFraction` bad pixels and an
  /// RMS of at most `maxRms`.
  bool within(double maxBadFraction, double maxRms) const {
    return sameSize && badFraction <= maxBadFraction && rms <= maxRms;
  }
  /// One line for test logs, e.g. "12 bad pixels (0.0046%), RMS 0.12, max diff 40".
  std::string summary() const;
};

/// Compares RGB images; a pixel is bad when any channel differs by more than
/// `channelTolerance` (default 3 of 255).
ImageComparison compareImages(const Image& actual, const Image& expected, int channelTolerance = 3);

/// A diff picture for humans: the expected image greyed and faded, bad pixels pure red, pixels
/// that differ within tolerance in blue with the difference amplified ten times. Images of
/// different sizes give a red image of the expected size.
Image diffImage(const Image& actual, const Image& expected, int channelTolerance = 3);

}  // namespace uav::render
