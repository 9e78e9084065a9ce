#include "kernels/raycast/raycast_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p) {
  vertex.resize(width, height);
  normal.resize(width, height);
  const int n = vol.resolution;
  const float voxel = vol.voxel_size_m(), inv_voxel = 1.0f / voxel;
  auto fetch = [&](int x, int y, int z) { return vol.at(x, y, z).tsdf_float(); };
  auto interp = [&](const Vec3f& q) { return volume_interp(fetch, n, inv_voxel, q); };
  const Rigid<float> T = to_rigid(pose);
  const Vec3f origin{T.t[0], T.t[1], T.t[2]};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      vertex(x, y) = Vec3f{0, 0, 0};
      normal(x, y) = Vec3f{kInvalidNormal, 0, 0};
      const Vec3f dir = ray_direction(T, static_cast<float>(x), static_cast<float>(y), K.fx, K.fy, K.cx, K.cy);
      float t_near, t_far;
      if (!ray_box(origin, dir, vol.size_m, p.near_m, p.far_m, t_near, t_far)) continue;
      const float t = raycast_march(interp, origin, dir, t_near, t_far, voxel, 0.75f * p.mu_m);
      if (t < 0) continue;
      raycast_surface(fetch, n, inv_voxel, voxel, origin, dir, t, vertex(x, y), normal(x, y));
    }
  }
}

}  // namespace hf::ref
