// compare_volume_update (kernel_error.hpp): one integrate call's voxels only.
#include <stdexcept>
#include <string>

#include "eval/kernel_error.hpp"

namespace hf::eval {

KernelError compare_volume_update(const Volume& before, const Volume& ref, const Volume& test) {
  if (before.voxels.size() != ref.voxels.size() || ref.voxels.size() != test.voxels.size())
    throw std::invalid_argument("compare_volume_update: volumes of different resolutions (" +
                                std::to_string(before.resolution) + ", " + std::to_string(ref.resolution) + ", " +
                                std::to_string(test.resolution) + ")");
  KernelErrorAccumulator acc;
  for (size_t i = 0; i < ref.voxels.size(); ++i) {
    const Voxel &b = before.voxels[i], &r = ref.voxels[i], &t = test.voxels[i];
    const bool ref_changed = r.tsdf != b.tsdf || r.weight != b.weight;
    const bool test_changed = t.tsdf != b.tsdf || t.weight != b.weight;
    if (!ref_changed && !test_changed) continue;
    if (r.weight != t.weight) {
      acc.add_validity_mismatch();
      continue;
    }
    acc.add(r.tsdf_float(), t.tsdf_float());
  }
  return acc.result();
}

}  // namespace hf::eval
