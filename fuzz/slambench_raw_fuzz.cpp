// SLAMBench1 .raw files: headers scanned at open, every frame read.
#include "fuzz_util.hpp"
#include "io/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const fuzz::fs::path file = fuzz::scratch("slambench_raw") / "seq.raw";
  fuzz::write_file(file, data, size);
  fuzz::expect_input_errors_only([&] {
    auto ds = io::open_dataset(file.string());
    for (size_t i = 0; i < ds->size() && i < 8; ++i) {
      const DepthFrame f = ds->frame(i);
      if (f.depth.width != ds->info().width || f.depth.height != ds->info().height) __builtin_trap();
    }
  });
  return 0;
}
