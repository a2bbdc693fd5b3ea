// A rendered image in memory.
#pragma once

#include <cstdint>
#include <vector>

namespace avalon {

/// An 8-bit RGBA image, rows from the top of the picture down, 4 bytes a pixel, no padding.
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  const std::uint8_t* Pixel(int x, int y) const {
    return rgba.data() + 4 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
  }
};

}  // namespace avalon
