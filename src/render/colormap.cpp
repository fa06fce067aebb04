#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace uav::render {
namespace {

// Magma at t = 0, 1/9, ..., 1 (matplotlib's _magma_data resampled to ten colours).
constexpr std::array<std::uint32_t, 10> kStops = {0x000004, 0x180F3E, 0x451077, 0x721F81, 0x9F2F7F,
                                                  0xCD4071, 0xF1605D, 0xFD9567, 0xFEC98D, 0xFCFDBF};

}  // namespace

Color magma(float t) {
  const float x = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(kStops.size() - 1);
  const int i = std::min(static_cast<int>(x), static_cast<int>(kStops.size()) - 2);
  const float f = x - static_cast<float>(i);
  const Color a = Color::hex(kStops[i]), b = Color::hex(kStops[i + 1]);
  return Color{a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0f};
}

std::array<std::uint8_t, 4 * kColormapSize> magmaTable() {
  std::array<std::uint8_t, 4 * kColormapSize> table{};
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
  for (int i = 0; i < kColormapSize; ++i) {
    const Color c = magma(static_cast<float>(i) / static_cast<float>(kColormapSize - 1));
    table[4 * i] = byte(c.r);
    table[4 * i + 1] = byte(c.g);
    table[4 * i + 2] = byte(c.b);
    table[4 * i + 3] = 255;
  }
  return table;
}

}  // namespace uav::render
