// PNG files for frames (stb_image / stb_image_write from Debian's libstb).
#pragma once

#include <string>

#include "render/frame.h"

namespace avalon {

/// Writes an RGBA PNG. Throws std::runtime_error naming the path if it cannot be written.
void WritePng(const std::string& path, const Frame& frame);
/// Reads a PNG as RGBA. Throws avalon::ConfigError naming the path if it is missing or corrupt.
Frame ReadPng(const std::string& path);

}  // namespace avalon
