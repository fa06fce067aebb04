#pragma once
/// The colour map of heat maps: magma (van der Walt and Smith, matplotlib), which rises evenly
/// in lightness from black through purple and red to pale yellow, stays readable in grey print
/// and for colour-blind readers, and has no green: the figure's green and red tracks, its grey
/// edges and dark markers read over every part of it.
#include <array>
#include <cstdint>

#include "render/color.h"

namespace uav::render {

/// Entries of the table the heat pass uploads.
inline constexpr int kColormapSize = 256;

/// Magma at t in [0, 1] (clamped): black at 0, red-purple at 0.5, pale yellow at 1. Linear in
/// sRGB between ten published stops.
Color magma(float t);

/// magma() sampled at kColormapSize evenly spaced t, RGBA8 (alpha 255).
std::array<std::uint8_t, 4 * kColormapSize> magmaTable();

}  // namespace uav::render
