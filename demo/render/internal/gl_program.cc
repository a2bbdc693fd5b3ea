#include "render/internal/gl_program.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace avalon::internal {
namespace {

unsigned Compile(const GlApi& gl, GLenum type, const char* source) {
  const unsigned shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)));
    gl.GetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader failed to compile: " + log.data());
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const GlApi& gl, const char* vertex_source, const char* fragment_source)
    : gl_(&gl) {
  const unsigned vs = Compile(gl, GL_VERTEX_SHADER, vertex_source);
  unsigned fs = 0;
  try {
    fs = Compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  gl.LinkProgram(id_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)));
    gl.GetProgramInfoLog(id_, GLsizei(log.size()), nullptr, log.data());
    gl.DeleteProgram(id_);
    id_ = 0;
    throw std::runtime_error(std::string("shader program failed to link: ") + log.data());
  }
}

GlProgram::GlProgram(GlProgram&& other) noexcept
    : gl_(other.gl_), id_(std::exchange(other.id_, 0)), locations_(std::move(other.locations_)) {}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) gl_->DeleteProgram(id_);
    gl_ = other.gl_;
    id_ = std::exchange(other.id_, 0);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (id_ != 0) gl_->DeleteProgram(id_);
}

int GlProgram::Uniform(const char* name) const {
  auto it = locations_.find(name);
  if (it == locations_.end()) {
    it = locations_.emplace(name, gl_->GetUniformLocation(id_, name)).first;
  }
  return it->second;
}

}  // namespace avalon::internal
