// A linked GLSL program with cached uniform locations.
#pragma once

#include <string>
#include <unordered_map>

#include "render/gl_api.h"

namespace avalon::internal {

class GlProgram {
 public:
  GlProgram() = default;
  /// Compiles and links; throws std::runtime_error with the GLSL log on failure.
  GlProgram(const GlApi& gl, const char* vertex_source, const char* fragment_source);
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  unsigned id() const { return id_; }
  /// Location of a uniform, or -1 (which GL ignores) if the linker removed it.
  int Uniform(const char* name) const;

 private:
  const GlApi* gl_ = nullptr;
  unsigned id_ = 0;
  mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace avalon::internal
