#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace uav::render {

/// An offscreen OpenGL 3.3 core context with a default framebuffer of a fixed size.
/// Not thread-safe: use a context from one thread at a time, and call makeCurrent() on the
/// thread that draws before any GL call.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Binds the context and its framebuffer to the calling thread. Throws on failure.
  virtual void makeCurrent() = 0;
  /// Framebuffer width, px.
  virtual int width() const = 0;
  /// Framebuffer height, px.
  virtual int height() const = 0;
  /// Finishes all GL work and returns the default framebuffer as RGB8, rows top-down.
  /// The context must be current.
  virtual Image readPixels() = 0;
  /// "GL_RENDERER / GL_VERSION" of the context, for logs and docs.
  virtual std::string description() const = 0;
};

/// Mesa's offscreen context (OSMesa; llvmpipe on Debian 12): no display, no GPU needed.
class OsmesaContext final : public GlContext {
 public:
  /// Creates a core-profile 3.3 context with a width x height RGBA framebuffer (px).
  /// Throws std::runtime_error naming the cause when the size is invalid or OSMesa cannot
  /// create such a context.
  OsmesaContext(int width, int height);
  ~OsmesaContext() override;

  void makeCurrent() override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  Image readPixels() override;
  std::string description() const override { return description_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
  std::string description_;
};

/// The default offscreen context for this machine (OsmesaContext).
std::unique_ptr<GlContext> createOffscreenContext(int width, int height);

}  // namespace uav::render
