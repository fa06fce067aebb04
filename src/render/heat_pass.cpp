#include "render/heat_pass.h"

#include "render/colormap.h"

namespace uav::render {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aCorner;  // [0,1]^2; y = 0 at the top of the rectangle
uniform vec2 uViewport;
uniform vec4 uRect;  // x0, y0, x1, y1 (px, y down)
out vec2 vUv;        // x right, y up, in [0,1]
void main() {
  vec2 p = mix(uRect.xy, uRect.zw, aCorner);
  vUv = vec2(aCorner.x, 1.0 - aCorner.y);
  gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uValues;    // R32F cells, row 0 at the bottom
uniform sampler2D uColormap;  // RGBA8, 256 x 1
uniform int uMode;            // 0: the map's cells; 1: the colour bar (low at the bottom)
uniform vec2 uRange;          // low, high
out vec4 outColor;
void main() {
  float t = uMode == 0 ? (texture(uValues, vUv).r - uRange.x) / (uRange.y - uRange.x) : vUv.y;
  t = clamp(t, 0.0, 1.0);
  // Texel centres: t = 0 and 1 hit the first and last entry exactly.
  vec3 c = texture(uColormap, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  outColor = vec4(c, 1.0);
}
)";

}  // namespace

HeatPass::HeatPass() : program_("heat", kVertex, kFragment) {
  viewportUniform_ = program_.uniform("uViewport");
  rectUniform_ = program_.uniform("uRect");
  modeUniform_ = program_.uniform("uMode");
  rangeUniform_ = program_.uniform("uRange");
  valuesUniform_ = program_.uniform("uValues");
  colormapUniform_ = program_.uniform("uColormap");

  const auto table = magmaTable();
  glGenTextures(1, &colormap_);
  glBindTexture(GL_TEXTURE_2D, colormap_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kColormapSize, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               table.data());
  setTextureSampling(GL_LINEAR);
  glGenTextures(1, &values_);
  glBindTexture(GL_TEXTURE_2D, values_);
  setTextureSampling(GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
}

HeatPass::~HeatPass() {
  glDeleteTextures(1, &values_);
  glDeleteTextures(1, &colormap_);
}

void HeatPass::drawMap(const HeatMap& heat, const PixelRect& extentPx, int viewportW,
                       int viewportH) {
  if (heat.columns <= 0 || heat.rows <= 0 ||
      heat.values.size() != static_cast<size_t>(heat.columns) * static_cast<size_t>(heat.rows))
    return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, values_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, heat.columns, heat.rows, 0, GL_RED, GL_FLOAT,
               heat.values.data());
  const float high = heat.high > heat.low ? heat.high : heat.low + 1.0f;
  drawRect(extentPx, 0, heat.low, high, viewportW, viewportH);
}

void HeatPass::drawBar(const PixelRect& bar, int viewportW, int viewportH) {
  drawRect(bar, 1, 0.0f, 1.0f, viewportW, viewportH);
}

void HeatPass::drawRect(const PixelRect& rect, int mode, float low, float high, int viewportW,
                        int viewportH) {
  program_.use();
  glUniform2f(viewportUniform_, static_cast<float>(viewportW), static_cast<float>(viewportH));
  glUniform4f(rectUniform_, rect.x0, rect.y0, rect.x1, rect.y1);
  glUniform1i(modeUniform_, mode);
  glUniform2f(rangeUniform_, low, high);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, values_);
  glUniform1i(valuesUniform_, 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, colormap_);
  glUniform1i(colormapUniform_, 1);
  glDisable(GL_BLEND);
  quad_.draw();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  // ImGui's backend binds its font texture on unit 0 and expects it active.
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace uav::render
