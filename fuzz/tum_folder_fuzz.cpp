// A TUM / ICL-NUIM folder: the fuzzed bytes are one of its text files (which one: the target's
// HF_TUM_FILE), the others valid: depth.txt, associations.txt, groundtruth.txt or camera.txt.
#include "fuzz_util.hpp"
#include "io/dataset.hpp"

#ifndef HF_TUM_FILE
#error "define HF_TUM_FILE (depth.txt, associations.txt, groundtruth.txt or camera.txt)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const std::string name = HF_TUM_FILE;
  static const fuzz::fs::path dir = [&] {
    const fuzz::fs::path d = fuzz::scratch("tum") / "seq";
    fuzz::fs::create_directories(d / "depth");
    for (int i = 0; i < 3; ++i) fuzz::write_depth_png(d / "depth" / (std::to_string(i) + ".png"));
    // The files this target does not fuzz, valid (associations.txt alone: depth.txt would win).
    if (name != "associations.txt")
      fuzz::write_text(d / "depth.txt", "# depth\n0.0 depth/0.png\n0.1 depth/1.png\n0.2 depth/2.png\n");
    if (name != "groundtruth.txt") fuzz::write_text(d / "groundtruth.txt", "0.0 1 2 3 0 0 0 1\n0.1 1 2 3 0 0 0 1\n");
    if (name != "camera.txt") fuzz::write_text(d / "camera.txt", "525 525 7.5 5.5\n");
    return d;
  }();
  fuzz::write_file(dir / name, data, size);
  fuzz::expect_input_errors_only([&] {
    auto ds = io::open_dataset(dir.string());
    for (size_t i = 0; i < ds->size() && i < 4; ++i) ds->frame(i);
  });
  return 0;
}
