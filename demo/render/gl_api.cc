#include "render/gl_api.h"

#include <stdexcept>

namespace avalon::internal {

GlApi LoadGlApi(GlProcLoader loader) {
  if (loader == nullptr) throw std::runtime_error("LoadGlApi: no GetProcAddress function given");
  GlApi gl;
#define AVALON_GL_LOAD(type, member, name)                                                 \
  gl.member = reinterpret_cast<type>(loader(name));                                        \
  if (gl.member == nullptr) {                                                              \
    throw std::runtime_error(std::string("OpenGL 3.3 core entry point missing: ") + name); \
  }
  AVALON_GL_FUNCTIONS(AVALON_GL_LOAD)
#undef AVALON_GL_LOAD
  return gl;
}

}  // namespace avalon::internal
