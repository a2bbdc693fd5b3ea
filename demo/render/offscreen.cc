#include "render/offscreen.h"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace avalon {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;
  PFNGLFINISHPROC finish = nullptr;
};

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    throw std::runtime_error("OffscreenContext: size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1..8192");
  }
  // Mesa 22.3's OSMesa is gallium llvmpipe and grants core profiles on request.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core profile context");
  }
  impl_->buffer.resize(std::size_t(width) * std::size_t(height) * 4);
  MakeCurrent();
  // Row 0 of the buffer is the top of the picture, as in Frame.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  impl_->finish = reinterpret_cast<PFNGLFINISHPROC>(OSMesaGetProcAddress("glFinish"));
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

GlProcLoader OffscreenContext::Loader() {
  return [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
}

void OffscreenContext::ReadFrame(Frame* frame) {
  if (impl_->finish != nullptr) impl_->finish();
  frame->width = width_;
  frame->height = height_;
  frame->rgba.resize(impl_->buffer.size());
  std::memcpy(frame->rgba.data(), impl_->buffer.data(), impl_->buffer.size());
}

}  // namespace avalon
