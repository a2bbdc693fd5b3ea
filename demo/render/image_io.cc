#include "render/image_io.h"

#include <cstring>
#include <stdexcept>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "avalon/error.h"

namespace avalon {

void WritePng(const std::string& path, const Frame& frame) {
  if (frame.width <= 0 || frame.height <= 0 ||
      frame.rgba.size() != std::size_t(frame.width) * std::size_t(frame.height) * 4) {
    throw std::runtime_error(path + ": frame is empty or its size does not match its pixels");
  }
  if (stbi_write_png(path.c_str(), frame.width, frame.height, 4, frame.rgba.data(),
                     frame.width * 4) == 0) {
    throw std::runtime_error(path + ": cannot write PNG");
  }
}

Frame ReadPng(const std::string& path) {
  int width = 0;
  int height = 0;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr) {
    throw ConfigError(path, 0, "", std::string("cannot read PNG: ") + stbi_failure_reason());
  }
  Frame frame;
  frame.width = width;
  frame.height = height;
  frame.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  std::memcpy(frame.rgba.data(), pixels, frame.rgba.size());
  stbi_image_free(pixels);
  return frame;
}

}  // namespace avalon
