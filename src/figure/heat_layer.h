#pragma once
/// The threat field as a heat map under the figure (`--show heat`): the radar cost density
/// sum_i G_i / d_i^4 (the integrand of the paper's equation 1, per km flown) from the planner's
/// own threat sums (exact loops up to 1,000 threats, the FFT split sums above, within 1e-6),
/// log-scaled, on a grid of cells a few pixels wide, with a colour bar.
#include <optional>
#include <vector>

#include "planner/planner.h"
#include "render/scene.h"

namespace uav::figure {

/// Largest cell of the grid on screen, px (estimated): the GPU interpolates between cell
/// centres, so at this size the map is smooth and costs a sixteenth of one sum per pixel.
inline constexpr double kHeatCellPx = 4.0;
/// Most decades the colour map spans: below that a reader no longer compares colours, and the
/// empty corners of a field would take the map's whole lower half.
inline constexpr double kHeatMaxDecades = 5.0;
/// Most samples per cell along each axis. Where threats are closer together than a cell is
/// wide, one sample per cell would alias (whether a cell centre falls near a threat is luck, and
/// the map turns to noise): a cell then shows the mean of up to 3 x 3 samples' log densities,
/// each clamped to the colour range.
inline constexpr int kHeatMaxSamplesPerAxis = 3;

/// The density on a grid of samples over a rectangle: sample (i, j) (column i from xMin, row j
/// from yMin) is at the centre of its cell, cellCentre(i, j); density[j * columns + i].
struct DensityGrid {
  render::ViewRect extentKm;
  int columns = 0, rows = 0;
  std::vector<double> density;   ///< sum G / d^4, per km
  std::vector<bool> inKillZone;  ///< the centre is inside some radar's kill circle
  planner::Vec2 cellCentre(int i, int j) const;
};

/// The grid of `columns` x `rows` cells over `view`, evaluated on the machine's cores.
DensityGrid radarDensityGrid(const planner::Planner& planner, const render::ViewRect& view,
                             int columns, int rows);

/// log10 range of the colour map: from the 1st to the 99th percentile of the cells outside
/// every kill zone (inside one the density is huge and the zone is lethal whatever its value:
/// those cells take the top colour), at most kHeatMaxDecades and at least one decade wide.
/// None when no cell has a positive finite density.
struct HeatRange {
  double lowLog10 = 0.0, highLog10 = 1.0;
};
std::optional<HeatRange> heatRange(const DensityGrid& grid);

/// Ticks at the powers of ten within the range (every second one past seven; 2 and 5 times
/// them when fewer than three fit), labelled "0.01", "1", "100" or "1e-6", "1e4".
std::vector<render::ColorBarTick> logTicks(const HeatRange& range);

/// Samples per cell along each axis for cells `cellKm` wide over threats `spacingKm` apart:
/// 1 while the threats are at least a cell apart, up to kHeatMaxSamplesPerAxis.
int samplesPerAxis(double cellKm, double spacingKm);

/// The heat map of the planner's radars over `view` for a widthPx x heightPx figure: cells of at
/// most kHeatCellPx, each the mean log10 density of its samples (samplesPerAxis) clamped to the
/// colour range (heatRange of all samples); none when the field has no radar density to show.
std::optional<render::HeatMap> radarHeatMap(const planner::Planner& planner,
                                            const render::ViewRect& view, int widthPx,
                                            int heightPx);

}  // namespace uav::figure
