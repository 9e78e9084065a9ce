// The PLY reader (`eval --mesh`): ascii and binary_little_endian.
#include "fuzz_util.hpp"
#include "io/outputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const fuzz::fs::path file = fuzz::scratch("ply") / "m.ply";
  fuzz::write_file(file, data, size);
  fuzz::expect_input_errors_only([&] {
    const eval::Mesh m = io::read_ply_vertices(file.string());
    if (!m.normals.empty() && m.normals.size() != m.vertices.size()) __builtin_trap();
  });
  return 0;
}
