// The saved-map file (`run --load-volume`, `mesh`, `render`), parsed from memory: the file
// reader adds only the read.
#include "fuzz_util.hpp"
#include "io/volume_file.hpp"

#include <vector>

namespace {

void decode(const uint8_t* data, size_t size) {
  using namespace hf;
  fuzz::expect_input_errors_only([&] {
    const io::SavedMap m = io::decode_volume(data, size, "fuzz.vol");
    if (!m.pose.allFinite() || m.volume.voxels.size() != static_cast<size_t>(m.volume.resolution) *
                                                            m.volume.resolution * m.volume.resolution)
      __builtin_trap();
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  decode(data, size);
  // A random checksum almost never matches, which would leave every check behind it unfuzzed:
  // decode the input a second time with its last 8 bytes replaced by the right checksum.
  if (size >= hf::io::kVolumeHeaderBytes + hf::io::kVolumeChecksumBytes) {
    std::vector<uint8_t> sealed(data, data + size);
    const uint64_t h = hf::io::fnv1a64(sealed.data(), size - 8);
    for (int i = 0; i < 8; ++i) sealed[size - 8 + i] = static_cast<uint8_t>(h >> (8 * i));
    decode(sealed.data(), sealed.size());
  }
  return 0;
}
