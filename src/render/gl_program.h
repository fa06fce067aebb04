#pragma once

#include <cstddef>
#include <string>

#include "render/gl_api.h"

namespace uav::render {

/// A linked GLSL program owned by this object. Needs a current GL context for its lifetime.
class GlProgram {
 public:
  /// Compiles and links; throws std::runtime_error with the GL info log on failure.
  /// `name` only appears in error messages.
  GlProgram(const std::string& name, const char* vertexSource, const char* fragmentSource);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  /// Location of a uniform; throws when the program has no active uniform of that name.
  GLint uniform(const char* uniformName) const;

 private:
  std::string name_;
  GLuint id_ = 0;
};

/// The unit square (attribute 0, corners in [0,1]^2) as a 4-vertex triangle strip, drawn once:
/// the quad the coverage and heat passes stretch over a pixel rectangle.
class UnitQuad {
 public:
  UnitQuad();
  ~UnitQuad();
  UnitQuad(const UnitQuad&) = delete;
  UnitQuad& operator=(const UnitQuad&) = delete;

  /// Draws the strip with the current program.
  void draw() const;

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
};

/// A vertex array with one per-vertex unit quad (attribute 0, corners in [0,1]^2, drawn as a
/// 4-vertex triangle strip) and one per-instance buffer whose layout the owner sets up.
class InstancedQuad {
 public:
  InstancedQuad();
  ~InstancedQuad();
  InstancedQuad(const InstancedQuad&) = delete;
  InstancedQuad& operator=(const InstancedQuad&) = delete;

  /// Binds the vertex array and the instance buffer.
  void bind() const;
  /// Declares float attribute `location` of `components` floats at `offsetBytes` in an instance
  /// record of `strideBytes`. Call with the quad bound.
  void instanceAttribute(GLuint location, int components, int strideBytes, int offsetBytes) const;
  /// Uploads `bytes` of instance records and draws `count` instances. Call with the quad bound.
  void draw(const void* records, std::size_t bytes, int count);

 private:
  GLuint vao_ = 0;
  GLuint quadVbo_ = 0;
  GLuint instanceVbo_ = 0;
};

/// Draws `count` instance records of `bytes` with `program` (whose `viewportUniform` is a vec2 of
/// the viewport size, px), blending premultiplied colours over what is drawn already: the one
/// draw of the circle and the marker passes.
void drawInstancesOver(const GlProgram& program, GLint viewportUniform, InstancedQuad& quad,
                       const void* records, std::size_t bytes, int count, int viewportW,
                       int viewportH);

/// Sets the bound 2-D texture's min and mag filter (GL_NEAREST, GL_LINEAR) and clamps it to its
/// edges (the coverage and heat passes' textures).
void setTextureSampling(GLint filter);

/// Throws std::runtime_error naming `where` if GL reports an error.
void checkGl(const char* where);

}  // namespace uav::render
