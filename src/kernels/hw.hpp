#pragma once
// The hw schedule: each FPGA-eligible kernel as synthesizable HLS C++ (<kernel>_hw.hpp, top in
// src/kernels/<kernel>/<kernel>_top.cpp), run here by C-simulation against our ap_fixed / hls::stream
// (src/hw/csim). These host drivers (<kernel>_hw.cpp) play the ARM's part: they copy the caller's
// images into the buffers the top reads over AXI, call the top, copy results back, and check that
// every stream was drained. Same signatures as kernels.hpp, without the schedule.
// update_pose and check_pose have no hw version: they run on the CPU in the thesis's system too,
// so the dispatch routes Schedule::hw for them to ref.
#include <cstdint>

#include "hlsfusion/kernels.hpp"

namespace hf::hw {

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p);
void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p);
void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p);
void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K);
void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& vertex);
void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p);
void reduce(ReduceSums& out, const Image<TrackData>& track);
void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p);
void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p);

/// What the C-simulated designs did, summed over calls since reset_counters(): data-dependent
/// figures the cost model (src/eval/hw_cost_model.*) and the reports need. Each driver adds its
/// call's totals once, after the top returns (drivers are single-threaded per call).
struct HwCounters {
  uint64_t track_lookups = 0;            ///< model-map reads track attempted (projected inside the image)
  uint64_t track_scratchpad_misses = 0;  ///< of those, rows outside the +-dy scratchpad (-> invalid)
  uint64_t integrate_voxels = 0;         ///< voxels visited inside the frustum bounding boxes
  uint64_t raycast_steps = 0;            ///< ray-march iterations (one voxel sample each)
  uint64_t raycast_brick_fetches = 0;    ///< brick scratchpad refills from DRAM
  uint64_t calls[kKernelCount] = {};     ///< hw calls per Kernel
};
HwCounters& counters();
void reset_counters();

}  // namespace hf::hw
