#include "render/gl_program.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace uav::render {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  if (isProgram) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  return std::string(log.data());
}

GLuint compile(const std::string& name, GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error("GLSL compile error in " + name +
                             (type == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") + ": " + log);
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const char* vertexSource, const char* fragmentSource)
    : name_(name) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertexSource);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragmentSource);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(id_, true);
    glDeleteProgram(id_);
    throw std::runtime_error("GLSL link error in " + name + ": " + log);
  }
}

GlProgram::~GlProgram() {
  glDeleteProgram(id_);
}

GLint GlProgram::uniform(const char* uniformName) const {
  const GLint location = glGetUniformLocation(id_, uniformName);
  if (location < 0) {
    throw std::runtime_error("GLSL program " + name_ + " has no active uniform " + uniformName);
  }
  return location;
}

namespace {
/// The unit square's corners as attribute 0 of the bound vertex array: the buffer, made here.
GLuint addUnitQuadCorners() {
  static constexpr float kCorners[] = {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f};
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof(kCorners), kCorners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  return vbo;
}
}  // namespace

InstancedQuad::InstancedQuad() {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  quadVbo_ = addUnitQuadCorners();
  glGenBuffers(1, &instanceVbo_);
  glBindBuffer(GL_ARRAY_BUFFER, instanceVbo_);
  glBindVertexArray(0);
}

InstancedQuad::~InstancedQuad() {
  glDeleteBuffers(1, &instanceVbo_);
  glDeleteBuffers(1, &quadVbo_);
  glDeleteVertexArrays(1, &vao_);
}

void InstancedQuad::bind() const {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instanceVbo_);
}

void InstancedQuad::instanceAttribute(GLuint location, int components, int strideBytes,
                                      int offsetBytes) const {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, strideBytes,
                        reinterpret_cast<const void*>(static_cast<std::size_t>(offsetBytes)));
  glVertexAttribDivisor(location, 1);
}

void InstancedQuad::draw(const void* records, std::size_t bytes, int count) {
  if (count <= 0) return;
  // A fresh store each draw (orphaning): the driver never waits for the previous draw.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), records, GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
}

void drawInstancesOver(const GlProgram& program, GLint viewportUniform, InstancedQuad& quad,
                       const void* records, std::size_t bytes, int count, int viewportW,
                       int viewportH) {
  if (count <= 0) return;
  program.use();
  glUniform2f(viewportUniform, static_cast<float>(viewportW), static_cast<float>(viewportH));
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  quad.bind();
  quad.draw(records, bytes, count);
  glBindVertexArray(0);
}

void checkGl(const char* where) {
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04X", static_cast<unsigned>(error));
    throw std::runtime_error(std::string("OpenGL error ") + code + " in " + where);
  }
}

UnitQuad::UnitQuad() {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  vbo_ = addUnitQuadCorners();
  glBindVertexArray(0);
}

void setTextureSampling(GLint filter) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

UnitQuad::~UnitQuad() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void UnitQuad::draw() const {
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

}  // namespace uav::render
