#include "render/plot_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uav::render {

PlotTransform::PlotTransform(const ViewRect& view, const PixelRect& plotArea)
    : view_(view), plotArea_(plotArea) {
  const double rangeX = std::max(view.xMaxKm - view.xMinKm, 1e-12);
  const double rangeY = std::max(view.yMaxKm - view.yMinKm, 1e-12);
  pxPerKm_ = std::min(plotArea.width() / rangeX, plotArea.height() / rangeY);
  originXPx_ = plotArea.x0;
  originYPx_ = plotArea.y1;
}

PixelPoint PlotTransform::toPixel(const PointKm& p) const {
  double x = 0.0;
  double y = 0.0;
  toPixel(p.x(), p.y(), x, y);
  return PixelPoint{static_cast<float>(x), static_cast<float>(y)};
}

double niceTickStep(double rangeKm, int targetCount) {
  if (!(rangeKm > 0.0) || !std::isfinite(rangeKm)) return 1.0;
  const double raw = rangeKm / std::max(targetCount, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  // Thresholds at the geometric means of 1-2, 2-5 and 5-10.
  double nice = 10.0;
  if (fraction < 1.4142) {
    nice = 1.0;
  } else if (fraction < 3.1623) {
    nice = 2.0;
  } else if (fraction < 7.0711) {
    nice = 5.0;
  }
  return nice * magnitude;
}

std::vector<double> tickPositions(double minKm, double maxKm, double stepKm) {
  std::vector<double> ticks;
  if (!(stepKm > 0.0) || !(maxKm >= minKm)) return ticks;
  const double eps = stepKm * 1e-6;
  const double first = std::ceil((minKm - eps) / stepKm);
  const double last = std::floor((maxKm + eps) / stepKm);
  if (last - first > 1000.0) return ticks;  // a step far too small for the range: no ticks
  for (double k = first; k <= last; k += 1.0) ticks.push_back(k * stepKm);
  return ticks;
}

std::string formatTick(double valueKm, double stepKm) {
  int decimals = 0;
  if (stepKm > 0.0 && stepKm < 1.0) {
    decimals = static_cast<int>(std::ceil(-std::log10(stepKm) - 1e-9));
    // Steps like 0.25 need one more digit than their magnitude says.
    const double scaled = stepKm * std::pow(10.0, decimals);
    if (std::fabs(scaled - std::round(scaled)) > 1e-6) ++decimals;
  }
  if (std::fabs(valueKm) < stepKm * 1e-6) valueKm = 0.0;  // no "-0"
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", std::clamp(decimals, 0, 9), valueKm);
  return text;
}

double tickStepFor(const ViewRect& view, const AxisSettings& axes) {
  if (axes.tickStepKm > 0.0) return axes.tickStepKm;
  const double range = std::max(view.xMaxKm - view.xMinKm, view.yMaxKm - view.yMinKm);
  return niceTickStep(range, axes.targetTickCount);
}

PlotLayout computeLayout(int widthPx, int heightPx, const Scene& scene,
                         const LayoutMetrics& metrics) {
  const float f = metrics.fontPx;
  float left = 0.8f * f;
  float right = 0.8f * f;
  float top = 0.8f * f;
  float bottom = 0.8f * f;
  if (scene.axes.show) {
    // Tick labels sit outside the box: y labels left of it, x labels below it; the axis labels
    // outside those. Half a tick label overhangs the top and right ends.
    left = 0.5f * f + (scene.axes.yLabel.empty() ? 0.0f : 1.5f * f) + metrics.maxYTickLabelWidthPx +
           0.5f * f;
    bottom = 0.45f * f + f + (scene.axes.xLabel.empty() ? 0.0f : 1.45f * f) + 0.6f * f;
    right = 1.6f * f;
    top = 1.0f * f;
  }
  if (metrics.titleHeightPx > 0.0f) top = metrics.titleHeightPx + 1.1f * f;
  right += metrics.rightReservePx;

  const float availW = std::max(static_cast<float>(widthPx) - left - right, 1.0f);
  const float availH = std::max(static_cast<float>(heightPx) - top - bottom, 1.0f);
  const double rangeX = std::max(scene.view.xMaxKm - scene.view.xMinKm, 1e-12);
  const double rangeY = std::max(scene.view.yMaxKm - scene.view.yMinKm, 1e-12);
  const double scale = std::min(availW / rangeX, availH / rangeY);
  const float plotW = static_cast<float>(std::max(1.0, std::round(rangeX * scale)));
  const float plotH = static_cast<float>(std::max(1.0, std::round(rangeY * scale)));
  // Centre in the space left; whole pixels so the 1 px box is crisp.
  const float x0 = std::round(left + (availW - plotW) * 0.5f);
  const float y0 = std::round(top + (availH - plotH) * 0.5f);

  PlotLayout layout;
  layout.plotArea = PixelRect{x0, y0, x0 + plotW, y0 + plotH};
  layout.transform = PlotTransform(scene.view, layout.plotArea);
  return layout;
}

}  // namespace uav::render
