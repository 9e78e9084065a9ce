#pragma once
// Kernel error statistics: how far one schedule's output is from the float reference, as the
// thesis's table 4.1 reports it (mean relative error over elements valid in the reference) plus
// the figures a hardware designer also needs (largest absolute error, validity mismatches).
// One accumulator; per-kernel comparisons (what an "element" and "valid" mean for each output)
// are the compare_* functions. Used by the csim testbenches and `hlsfusion kernels --accuracy`.
#include <cstdint>

#include "hlsfusion/kernels.hpp"
#include "hlsfusion/types.hpp"

namespace hf::eval {

struct KernelError {
  double mean_rel_error_pct = 0;   ///< 100 * mean over compared elements of |test - ref| / |ref|
  double max_abs_error = 0;        ///< largest |test - ref| (a vector's Euclidean distance)
  uint64_t validity_mismatches = 0;  ///< elements valid in exactly one of ref and test
  uint64_t elements = 0;           ///< elements valid in ref (the denominator of the mean)
};

/// Adds `e` (another batch of elements) into `total`: means weighted by element counts, the
/// larger maximum, summed counts. For statistics gathered over several frames or levels.
void merge(KernelError& total, const KernelError& e);

/// Sums the statistics element by element. Elements valid in ref but not in test count as
/// validity mismatches and are left out of the mean (their error is undefined); so are elements
/// valid in test only. An element whose reference is exactly 0 adds to max_abs_error only.
class KernelErrorAccumulator {
 public:
  void add(double ref, double test);
  void add(const Vec3f& ref, const Vec3f& test);
  void add_validity_mismatch() { ++mismatches_; }
  void merge(const KernelErrorAccumulator& o);
  KernelError result() const;

 private:
  double sum_rel_ = 0;
  double max_abs_ = 0;
  uint64_t rel_count_ = 0;
  uint64_t elements_ = 0;
  uint64_t mismatches_ = 0;
};

// Per-kernel comparisons (valid = what ref's consumers treat as data). Each is defined in the
// file of its kernel family: kernel_compare_images.cpp (depth, vertex and normal maps; raycast's
// outputs use compare_vertex / compare_normal too) and kernel_compare_tracking.cpp (track,
// reduce, integrate's volume).

/// Depth maps (mm2m_sample, bilateral_filter, half_sample): valid = depth > 0.
KernelError compare_depth(const Image<float>& ref, const Image<float>& test);
/// Vertex maps (depth2vertex; raycast's vertex output): valid = z != 0 for depth2vertex.
KernelError compare_vertex(const Image<Vec3f>& ref, const Image<Vec3f>& test);
/// Normal maps (vertex2normal; raycast's normal output): valid = valid_normal().
KernelError compare_normal(const Image<Vec3f>& ref, const Image<Vec3f>& test);
/// track: valid = result == 1; elements are the error and the six Jacobian entries of inliers;
/// a pixel whose result code differs is a validity mismatch. Reference entries below 1e-6 in
/// magnitude are float rounding of metre-scale coordinates, not data (a noise-free plane's e):
/// they add to max_abs_error only, as an exact 0 does.
KernelError compare_track(const Image<TrackData>& ref, const Image<TrackData>& test);
/// reduce: the 32 sums, each an element.
KernelError compare_reduce(const ReduceSums& ref, const ReduceSums& test);
/// integrate: the voxels' tsdf over voxels with weight > 0 in ref; weight differences are
/// validity mismatches.
KernelError compare_volume(const Volume& ref, const Volume& test);

/// integrate, one call: the voxels ref's call changed (`before` -> `ref`), compared as
/// compare_volume compares voxels; a voxel only one schedule changed, or whose weights differ, is a
/// validity mismatch. Unlike compare_volume over the whole volume, voxels neither call touched do
/// not dilute the mean. Defined in kernel_compare_update.cpp.
KernelError compare_volume_update(const Volume& before, const Volume& ref, const Volume& test);

}  // namespace hf::eval
