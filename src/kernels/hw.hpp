#pragma once
// The hw schedule: each FPGA-eligible kernel as synthesizable HLS C++ (<kernel>_hw.hpp, top in
// src/kernels/<kernel>/<kernel>_top.cpp), run here by C-simulation against our ap_fixed /
// hls::stream (src/hw/csim). These host drivers (<kernel>_hw.cpp) play the ARM's part: they copy
// the caller's images into the buffers the top reads over AXI, call the top, copy results back,
// and check that every stream was drained. Same signatures as kernels.hpp, without the schedule
// and with the caller's HwContext first: its buffers are the AXI regions, its counters take the
// call's counts (nothing is shared between contexts).
// update_pose and check_pose have no hw version: they run on the CPU in the thesis's system too,
// so the dispatch routes Schedule::hw for them to ref.
#include "hlsfusion/hw_context.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {
namespace hw {

void mm2m_sample(HwContext& ctx, Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p);
void bilateral_filter(HwContext& ctx, Image<float>& out, const Image<float>& in, const BilateralParams& p);
void half_sample(HwContext& ctx, Image<float>& out, const Image<float>& in, const HalfSampleParams& p);
void depth2vertex(HwContext& ctx, Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K);
void vertex2normal(HwContext& ctx, Image<Vec3f>& out, const Image<Vec3f>& vertex);
void track(HwContext& ctx, Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p);
void reduce(HwContext& ctx, ReduceSums& out, const Image<TrackData>& track);
void integrate(HwContext& ctx, Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p);
void raycast(HwContext& ctx, Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p);

}  // namespace hw
}  // namespace hf
