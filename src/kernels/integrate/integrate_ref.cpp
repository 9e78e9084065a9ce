#include "kernels/integrate/integrate_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

// SLAMBench's loop: for every voxel column (x, y), walk z while stepping the camera-frame
// position incrementally (one add per voxel instead of a matrix product).
void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p) {
  const int n = vol.resolution;
  const float vs = vol.voxel_size_m();
  const Rigid<float> world_to_cam = to_rigid(Pose(pose.inverse()));
  const Vec3f dz = rotate(world_to_cam, Vec3f{0, 0, vs});
  const float max_u = static_cast<float>(depth.width - 1), max_v = static_cast<float>(depth.height - 1);
  const float mu = p.mu_m, max_w = static_cast<float>(p.max_weight);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      Vec3f pc = transform(world_to_cam, Vec3f{(x + 0.5f) * vs, (y + 0.5f) * vs, 0.5f * vs});
      for (int z = 0; z < n; ++z, pc = pc + dz) {
        if (pc.z < 0.0001f) continue;
        const float u = K.fx * pc.x / pc.z + K.cx + 0.5f, v = K.fy * pc.y / pc.z + K.cy + 0.5f;
        if (!(u >= 0 && u <= max_u && v >= 0 && v <= max_v)) continue;
        const float d = depth(static_cast<int>(u), static_cast<int>(v));
        if (d == 0) continue;
        Voxel& vox = vol.at(x, y, z);
        float tsdf = vox.tsdf_float(), w = vox.weight;
        if (integrate_voxel(tsdf, w, integrate_sdf(d, pc), mu, max_w)) {
          vox.tsdf = Voxel::pack(tsdf);
          vox.weight = static_cast<int16_t>(w);
        }
      }
    }
  }
}

}  // namespace hf::ref
