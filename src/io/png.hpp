#pragma once
// PNG reading and writing (libpng). Errors throw InputError naming the file and the problem.
#include <cstdint>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf::io {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
};

/// Reads a 16-bit single-channel PNG. Rejects missing, truncated or corrupt files and any other
/// bit depth or colour type ("... is 8-bit RGB, depth must be 16-bit grayscale").
Image<uint16_t> read_png_u16(const std::string& path);
void write_png_u16(const std::string& path, const Image<uint16_t>& img);
void write_png_rgb8(const std::string& path, const Image<Rgb8>& img);

}  // namespace hf::io
