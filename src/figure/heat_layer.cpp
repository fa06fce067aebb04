#include "figure/heat_layer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure/density_style.h"
#include "planner/parallel_for.h"

namespace uav::figure {
namespace {

/// The q-quantile of `v` (0 <= q <= 1), by nth_element on a copy: the same answer on every run.
double quantile(std::vector<double> v, double q) {
  const size_t k =
      std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

std::string decadeLabel(int exponent, int mantissa) {
  char text[32];
  if (exponent >= -3 && exponent <= 3) {
    const double v = mantissa * std::pow(10.0, exponent);
    std::snprintf(text, sizeof text, "%.*f", std::max(0, -exponent), v);
  } else {
    std::snprintf(text, sizeof text, "%de%d", mantissa, exponent);
  }
  return text;
}

}  // namespace

planner::Vec2 DensityGrid::cellCentre(int i, int j) const {
  const double w = (extentKm.xMaxKm - extentKm.xMinKm) / columns;
  const double h = (extentKm.yMaxKm - extentKm.yMinKm) / rows;
  return {extentKm.xMinKm + (i + 0.5) * w, extentKm.yMinKm + (j + 0.5) * h};
}

DensityGrid radarDensityGrid(const planner::Planner& planner, const render::ViewRect& view,
                             int columns, int rows) {
  DensityGrid g;
  g.extentKm = view;
  g.columns = columns;
  g.rows = rows;
  const size_t n = static_cast<size_t>(columns) * static_cast<size_t>(rows);
  g.density.assign(n, 0.0);
  std::vector<char> lethal(n, 0);  // not vector<bool>: rows are written from several threads
  const planner::ThreatSums& sums = planner.threatSums();
  const planner::ThreatIndex& index = planner.threatIndex();
  // One row per task; each cell is written once, so the grid does not depend on the threads.
  planner::parallelFor(static_cast<size_t>(rows), 0, [&](size_t j) {
    for (int i = 0; i < columns; ++i) {
      const planner::Vec2 c = g.cellCentre(i, static_cast<int>(j));
      const size_t k = j * static_cast<size_t>(columns) + static_cast<size_t>(i);
      g.density[k] = sums.radar(c);
      lethal[k] = index.lethal(c, c) ? 1 : 0;
    }
  });
  g.inKillZone.assign(lethal.begin(), lethal.end());
  return g;
}

std::optional<HeatRange> heatRange(const DensityGrid& grid) {
  std::vector<double> outside, all;
  for (size_t k = 0; k < grid.density.size(); ++k) {
    const double v = grid.density[k];
    if (!(v > 0.0) || !std::isfinite(v)) continue;
    all.push_back(std::log10(v));
    if (!grid.inKillZone[k]) outside.push_back(std::log10(v));
  }
  if (all.empty()) return std::nullopt;
  const std::vector<double>& v = outside.empty() ? all : outside;
  HeatRange r;
  r.highLog10 = quantile(v, 0.99);
  r.lowLog10 = std::max(quantile(v, 0.01), r.highLog10 - kHeatMaxDecades);
  if (r.highLog10 - r.lowLog10 < 1.0) r.lowLog10 = r.highLog10 - 1.0;
  return r;
}

std::vector<render::ColorBarTick> logTicks(const HeatRange& range) {
  const int first = static_cast<int>(std::ceil(range.lowLog10 - 1e-9));
  const int last = static_cast<int>(std::floor(range.highLog10 + 1e-9));
  std::vector<render::ColorBarTick> ticks;
  const int step = last - first + 1 > 7 ? 2 : 1;
  for (int e = first; e <= last; e += step)
    ticks.push_back({static_cast<float>(e), decadeLabel(e, 1)});
  if (ticks.size() < 3) {
    ticks.clear();
    for (int e = first - 1; e <= last; ++e) {
      for (int m : {1, 2, 5}) {
        const double at = e + std::log10(static_cast<double>(m));
        if (at >= range.lowLog10 - 1e-9 && at <= range.highLog10 + 1e-9)
          ticks.push_back({static_cast<float>(at), decadeLabel(e, m)});
      }
    }
  }
  return ticks;
}

int samplesPerAxis(double cellKm, double spacingKm) {
  if (!(spacingKm > 0.0)) return 1;
  return std::clamp(static_cast<int>(std::ceil(cellKm / spacingKm - 1e-9)), 1,
                    kHeatMaxSamplesPerAxis);
}

std::optional<render::HeatMap> radarHeatMap(const planner::Planner& planner,
                                            const render::ViewRect& view, int widthPx,
                                            int heightPx) {
  const double scale = estimatedPxPerKm(view, widthPx, heightPx);
  const double w = view.xMaxKm - view.xMinKm, h = view.yMaxKm - view.yMinKm;
  auto cells = [&](double km) {
    return std::clamp(static_cast<int>(std::ceil(km * scale / kHeatCellPx)), 16, 512);
  };
  const int columns = cells(w), rows = cells(h);
  const ScreenDensity density = screenDensity(planner, view, widthPx, heightPx);
  const double spacingKm =
      std::sqrt(w * h / static_cast<double>(std::max<size_t>(density.threatsInView, 1)));
  const int k = samplesPerAxis(std::max(w / columns, h / rows), spacingKm);
  const DensityGrid grid = radarDensityGrid(planner, view, columns * k, rows * k);
  const std::optional<HeatRange> range = heatRange(grid);
  if (!range) return std::nullopt;
  render::HeatMap heat;
  heat.columns = columns;
  heat.rows = rows;
  heat.extentKm = view;
  heat.low = static_cast<float>(range->lowLog10);
  heat.high = static_cast<float>(range->highLog10);
  heat.values.assign(static_cast<size_t>(columns) * static_cast<size_t>(rows), 0.0f);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      double sum = 0.0;
      for (int b = 0; b < k; ++b) {
        for (int a = 0; a < k; ++a) {
          const double v =
              grid.density[static_cast<size_t>(j * k + b) * grid.columns + (i * k + a)];
          // Clamped to the range (a sample on a radar is infinite, one in an empty corner 0):
          // the cell's colour is the mean of its samples' colours.
          const double l = v > 0.0 ? std::log10(v) : -INFINITY;
          sum += std::clamp(l, range->lowLog10, range->highLog10);
        }
      }
      heat.values[static_cast<size_t>(j) * columns + i] = static_cast<float>(sum / (k * k));
    }
  }
  heat.ticks = logTicks(*range);
  heat.title = "radar cost density \xCE\xA3 G/d^4, per km";
  return heat;
}

}  // namespace uav::figure
