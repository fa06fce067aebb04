#pragma once

#include <cstdint>

namespace uav::render {

/// Straight (not premultiplied) RGBA colour, each channel in [0, 1].
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  /// Colour from 0xRRGGBB and an alpha in [0, 1].
  static constexpr Color hex(std::uint32_t rgb, float alpha = 1.0f) {
    return Color{static_cast<float>((rgb >> 16) & 0xFF) / 255.0f,
                 static_cast<float>((rgb >> 8) & 0xFF) / 255.0f,
                 static_cast<float>(rgb & 0xFF) / 255.0f, alpha};
  }

  /// The same colour with another alpha in [0, 1].
  constexpr Color withAlpha(float alpha) const { return Color{r, g, b, alpha}; }

  /// True when the colour draws nothing (alpha 0).
  constexpr bool invisible() const { return a <= 0.0f; }

  friend constexpr bool operator==(const Color&, const Color&) = default;
};

}  // namespace uav::render
