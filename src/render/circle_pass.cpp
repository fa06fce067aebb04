#include "render/circle_pass.h"

namespace uav::render {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aCorner;
layout(location = 1) in vec4 aGeometry;  // centre x, y, radius, stroke width (px)
layout(location = 2) in vec4 aFill;
layout(location = 3) in vec4 aStroke;
layout(location = 4) in vec2 aDash;      // dash length, period (px); period 0 = solid
uniform vec2 uViewport;
out vec2 vLocal;
flat out vec4 vGeometry;
flat out vec4 vFill;
flat out vec4 vStroke;
flat out vec2 vDash;
void main() {
  float reach = aGeometry.z + 0.5 * max(aGeometry.w, 1.0) + 1.5;
  vLocal = (aCorner * 2.0 - 1.0) * reach;
  vGeometry = aGeometry;
  vFill = aFill;
  vStroke = aStroke;
  vDash = aDash;
  vec2 p = aGeometry.xy + vLocal;
  gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 vLocal;
flat in vec4 vGeometry;
flat in vec4 vFill;
flat in vec4 vStroke;
flat in vec2 vDash;
out vec4 outColor;
void main() {
  float d = length(vLocal);
  float r = vGeometry.z;
  float w = vGeometry.w;
  float fillCoverage = clamp(r - d + 0.5, 0.0, 1.0);
  float strokeCoverage = 0.0;
  if (w > 0.0) {
    // Below 1 px the ring is drawn 1 px wide and proportionally fainter.
    strokeCoverage = clamp(0.5 * max(w, 1.0) - abs(d - r) + 0.5, 0.0, 1.0) * min(w, 1.0);
    if (vDash.y > 0.0) {
      // A whole number of dash periods around the circumference, so the pattern closes.
      float circumference = 6.28318531 * r;
      float n = max(1.0, floor(circumference / vDash.y + 0.5));
      float period = circumference / n;
      float on = vDash.x * period / vDash.y;
      float s = (atan(vLocal.y, vLocal.x) + 3.14159265) * r;
      float x = mod(s - 0.5 * on, period);
      x = min(x, period - x);  // distance to the nearest dash centre along the arc
      strokeCoverage *= clamp(0.5 * on - x + 0.5, 0.0, 1.0);
    }
  }
  vec4 fill = vec4(vFill.rgb * vFill.a, vFill.a) * fillCoverage;
  vec4 stroke = vec4(vStroke.rgb * vStroke.a, vStroke.a) * strokeCoverage;
  outColor = stroke + fill * (1.0 - stroke.a);
  if (outColor.a <= 0.0) discard;
}
)";

}  // namespace

CirclePass::CirclePass() : program_("circle", kVertex, kFragment) {
  viewportUniform_ = program_.uniform("uViewport");
  quad_.bind();
  constexpr int stride = sizeof(CircleInstance);
  quad_.instanceAttribute(1, 4, stride, 0);
  quad_.instanceAttribute(2, 4, stride, 4 * sizeof(float));
  quad_.instanceAttribute(3, 4, stride, 8 * sizeof(float));
  quad_.instanceAttribute(4, 2, stride, 12 * sizeof(float));
  glBindVertexArray(0);
}

void CirclePass::draw(const std::vector<CircleInstance>& circles, int viewportW, int viewportH) {
  drawInstancesOver(program_, viewportUniform_, quad_, circles.data(),
                    circles.size() * sizeof(CircleInstance), static_cast<int>(circles.size()),
                    viewportW, viewportH);
}

}  // namespace uav::render
