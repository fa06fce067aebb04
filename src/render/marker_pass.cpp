#include "render/marker_pass.h"

namespace uav::render {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aCorner;
layout(location = 1) in vec4 aGeometry;  // centre x, y, size, stroke width (px)
layout(location = 2) in vec2 aShape;     // rotation (rad, counter-clockwise), shape id
layout(location = 3) in vec4 aFill;
layout(location = 4) in vec4 aStroke;
uniform vec2 uViewport;
out vec2 vLocal;  // offset from the centre, px, y up
flat out vec4 vGeometry;
flat out vec2 vShape;
flat out vec4 vFill;
flat out vec4 vStroke;
void main() {
  float reach = 0.62 * aGeometry.z + 0.5 * max(aGeometry.w, 1.0) + 1.5;
  vec2 local = (aCorner * 2.0 - 1.0) * reach;
  vLocal = vec2(local.x, -local.y);
  vGeometry = aGeometry;
  vShape = aShape;
  vFill = aFill;
  vStroke = aStroke;
  vec2 p = aGeometry.xy + local;
  gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

// Signed distances (px, negative inside) after Inigo Quilez's 2D distance functions.
constexpr const char* kFragment = R"(#version 330 core
in vec2 vLocal;
flat in vec4 vGeometry;
flat in vec2 vShape;
flat in vec4 vFill;
flat in vec4 vStroke;
out vec4 outColor;

const vec2 kAircraft[18] = vec2[18](
  vec2(0.50, 0.0), vec2(0.40, 0.08), vec2(0.12, 0.08), vec2(-0.06, 0.48), vec2(-0.20, 0.48),
  vec2(-0.12, 0.08), vec2(-0.32, 0.08), vec2(-0.42, 0.24), vec2(-0.50, 0.24), vec2(-0.45, 0.0),
  vec2(-0.50, -0.24), vec2(-0.42, -0.24), vec2(-0.32, -0.08), vec2(-0.12, -0.08),
  vec2(-0.20, -0.48), vec2(-0.06, -0.48), vec2(0.12, -0.08), vec2(0.40, -0.08));

float sdSegment(vec2 p, vec2 a, vec2 b) {
  vec2 pa = p - a;
  vec2 ba = b - a;
  return length(pa - ba * clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0));
}

float sdBox(vec2 p, vec2 halfSize) {
  vec2 d = abs(p) - halfSize;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

float sdEquilateralTriangle(vec2 p, float halfSide) {
  const float k = 1.7320508;
  p.x = abs(p.x) - halfSide;
  p.y = p.y + halfSide / k;
  if (p.x + k * p.y > 0.0) p = vec2(p.x - k * p.y, -k * p.x - p.y) / 2.0;
  p.x -= clamp(p.x, -2.0 * halfSide, 0.0);
  return -length(p) * sign(p.y);
}

float sdStar5(vec2 p, float r, float rf) {
  const vec2 k1 = vec2(0.809016994375, -0.587785252292);
  const vec2 k2 = vec2(-k1.x, k1.y);
  p.x = abs(p.x);
  p -= 2.0 * max(dot(k1, p), 0.0) * k1;
  p -= 2.0 * max(dot(k2, p), 0.0) * k2;
  p.x = abs(p.x);
  p.y -= r;
  vec2 ba = rf * vec2(-k1.y, k1.x) - vec2(0, 1);
  float h = clamp(dot(p, ba) / dot(ba, ba), 0.0, r);
  return length(p - ba * h) * sign(p.y * ba.x - p.x * ba.y);
}

float sdAircraft(vec2 p, float size) {
  vec2 q = p / size;
  float d = dot(q - kAircraft[0], q - kAircraft[0]);
  float s = 1.0;
  for (int i = 0, j = 17; i < 18; j = i, i++) {
    vec2 e = kAircraft[j] - kAircraft[i];
    vec2 w = q - kAircraft[i];
    vec2 b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);
    d = min(d, dot(b, b));
    bvec3 c = bvec3(q.y >= kAircraft[i].y, q.y < kAircraft[j].y, e.x * w.y > e.y * w.x);
    if (all(c) || all(not(c))) s *= -1.0;
  }
  return s * sqrt(d) * size;
}

void main() {
  float size = vGeometry.z;
  float strokeWidth = vGeometry.w;
  float c = cos(vShape.x);
  float s = sin(vShape.x);
  vec2 p = vec2(c * vLocal.x + s * vLocal.y, -s * vLocal.x + c * vLocal.y);  // rotate by -angle
  int shape = int(vShape.y + 0.5);
  float h = 0.5 * size;
  float d = 0.0;
  bool linesOnly = false;
  if (shape == 0) {         // diamond
    d = (abs(p.x) + abs(p.y) - h) * 0.70710678;
  } else if (shape == 1) {  // triangle, apex up
    d = sdEquilateralTriangle(p + vec2(0.0, 0.08 * size), h);
  } else if (shape == 2) {  // square
    d = sdBox(p, vec2(0.84 * h));
  } else if (shape == 3) {  // circle
    d = length(p) - h;
  } else if (shape == 4) {  // cross (+)
    d = min(sdSegment(p, vec2(-h, 0.0), vec2(h, 0.0)), sdSegment(p, vec2(0.0, -h), vec2(0.0, h)));
    linesOnly = true;
  } else if (shape == 5) {  // x
    float a = 0.78 * h;
    d = min(sdSegment(p, vec2(-a, -a), vec2(a, a)), sdSegment(p, vec2(-a, a), vec2(a, -a)));
    linesOnly = true;
  } else if (shape == 6) {  // aircraft, nose along +x
    d = sdAircraft(p, size);
  } else {                  // five-pointed star
    d = sdStar5(p, 1.08 * h, 0.45);
  }

  vec4 color;
  if (linesOnly) {
    float w = max(strokeWidth, 1.5);
    float coverage = clamp(0.5 * w - d + 0.5, 0.0, 1.0);
    color = vec4(vStroke.rgb * vStroke.a, vStroke.a) * coverage;
  } else {
    float fillCoverage = clamp(0.5 - d, 0.0, 1.0);
    float strokeCoverage = strokeWidth > 0.0
        ? clamp(0.5 * max(strokeWidth, 1.0) - abs(d) + 0.5, 0.0, 1.0) * min(strokeWidth, 1.0)
        : 0.0;
    vec4 fill = vec4(vFill.rgb * vFill.a, vFill.a) * fillCoverage;
    vec4 stroke = vec4(vStroke.rgb * vStroke.a, vStroke.a) * strokeCoverage;
    color = stroke + fill * (1.0 - stroke.a);
  }
  if (color.a <= 0.0) discard;
  outColor = color;
}
)";

}  // namespace

MarkerPass::MarkerPass() : program_("marker", kVertex, kFragment) {
  viewportUniform_ = program_.uniform("uViewport");
  quad_.bind();
  constexpr int stride = sizeof(MarkerInstance);
  quad_.instanceAttribute(1, 4, stride, 0);
  quad_.instanceAttribute(2, 2, stride, 4 * sizeof(float));
  quad_.instanceAttribute(3, 4, stride, 6 * sizeof(float));
  quad_.instanceAttribute(4, 4, stride, 10 * sizeof(float));
  glBindVertexArray(0);
}

void MarkerPass::draw(const std::vector<MarkerInstance>& markers, int viewportW, int viewportH) {
  drawInstancesOver(program_, viewportUniform_, quad_, markers.data(),
                    markers.size() * sizeof(MarkerInstance), static_cast<int>(markers.size()),
                    viewportW, viewportH);
}

}  // namespace uav::render
