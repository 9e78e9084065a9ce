// Host driver of the hw integrate: copies the depth map into the buffer integrate_top reads and
// hands it the volume in place (the voxels are the DRAM the design updates). The volume is split
// into slabs of z, run as separate top calls on several threads, as several compute units would:
// every voxel's update depends on that voxel alone, so the result is the same for any split.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "kernels/integrate/integrate_top.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

namespace {

static_assert(sizeof(VoxelWord) == sizeof(Voxel) && offsetof(VoxelWord, tsdf) == offsetof(Voxel, tsdf) &&
                  offsetof(VoxelWord, weight) == offsetof(Voxel, weight),
              "VoxelWord must mirror Voxel");

constexpr int kSlabs = 16;  // work items (compute-unit calls) per integrate

}  // namespace

void integrate(HwContext& ctx, Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p) {
  check_volume_shape("hw integrate", vol);
  check_image_shape("hw integrate", "depth image", depth);
  check_max("integrate", "width", depth.width, kIntegrateMaxCols);
  check_max("integrate", "height", depth.height, kIntegrateMaxRows);
  check_max("integrate", "volume resolution", vol.resolution, kIntegrateMaxResolution);
  ++ctx.counters.calls[static_cast<int>(Kernel::integrate)];
  if (depth.empty()) return;

  // A NaN pixel never updates a voxel in ref (every comparison with it fails): send 0, which
  // the design skips the same way.
  std::vector<float>& buf = ctx.scratch().depth;
  buf.resize(depth.data.size());
  for (size_t i = 0; i < buf.size(); ++i) buf[i] = std::isnan(depth.data[i]) ? 0.0f : depth.data[i];

  IntegrateHwParams hp{};
  hp.rows = depth.height;
  hp.cols = depth.width;
  hp.n = vol.resolution;
  hp.voxel_size_m = vol.voxel_size_m();
  to_array(hp.world_to_cam, to_rigid(Pose(pose.inverse())));  // as ref computes it
  to_array(hp.cam_to_world, to_rigid(pose));
  hp.fx = K.fx;
  hp.fy = K.fy;
  hp.cx = K.cx;
  hp.cy = K.cy;
  hp.mu_m = p.mu_m;
  hp.max_weight = p.max_weight;

  VoxelWord* voxels = reinterpret_cast<VoxelWord*>(vol.voxels.data());
  const int n = vol.resolution, slabs = std::min(kSlabs, n);
  std::vector<unsigned> visited(slabs, 0);
  StreamHygiene h("integrate");
  run_compute_units(slabs, [&](int s) {
    IntegrateHwParams sp = hp;
    sp.z_begin = s * n / slabs;
    sp.z_end = (s + 1) * n / slabs;
    integrate_top(buf.data(), voxels, sp, &visited[s]);
  });
  h.check();
  vol.invalidate_occupancy();
  for (unsigned v : visited) ctx.counters.integrate_voxels += v;
}

}  // namespace hf::hw
