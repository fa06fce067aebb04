#pragma once

#include <string>
#include <vector>

#include "render/scene.h"

namespace uav::render {

/// An axis-aligned rectangle in pixels, origin top-left, y down.
struct PixelRect {
  float x0 = 0.0f;  ///< left, px
  float y0 = 0.0f;  ///< top, px
  float x1 = 0.0f;  ///< right, px
  float y1 = 0.0f;  ///< bottom, px

  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

/// A pixel position, origin top-left, y down.
struct PixelPoint {
  float x = 0.0f;
  float y = 0.0f;
};

/// Maps world km (y up) to figure pixels (y down) with one scale for both axes (1:1 aspect).
class PlotTransform {
 public:
  PlotTransform() = default;
  /// `view` maps exactly onto `plotArea`; the caller makes their aspect ratios match.
  PlotTransform(const ViewRect& view, const PixelRect& plotArea);

  /// Pixel position of a world point, in double so far-away points do not lose precision.
  void toPixel(double xKm, double yKm, double& xPx, double& yPx) const {
    xPx = originXPx_ + (xKm - view_.xMinKm) * pxPerKm_;
    yPx = originYPx_ - (yKm - view_.yMinKm) * pxPerKm_;
  }
  PixelPoint toPixel(const PointKm& p) const;
  /// Pixels per km.
  double pxPerKm() const { return pxPerKm_; }
  const PixelRect& plotArea() const { return plotArea_; }
  const ViewRect& view() const { return view_; }

 private:
  ViewRect view_;
  PixelRect plotArea_;
  double pxPerKm_ = 1.0;
  double originXPx_ = 0.0;  // pixel x of view_.xMinKm
  double originYPx_ = 0.0;  // pixel y of view_.yMinKm
};

/// A "nice" tick step (1, 2 or 5 x 10^k) giving about `targetCount` intervals over `rangeKm`.
double niceTickStep(double rangeKm, int targetCount);

/// Tick positions, km: the multiples of `stepKm` inside [minKm, maxKm] (with a tolerance of a
/// millionth of the step so the ends are kept despite rounding).
std::vector<double> tickPositions(double minKm, double maxKm, double stepKm);

/// A tick label with as many decimals as the step needs: 0, 20, 40 or 0.5, 1, 1.5. Never "-0".
std::string formatTick(double valueKm, double stepKm);

/// Tick steps for both axes: the scene's fixed step, or the nice step of the longer axis, so
/// both axes share one step.
double tickStepFor(const ViewRect& view, const AxisSettings& axes);

/// Text sizes the layout needs, measured with the real font, px.
struct LayoutMetrics {
  float fontPx = 13.0f;               ///< body text line height
  float titlePx = 16.0f;              ///< title line height
  float titleHeightPx = 0.0f;         ///< height of the title block; 0 = no title
  float maxYTickLabelWidthPx = 0.0f;  ///< widest y tick label
  float rightReservePx = 0.0f;        ///< room right of the plot for a colour bar; 0 = none
};

/// Where everything goes in a width x height figure.
struct PlotLayout {
  PixelRect plotArea;  ///< the axes box; shaped like the view (1:1 aspect)
  PlotTransform transform;
};

/// Computes margins for ticks, labels and title, then the largest plot area of the view's aspect
/// ratio that fits, centred in the space left.
PlotLayout computeLayout(int widthPx, int heightPx, const Scene& scene,
                         const LayoutMetrics& metrics);

}  // namespace uav::render
