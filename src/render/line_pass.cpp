#include "render/line_pass.h"

#include <algorithm>
#include <cmath>

namespace uav::render {
namespace {

constexpr const char* kCoverageVertex = R"(#version 330 core
layout(location = 0) in vec2 aCorner;
layout(location = 1) in vec4 aEnds;  // x0, y0, x1, y1 (px)
layout(location = 2) in vec2 aArc;   // arc length at the start, arc length of the polyline (px)
uniform vec2 uViewport;
uniform float uReach;  // how far the quad extends around the segment, px
out vec2 vLocal;       // x along the segment from its start, y across it (px)
flat out float vLength;
flat out vec2 vArc;
void main() {
  vec2 d = aEnds.zw - aEnds.xy;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  vLocal = vec2(mix(-uReach, len + uReach, aCorner.x), mix(-uReach, uReach, aCorner.y));
  vLength = len;
  vArc = aArc;
  vec2 p = aEnds.xy + dir * vLocal.x + normal * vLocal.y;
  gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* kCoverageFragment = R"(#version 330 core
in vec2 vLocal;
flat in float vLength;
flat in vec2 vArc;
uniform float uWidth;    // stroke width, px (at least 1)
uniform vec3 uPattern;   // dash length, period (px; 0 = solid), dotted (1) or not (0)
uniform float uAlpha;    // colour alpha times the thin-line fade
out vec4 outColor;
void main() {
  float halfWidth = 0.5 * uWidth;
  float along = clamp(vLocal.x, 0.0, vLength);
  float coverage;
  if (uPattern.y <= 0.0) {
    // Solid: capsule around the segment (round caps, round joins).
    coverage = clamp(halfWidth - length(vec2(vLocal.x - along, vLocal.y)) + 0.5, 0.0, 1.0);
  } else {
    float s = vArc.x + vLocal.x;  // arc length of this fragment along the polyline
    float period = uPattern.y;
    if (uPattern.z > 0.5) {
      // Dotted: round dots centred every period from the start, none past the end.
      float k = clamp(floor(s / period + 0.5), 0.0, floor(vArc.y / period + 1e-4));
      float radius = halfWidth;
      coverage = clamp(radius - length(vec2(s - k * period, vLocal.y)) + 0.5, 0.0, 1.0);
    } else {
      // Dashed: butt-ended dashes from the start, cut at both ends of the polyline.
      float on = uPattern.x;
      float x = mod(s - 0.5 * on, period);
      x = min(x, period - x);
      float alongCoverage = clamp(0.5 * on - x + 0.5, 0.0, 1.0);
      alongCoverage *= clamp(s + 0.5, 0.0, 1.0) * clamp(vArc.y - s + 0.5, 0.0, 1.0);
      float acrossCoverage = clamp(halfWidth - abs(vLocal.y) + 0.5, 0.0, 1.0);
      coverage = alongCoverage * acrossCoverage;
    }
  }
  if (coverage <= 0.0) discard;
  outColor = vec4(0.0, 0.0, 0.0, coverage * uAlpha);
}
)";

// Drawn over the same quads as the coverage step, blended with (DST_ALPHA, ONE_MINUS_DST_ALPHA)
// for colour and (ZERO, ZERO) for alpha: colour * coverage + dst * (1 - coverage), and the
// coverage is reset to 0, so a pixel under several quads is blended once and alpha is 0 again
// afterwards.
constexpr const char* kCompositeFragment = R"(#version 330 core
uniform vec3 uColor;
out vec4 outColor;
void main() { outColor = vec4(uColor, 0.0); }
)";

struct ScissorBox {
  int x = 0;
  int y = 0;  // GL: from the bottom
  int w = 0;
  int h = 0;
};

// Pixel rect (y down) -> GL scissor box (y up), rounded outwards and clamped to the viewport.
ScissorBox toScissor(const PixelRect& r, int viewportW, int viewportH) {
  const int x0 = std::clamp(static_cast<int>(std::floor(r.x0)), 0, viewportW);
  const int x1 = std::clamp(static_cast<int>(std::ceil(r.x1)), 0, viewportW);
  const int y0 = std::clamp(static_cast<int>(std::floor(r.y0)), 0, viewportH);
  const int y1 = std::clamp(static_cast<int>(std::ceil(r.y1)), 0, viewportH);
  return ScissorBox{x0, viewportH - y1, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return PixelRect{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                   std::min(a.y1, b.y1)};
}

}  // namespace

LinePass::LinePass()
    : coverage_("line coverage", kCoverageVertex, kCoverageFragment),
      composite_("line composite", kCoverageVertex, kCompositeFragment) {
  coverageViewport_ = coverage_.uniform("uViewport");
  coverageReach_ = coverage_.uniform("uReach");
  coverageWidth_ = coverage_.uniform("uWidth");
  coveragePattern_ = coverage_.uniform("uPattern");
  coverageAlpha_ = coverage_.uniform("uAlpha");
  compositeViewport_ = composite_.uniform("uViewport");
  compositeReach_ = composite_.uniform("uReach");
  compositeColor_ = composite_.uniform("uColor");
  segments_.bind();
  segments_.instanceAttribute(1, 4, sizeof(SegmentInstance), 0);
  segments_.instanceAttribute(2, 2, sizeof(SegmentInstance), 4 * sizeof(float));
  glBindVertexArray(0);
}

void LinePass::draw(const std::vector<LineBatch>& batches, const PixelRect& clip, int viewportW,
                    int viewportH) {
  if (batches.empty()) return;
  const float viewport[2] = {static_cast<float>(viewportW), static_cast<float>(viewportH)};
  const ScissorBox clipBox = toScissor(clip, viewportW, viewportH);
  glEnable(GL_BLEND);
  glEnable(GL_SCISSOR_TEST);
  glScissor(clipBox.x, clipBox.y, clipBox.w, clipBox.h);
  segments_.bind();
  for (const LineBatch& batch : batches) {
    const PixelRect area = intersect(batch.bounds, clip);
    if (batch.segments.empty() || area.x1 <= area.x0 || area.y1 <= area.y0) continue;
    float on = 0.0f;
    float period = 0.0f;
    dashPattern(batch.style, batch.widthPx, on, period);
    const float width = std::max(batch.widthPx, 1.0f);
    const float radius =
        batch.style == LineStyle::Dotted ? std::max(0.5f * batch.widthPx, 0.9f) : 0.5f * width;
    const float reach = radius + 1.5f;
    const auto bytes = batch.segments.size() * sizeof(SegmentInstance);
    const int count = static_cast<int>(batch.segments.size());

    // 1. Coverage into alpha (0 everywhere before), max-blended.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendEquation(GL_MAX);
    coverage_.use();
    glUniform2fv(coverageViewport_, 1, viewport);
    glUniform1f(coverageReach_, reach);
    glUniform1f(coverageWidth_, 2.0f * radius);
    glUniform3f(coveragePattern_, on, period, batch.style == LineStyle::Dotted ? 1.0f : 0.0f);
    glUniform1f(coverageAlpha_, batch.color.a * std::min(batch.widthPx, 1.0f));
    segments_.draw(batch.segments.data(), bytes, count);

    // 2. Composite the colour by that coverage over the same quads, resetting alpha to 0.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_ZERO, GL_ZERO);
    composite_.use();
    glUniform2fv(compositeViewport_, 1, viewport);
    glUniform1f(compositeReach_, reach);
    glUniform3f(compositeColor_, batch.color.r, batch.color.g, batch.color.b);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);  // same instance data
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glBlendEquation(GL_FUNC_ADD);
  glBindVertexArray(0);
}

}  // namespace uav::render
