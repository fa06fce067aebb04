#pragma once

#include <string>

#include "render/image.h"
#include "render/image_compare.h"

/// Golden-image checks for GoogleTest, shared by every test directory.
///
/// Goldens live under tests/golden/ (e.g. "render/figure_512.png"). Comparison: RGB only; a
/// pixel is bad when any channel differs by more than 3 (of 255); a test fails when more than
/// 0.1% of the pixels are bad or the RMS channel difference exceeds 1.0. On failure the actual,
/// expected and an amplified diff image are written to the build tree (golden-failures/) and
/// their paths printed.
///
/// Updating is deliberate: with UAVSIM_UPDATE_GOLDEN=1 the golden is (re)written instead of
/// compared; that is refused (the test fails) when CI is set.
namespace uav::testing {

/// Tolerance of golden comparisons.
struct GoldenTolerance {
  int channel = 3;                ///< per-channel difference that makes a pixel bad, 0..255
  double maxBadFraction = 0.001;  ///< 0.1 % of the pixels
  double maxRms = 1.0;            ///< RMS channel difference, 0..255 units
};

/// Absolute path of golden `name` (relative to tests/golden/).
std::string goldenPath(const std::string& name);

/// Directory where failing comparisons leave their images.
std::string goldenFailureDir();

/// Compares `actual` with golden `name` and returns the comparison (sameSize false when the
/// golden is missing or unreadable).
render::ImageComparison compareWithGolden(const render::Image& actual, const std::string& name,
                                          const GoldenTolerance& tolerance = {});

/// GoogleTest check: `actual` matches golden `name` within `tolerance`, or (under
/// UAVSIM_UPDATE_GOLDEN=1, outside CI) becomes the golden. Adds a failure with the statistics and
/// the paths of the actual/expected/diff images otherwise.
void expectMatchesGolden(const render::Image& actual, const std::string& name,
                         const GoldenTolerance& tolerance = {});

}  // namespace uav::testing
