#pragma once
// The fast schedule: multi-threaded (OpenMP), vectorisable loops over the same math as ref,
// with algorithmic savings that keep results within stated tolerances of ref (docs/kernels.md).
// Same signatures as kernels.hpp, without the schedule. No allocation per frame.
#include "hlsfusion/kernels.hpp"

namespace hf {
namespace fast {

/// Below this many pixels (the 80x60 pyramid level) a per-pixel kernel's work is a few
/// microseconds, less than waking a second thread costs, so its loop stays on the calling thread
/// (mm2m_sample, half_sample, depth2vertex, vertex2normal).
constexpr int kPyramidMinParallelPixels = 8192;

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p);
void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p);
void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p);
void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K);
void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& vertex);
void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p);
void reduce(ReduceSums& out, const Image<TrackData>& track);
/// track + reduce fused: no per-pixel track image, per-thread partial sums.
void track_reduce(ReduceSums& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
                  const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
                  const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p);
bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p);
bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p);
void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p);
void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p);

}  // namespace fast
}  // namespace hf
