#include "render/gl_context.h"

#include <unistd.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "render/gl_api.h"
// osmesa.h after the GL headers: it includes GL/gl.h itself.
#include <GL/osmesa.h>

namespace uav::render {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;   // OSMesa's colour buffer, RGBA8, rows bottom-up
  std::vector<std::uint8_t> scratch;  // glReadPixels target, RGBA8, rows bottom-up
};

namespace {
/// The process that first made a context. Mesa's llvmpipe starts rasterizer threads with its
/// first context, and fork() copies none of them: a child would wait for them for ever.
std::atomic<pid_t> mesaProcess{0};
}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  pid_t none = 0;
  if (!mesaProcess.compare_exchange_strong(none, ::getpid()) && none != ::getpid()) {
    throw std::runtime_error(
        "OsmesaContext: this process was forked from one that had already rendered with Mesa, "
        "whose threads do not survive fork(); render in a fresh process (or fork before the "
        "first rendering)");
  }
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OsmesaContext: invalid framebuffer size " + std::to_string(width) +
                             "x" + std::to_string(height) + " (both must be > 0)");
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "OsmesaContext: OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core "
        "context; install Debian's libosmesa6 (Mesa llvmpipe) or check MESA_* / "
        "GALLIUM_DRIVER environment variables");
  }
  impl_->buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  makeCurrent();
  int maxWidth = 0;
  int maxHeight = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxWidth);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxHeight);
  if ((maxWidth > 0 && width > maxWidth) || (maxHeight > 0 && height > maxHeight)) {
    OSMesaDestroyContext(impl_->context);
    impl_->context = nullptr;
    throw std::runtime_error("OsmesaContext: framebuffer " + std::to_string(width) + "x" +
                             std::to_string(height) + " exceeds OSMesa's maximum " +
                             std::to_string(maxWidth) + "x" + std::to_string(maxHeight));
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description_ = std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

OsmesaContext::~OsmesaContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OsmesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OsmesaContext: OSMesaMakeCurrent failed for " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  }
}

Image OsmesaContext::readPixels() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  impl_->scratch.resize(impl_->buffer.size());
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, impl_->scratch.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw std::runtime_error("OsmesaContext: glReadPixels failed, GL error " +
                             std::to_string(error));
  }
  // GL rows are bottom-up; Image rows are top-down. This is the one flip.
  Image image{width_, height_, {}};
  image.rgb.resize(image.byteCount());
  const std::size_t w = static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src =
        impl_->scratch.data() + static_cast<std::size_t>(height_ - 1 - y) * w * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(y) * w * 3;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

std::unique_ptr<GlContext> createOffscreenContext(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace uav::render
