// A 7-Scenes folder: the fuzzed bytes are frame 0's pose file or camera-intrinsics.txt
// (HF_SEVEN_SCENES_FILE), the rest valid.
#include "fuzz_util.hpp"
#include "io/dataset.hpp"

#ifndef HF_SEVEN_SCENES_FILE
#error "define HF_SEVEN_SCENES_FILE (frame-000000.pose.txt or camera-intrinsics.txt)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::scratch("seven_scenes") / "seq-01";
    fuzz::fs::create_directories(d);
    for (int i = 0; i < 2; ++i) fuzz::write_depth_png(d / ("frame-00000" + std::to_string(i) + ".depth.png"));
    const std::string pose = "1 0 0 0.1\n0 1 0 0.2\n0 0 1 0.3\n0 0 0 1\n";
    fuzz::write_text(d / "frame-000000.pose.txt", pose);
    fuzz::write_text(d / "frame-000001.pose.txt", pose);
    fuzz::write_text(d / "camera-intrinsics.txt", "585 0 8\n0 585 6\n0 0 1\n");
    return d;
  }();
  fuzz::write_file(dir / HF_SEVEN_SCENES_FILE, data, size);
  fuzz::expect_input_errors_only([&] {
    auto ds = io::open_dataset(dir.string());
    for (const TimedPose& p : ds->info().ground_truth)
      if (!p.pose.allFinite()) __builtin_trap();
    for (size_t i = 0; i < ds->size(); ++i) ds->frame(i);
  });
  return 0;
}
