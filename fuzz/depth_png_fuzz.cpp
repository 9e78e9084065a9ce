// The 16-bit depth PNG reader (libpng under our checks): every TUM, ICL-NUIM and 7-Scenes frame.
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const fuzz::fs::path file = fuzz::scratch("depth_png") / "d.png";
  fuzz::write_file(file, data, size);
  fuzz::expect_input_errors_only([&] {
    const Image<uint16_t> img = io::read_png_u16(file.string());
    if (img.data.size() != static_cast<size_t>(img.width) * img.height) __builtin_trap();
  });
  return 0;
}
