// Per-kernel comparisons of track, reduce and integrate's volume (kernel_error.hpp).
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/kernel_error.hpp"

namespace hf::eval {

namespace {

/// Below this magnitude a reference e or J entry is float rounding, not data: ref computes them
/// from metre-scale coordinates whose float rounding is ~1e-7 (at 5 m), so on a noise-free plane
/// e = n . (v_ref - p) comes out anywhere in 1e-12 .. 1e-7 instead of 0, and an axis-aligned
/// normal has components of ~1e-8. Such entries add to max_abs_error only, as an exact 0 does
/// (otherwise a schedule computing them exactly would score a relative error of 100 %).
constexpr double kTrackNoiseFloor = 1e-6;

void add_track_entry(KernelErrorAccumulator& acc, float ref, float test) {
  if (std::fabs(ref) < kTrackNoiseFloor) acc.add(0.0, double(test) - ref);
  else acc.add(ref, test);
}

}  // namespace

KernelError compare_track(const Image<TrackData>& ref, const Image<TrackData>& test) {
  if (ref.width != test.width || ref.height != test.height || ref.data.size() != test.data.size())
    throw std::invalid_argument("compare_track: sizes differ (" + std::to_string(ref.width) + "x" +
                                std::to_string(ref.height) + " vs " + std::to_string(test.width) + "x" +
                                std::to_string(test.height) + ")");
  KernelErrorAccumulator acc;
  for (size_t i = 0; i < ref.data.size(); ++i) {
    const TrackData &r = ref.data[i], &t = test.data[i];
    if (r.result != t.result) {
      acc.add_validity_mismatch();
      continue;
    }
    if (r.result != 1) continue;
    add_track_entry(acc, r.error, t.error);
    for (int k = 0; k < 6; ++k) add_track_entry(acc, r.J[k], t.J[k]);
  }
  return acc.result();
}

KernelError compare_reduce(const ReduceSums& ref, const ReduceSums& test) {
  KernelErrorAccumulator acc;
  for (int k = 0; k < 32; ++k) acc.add(ref.v[k], test.v[k]);
  return acc.result();
}

KernelError compare_volume(const Volume& ref, const Volume& test) {
  if (ref.resolution != test.resolution || ref.voxels.size() != test.voxels.size())
    throw std::invalid_argument("compare_volume: resolutions differ (" + std::to_string(ref.resolution) + " vs " +
                                std::to_string(test.resolution) + ")");
  KernelErrorAccumulator acc;
  for (size_t i = 0; i < ref.voxels.size(); ++i) {
    const Voxel &r = ref.voxels[i], &t = test.voxels[i];
    if (r.weight != t.weight) {
      acc.add_validity_mismatch();
      continue;
    }
    if (r.weight > 0) acc.add(r.tsdf_float(), t.tsdf_float());
  }
  return acc.result();
}

}  // namespace hf::eval
