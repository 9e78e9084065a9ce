// TUM trajectory files (groundtruth.txt, --trajectory, `eval`'s inputs, ICL-NUIM .freiburg).
#include "fuzz_util.hpp"
#include "io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const fuzz::fs::path file = fuzz::scratch("trajectory") / "t.txt";
  fuzz::write_file(file, data, size);
  fuzz::expect_input_errors_only([&] {
    for (const TimedPose& p : io::read_tum_trajectory(file.string()))
      if (!p.pose.allFinite()) __builtin_trap();  // the reader promises finite poses
  });
  return 0;
}
