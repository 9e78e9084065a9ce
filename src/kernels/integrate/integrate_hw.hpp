#pragma once
// integrate in HLS (thesis sec. 4.1.8): block processing and frustum culling. The depth map
// streams once into on-chip RAM (the "block"), the deepest measurement is noted on the way;
// from it and the pose, the axis-aligned box of voxels that can be updated at all (the camera
// frustum from the centre of projection to max depth + mu, widened by a voxel) bounds the voxel
// loop, which runs flattened over the box at II=1 and reads, updates and writes each voxel of the
// DRAM volume. The TSDF update is ref's (integrate_voxel_math.hpp) in fixed point (hw_types.hpp
// integrate_*). A call covers the slab [z_begin, z_end) of the volume, so several compute
// units can split one volume.
#include <hls_math.h>
#include <hls_stream.h>

#include "hlsfusion/vec.hpp"
#include "hw/hw_types.hpp"
#include "kernels/integrate/integrate_voxel_math.hpp"

namespace hf {
namespace hw {

/// What stays fixed over one call (s_axilite registers of the top).
struct IntegrateHwParams {
  int rows, cols;        ///< depth image
  int n;                 ///< volume resolution (voxels per side)
  int z_begin, z_end;    ///< the slab of voxel z this call updates
  float voxel_size_m;    ///< volume side / n
  float world_to_cam[12];  ///< row-major 3x4 [R | t]
  float cam_to_world[12];  ///< its inverse (the frustum's corners to volume coordinates)
  float fx, fy, cx, cy;    ///< intrinsics of the depth image
  float mu_m;
  int max_weight;
};

/// The voxel index box [lo, hi] per axis (empty when any lo > hi).
struct IntegrateBox {
  int lo[3], hi[3];
};

/// floor(f) for the box bounds (no <cmath> in synthesizable code).
inline int integrate_floor(float f) {
  const int i = static_cast<int>(f);
  return f < static_cast<float>(i) ? i - 1 : i;
}

/// The box of voxels whose centre can pass ref's tests: 0 < z <= d_max + mu (sdf > -mu needs
/// z < D + mu / r, r >= 1) and a pixel inside the image, i.e. the pyramid spanned by the centre
/// of projection and the four image corners at z = d_max + mu. Its world bounding box becomes
/// voxel indices, widened by one voxel for the rounding of ref's float positions, clipped to the
/// volume and the slab. A one-off computation per call, in float. (A template, like the kernel
/// it serves, on the design's largest volume side, which bounds p.n.)
template <int MAX_RES>
IntegrateBox integrate_frustum_box(const IntegrateHwParams& p, float d_max) {
  const float z_far = d_max + (p.mu_m > 0 ? p.mu_m : -p.mu_m);
  // The pixel test u in [0, cols - 1] is x/z in [(-cx - 1/2) / fx, (cols - 3/2 - cx) / fx].
  const float ax[2] = {(-p.cx - 0.5f) / p.fx, (static_cast<float>(p.cols) - 1.5f - p.cx) / p.fx};
  const float ay[2] = {(-p.cy - 0.5f) / p.fy, (static_cast<float>(p.rows) - 1.5f - p.cy) / p.fy};
  float lo[3], hi[3];
integrate_box_init:
  for (int i = 0; i < 3; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
    // clang-format on
    lo[i] = hi[i] = p.cam_to_world[4 * i + 3];  // the centre of projection
  }
integrate_box_corners:
  for (int c = 0; c < 4; ++c) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
    // clang-format on
    const float q[3] = {ax[c & 1] * z_far, ay[c >> 1] * z_far, z_far};
  integrate_box_axes:
    for (int i = 0; i < 3; ++i) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
      // clang-format on
      const float w = p.cam_to_world[4 * i] * q[0] + p.cam_to_world[4 * i + 1] * q[1] +
                      p.cam_to_world[4 * i + 2] * q[2] + p.cam_to_world[4 * i + 3];
      lo[i] = w < lo[i] ? w : lo[i];
      hi[i] = w > hi[i] ? w : hi[i];
    }
  }
  IntegrateBox b;
  const float inv_vs = 1.0f / p.voxel_size_m;
integrate_box_index:
  for (int i = 0; i < 3; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
    // clang-format on
    // Centres (k + 1/2) vs inside [lo, hi]: k in [lo / vs - 1/2, hi / vs - 1/2], plus a voxel each
    // way. Bounds far outside the volume are clipped before the conversion to int.
    const float flo = lo[i] * inv_vs - 0.5f, fhi = hi[i] * inv_vs - 0.5f;
    const float big = static_cast<float>((p.n < MAX_RES ? p.n : MAX_RES) + 2);
    b.lo[i] = integrate_floor(flo < -2.0f ? -2.0f : (flo > big ? big : flo));
    b.hi[i] = integrate_floor(fhi < -2.0f ? -2.0f : (fhi > big ? big : fhi)) + 2;
    b.lo[i] = b.lo[i] < 0 ? 0 : b.lo[i];
    b.hi[i] = b.hi[i] > p.n - 1 ? p.n - 1 : b.hi[i];
  }
  b.lo[2] = b.lo[2] < p.z_begin ? p.z_begin : b.lo[2];
  b.hi[2] = b.hi[2] > p.z_end - 1 ? p.z_end - 1 : b.hi[2];
  return b;
}

/// hls::sqrt for integrate_sdf (a functor: the math header takes the scalar's root from its caller).
struct IntegrateSqrt {
  integrate_sdf_t operator()(integrate_sdf_t x) const { return integrate_sdf_t(hls::sqrt(x)); }
};

/// Camera-frame centre of voxel (x, y, z): P0 + x Ex + y Ey + z Ez, exact products of the
/// fixed-point steps rounded once.
inline Vec3<integrate_pos_t> integrate_centre(const Vec3<integrate_pos_t>& p0, const Vec3<integrate_step_t> (&e)[3],
                                              int x, int y, int z) {
  return {integrate_pos_t(p0.x + x * e[0].x + y * e[1].x + z * e[2].x),
          integrate_pos_t(p0.y + x * e[0].y + y * e[1].y + z * e[2].y),
          integrate_pos_t(p0.z + x * e[0].z + y * e[1].z + z * e[2].z)};
}

/// The kernel stage: rows x cols depth pixels (metres) in; the voxels of the frustum box inside
/// the slab updated in `vol` (n^3 VoxelWords, index x + y n + z n^2); `visited` = the box's voxels.
template <int MAX_ROWS, int MAX_COLS, int MAX_RES>
void integrate_kernel(hls::stream<float>& depth_in, VoxelWord* vol, const IntegrateHwParams& p, unsigned& visited) {
  // The block: the whole depth map on chip (not static: several compute units may run at once).
  integrate_depth_t depth[MAX_ROWS][MAX_COLS];
  float d_max = 0.0f;
integrate_load_rows:
  for (int v = 0; v < p.rows; ++v) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
  integrate_load_cols:
    for (int u = 0; u < p.cols; ++u) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      const float d = depth_in.read();
      depth[v][u] = integrate_depth_t(d > 0.0f ? d : 0.0f);
      d_max = d > d_max ? d : d_max;
    }
  }
  visited = 0;
  if (!(d_max > 0.0f)) return;  // no measurement: ref updates nothing
  const IntegrateBox box = integrate_frustum_box<MAX_RES>(p, d_max);
  const int nx = box.hi[0] - box.lo[0] + 1, ny = box.hi[1] - box.lo[1] + 1, nz = box.hi[2] - box.lo[2] + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0) return;
  const int count = nx * ny * nz;

  // Steps of one voxel in camera coordinates and the centre of voxel (0, 0, 0).
  Vec3<integrate_step_t> e[3];
  Vec3<integrate_pos_t> p0;
  {
    const float vs = p.voxel_size_m;
    const float* m = p.world_to_cam;
    e[0] = {integrate_step_t(m[0] * vs), integrate_step_t(m[4] * vs), integrate_step_t(m[8] * vs)};
    e[1] = {integrate_step_t(m[1] * vs), integrate_step_t(m[5] * vs), integrate_step_t(m[9] * vs)};
    e[2] = {integrate_step_t(m[2] * vs), integrate_step_t(m[6] * vs), integrate_step_t(m[10] * vs)};
    // t + (E0 + E1 + E2) / 2, exactly in fixed point.
    const ap_ufixed<1, 0> half = 0.5;
    p0 = {integrate_pos_t(integrate_pos_t(m[3]) + (e[0].x + e[1].x + e[2].x) * half),
          integrate_pos_t(integrate_pos_t(m[7]) + (e[0].y + e[1].y + e[2].y) * half),
          integrate_pos_t(integrate_pos_t(m[11]) + (e[0].z + e[1].z + e[2].z) * half)};
  }
  const integrate_pix_t fx = p.fx, fy = p.fy, cx = p.cx, cy = p.cy;
  const integrate_pix_t max_u = p.cols - 1, max_v = p.rows - 1;
  const integrate_pos_t min_z = 0.0001f;
  const integrate_tsdf_t mu = p.mu_m, max_w = p.max_weight;
  const ap_ufixed<32, -14> unpack = 1.0 / 32766.0;  // packed tsdf -> [-1, 1]
  const ap_uint<15> pack = 32766;
  const IntegrateSqrt root;
  const int n = p.n;

  int x = box.lo[0], y = box.lo[1], z = box.lo[2];
integrate_voxels:
  for (int i = 0; i < count; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_RES*MAX_RES*MAX_RES
#pragma HLS PIPELINE II=1
#pragma HLS DEPENDENCE variable=vol inter false
    // clang-format on
    const Vec3<integrate_pos_t> pc = integrate_centre(p0, e, x, y, z);
    if (!(pc.z < min_z)) {
      integrate_pix_t u, v;
      integrate_pixel(fx, fy, cx, cy, Vec3<integrate_pix_t>{pc.x, pc.y, pc.z}, u, v);
      if (u >= 0 && u <= max_u && v >= 0 && v <= max_v) {
        const integrate_sdf_t d = depth[v.to_int()][u.to_int()];
        if (d != 0) {
          const int idx = x + y * n + z * n * n;
          const VoxelWord old = vol[idx];
          integrate_tsdf_t tsdf = old.tsdf * unpack, w = old.weight;
          const integrate_sdf_t sdf = integrate_sdf(d, Vec3<integrate_sdf_t>{pc.x, pc.y, pc.z}, root);
          if (integrate_voxel(tsdf, w, integrate_tsdf_t(sdf), mu, max_w)) {
            VoxelWord nv;
            nv.tsdf = static_cast<short>((tsdf * pack).to_int());
            nv.weight = static_cast<short>(w.to_int());
            vol[idx] = nv;
          }
        }
      }
    }
    if (x < box.hi[0]) {
      ++x;
    } else {
      x = box.lo[0];
      if (y < box.hi[1]) {
        ++y;
      } else {
        y = box.lo[1];
        ++z;
      }
    }
  }
  visited = static_cast<unsigned>(count);
}

}  // namespace hw
}  // namespace hf
