#pragma once
// Private to src/io: a PNG's header without decoding it, to tell depth from colour files cheaply.
#include <optional>
#include <string>

namespace hf::io {

struct PngProbe {
  int width = 0, height = 0;
  int bit_depth = 0;
  int color_type = 0;  ///< PNG_COLOR_TYPE_* (0 = grayscale)
};

/// Header of the PNG at `path`, or nullopt when it is missing or not a PNG. Never throws.
std::optional<PngProbe> probe_png(const std::string& path);
/// "grayscale", "RGB", ... for messages.
const char* png_color_type_name(int color_type);

}  // namespace hf::io
