#include "render/coverage_pass.h"

namespace uav::render {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aCorner;  // [0,1]^2, y = 0 at the top
uniform vec2 uViewport;
uniform vec4 uRect;  // x0, y0, x1, y1 (px, y down)
out vec2 vUv;        // texture row 0 = the raster's top row
void main() {
  vec2 p = mix(uRect.xy, uRect.zw, aCorner);
  vUv = aCorner;
  gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uAlpha;
uniform vec3 uColor;
out vec4 outColor;
void main() {
  float a = texture(uAlpha, vUv).r;
  if (a <= 0.0) discard;
  outColor = vec4(uColor * a, a);
}
)";

}  // namespace

CoveragePass::CoveragePass() : program_("coverage", kVertex, kFragment) {
  viewportUniform_ = program_.uniform("uViewport");
  rectUniform_ = program_.uniform("uRect");
  colorUniform_ = program_.uniform("uColor");
  alphaUniform_ = program_.uniform("uAlpha");
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  // One texel per pixel, sampled at pixel centres: nearest, never interpolated.
  setTextureSampling(GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

CoveragePass::~CoveragePass() {
  glDeleteTextures(1, &texture_);
}

void CoveragePass::draw(const CoverageRaster& raster, const std::vector<std::uint8_t>& alpha,
                        const Color& color, int viewportW, int viewportH) {
  if (raster.width() <= 0 || raster.height() <= 0) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, raster.width(), raster.height(), 0, GL_RED,
               GL_UNSIGNED_BYTE, alpha.data());
  program_.use();
  glUniform2f(viewportUniform_, static_cast<float>(viewportW), static_cast<float>(viewportH));
  const float x0 = static_cast<float>(raster.x0()), y0 = static_cast<float>(raster.y0());
  glUniform4f(rectUniform_, x0, y0, x0 + static_cast<float>(raster.width()),
              y0 + static_cast<float>(raster.height()));
  glUniform3f(colorUniform_, color.r, color.g, color.b);
  glUniform1i(alphaUniform_, 0);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  quad_.draw();
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace uav::render
