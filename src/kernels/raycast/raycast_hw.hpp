#pragma once
// raycast, hw schedule (SPEC raycast; the thesis's "Search" kernel, which it did not attempt).
//
// Three DATAFLOW stages: ray generation -> march -> write.
//  * raycast_rays: one ray per pixel, in 32x32-pixel tiles (neighbouring rays cross the same
//    bricks: 16x16 tiles refill ~20 % more bricks, raster rows ~3x more), set up in float as ref
//    does (direction, box/near/far interval), at II=4 (the march needs a ray per ~53 cycles).
//  * raycast_march: kRaycastSlots = 64 rays in flight, served round-robin, one sample per
//    iteration (II=1). A slot's next sample depends on its previous one (stop, step switch), so
//    interleaving 64 rays leaves 64 cycles for the chain position -> cache -> trilinear ->
//    decision -> t (estimated ~35 cycles, ~60 on the iteration of a hit, which divides).
//    t and the sample positions are ref's float expressions (t += step rounded to float,
//    p = origin + dir t, s = p / voxel - 0.5): ray parameters held as fixed point but rounded as
//    float, so every sample sits where ref's does. From the cell on, all is fixed point: floor
//    and weights (ray_sdf_t), the int16 corners, trilinear, the 0.8 / sign decisions.
//    Voxels come from a brick cache (src/hw/brick_cache.hpp): bricks of 8^3 trilinear cells stored
//    with a one-voxel apron (9^3 voxels), so a sample reads one brick; each brick is split into 8
//    parity banks (x&1, y&1, z&1), so the 2x2x2 corners of any cell sit in 8 different banks and
//    are read in one cycle. 8 sets x 4 ways (LRU) = 32 bricks (2 ways thrash: 64 interleaved rays
//    need several bricks of one set at once). The cache does not block: on a miss the slot loses
//    its turn and the refill engine, beside the march, fetches the brick (the AXI latency, then one
//    voxel per iteration: 729 voxels in the volume's x-fastest layout, 81 bursts of 9) while the
//    other rays go on sampling; the slot hits on a later turn. (Stopping the march for each refill
//    instead costs 35 % more cycles on the lr2 frames.)
//    Empty-space skipping: a bitmap of bricks (one bit per brick of cells, loaded on chip at the
//    start) marks bricks whose voxels are all >= kSkipTsdfPacked; a march sample there is >= 0.81
//    whatever its position, so it neither stops the ray nor switches to fine steps, and is
//    neither fetched nor interpolated (raycast_math.hpp's argument, as the fast schedule uses
//    it): ~70 % of the samples, and without it ~20x more refills. Its value is needed only if
//    the next sample crosses zero: then the slot re-samples it (one more iteration). The next
//    samples that stay in the same empty brick are passed in the same iteration (up to 4 more,
//    their t stepped exactly, their positions kept a margin inside the brick): 42 % fewer
//    iterations on the lr2 frames.
//    After a hit the slot samples the six central-difference points of the normal through the
//    same cache (6 more iterations).
//  * raycast_write: normalises the gradient (float, as vertex2normal stays float) and writes
//    vertex and normal (misses: vertex 0, normal invalid) to DRAM, at the pixel each result names
//    (rays finish out of order), II=3 on two AXI ports.
// The crossing t and the vertex are computed in float from the samples, with ref's formulas.
#include <ap_fixed.h>
#include <ap_int.h>
#include <hls_math.h>
#include <hls_stream.h>

#include "hlsfusion/vec.hpp"
#include "hw/brick_cache.hpp"
#include "hw/hw_limits.hpp"
#include "hw/hw_types.hpp"
#include "kernels/raycast/raycast_core.hpp"

namespace hf {
namespace hw {

constexpr int kRaycastMaxRows = kHwMaxRows;
constexpr int kRaycastMaxCols = kHwMaxCols;
constexpr int kRaycastMaxRes = kHwMaxVolumeRes;  ///< volume resolution (voxels per side)
constexpr int kRaycastTile = 32;     ///< rays are generated in tiles of 32x32 pixels
constexpr int kRaycastSlots = 64;    ///< rays in flight in the march (HLS DEPENDENCE distance below)
constexpr int kRaycastBrickShift = 3;
constexpr int kRaycastBrick = 1 << kRaycastBrickShift;   ///< cells per brick side
constexpr int kRaycastCacheSets = 8;
constexpr int kRaycastCacheWays = 4;
constexpr int kRaycastMaxBricks = kRaycastMaxRes / kRaycastBrick;  ///< bricks per side
constexpr int kRaycastEmptyWords = kRaycastMaxBricks * kRaycastMaxBricks * kRaycastMaxBricks / 32;
constexpr int kRaycastPosBias = 2048;  ///< s + bias >= 0 for every sample (ray_pos_t's range)
constexpr float kRaycastInvalidNormal = -2.0f;  ///< kernels.hpp kInvalidNormal
/// Iterations from a refill's request to its first voxel: the AXI read latency (~30 cycles on the
/// Zynq's HP ports), which also lets the victim's invalid tag reach every sample in flight
/// before its first voxel is overwritten.
constexpr int kRaycastDramLatency = 32;
/// Samples an empty brick's in-brick skip passes per iteration, beyond the current one (a coarse
/// step is ~2.4 voxels, a brick 8).
constexpr int kRaycastSkip = 4;
/// Distance (voxels) the skip keeps from a brick's faces: 2^-10, far above the position error.
constexpr double kRaycastSkipMargin = 1.0 / 1024;
/// Packed tsdf below which a sample switches to fine steps: 0.8f x 32766 (ref compares the float
/// tsdf with 0.8f).
constexpr double kRaycastFinePacked = static_cast<double>(0.8f) * 32766.0;

/// The brick cache of packed tsdf voxels (src/hw/brick_cache.hpp): 8^3-cell bricks as 9^3
/// voxels in 8 parity banks, 8 sets x 4 ways, refills after the DRAM latency.
typedef BrickCache<short, kRaycastBrickShift, kRaycastCacheSets, kRaycastCacheWays, kRaycastDramLatency>
    RayBrickCache;

/// The refill engine's view of the volume: voxel (x, y, z)'s packed tsdf.
struct RayVolumeTsdf {
  const VoxelWord* volume;
  int n;
  short operator()(int x, int y, int z) const { return volume[x + n * (y + n * z)].tsdf; }
};

/// The call's scalars (s_axilite). Floats are the values ref computes with.
struct RaycastArgs {
  float r[3][3];     ///< camera-to-world rotation
  float t[3];        ///< camera centre (world, m)
  float fx, fy, cx, cy;
  float size_m;      ///< volume side
  float voxel_m;     ///< size / resolution (ref's fine step)
  float inv_voxel;   ///< 1 / voxel_m
  float coarse_m;    ///< 0.75 mu (ref's coarse step)
  float near_m, far_m;
  int res;           ///< voxels per side
  int rows, cols;    ///< image size
  int row_begin, row_end;  ///< rows [row_begin, row_end) are cast (a band; the whole image: 0, rows)
};

/// One ray, from ray generation to the march.
struct RayJob {
  int pixel;  ///< y * cols + x
  bool live;  ///< the box / near / far interval is not empty
  float dir[3];
  ray_param_t t, t_far;
  ray_pos_t ds_fine[3], ds_coarse[3];  ///< cell-coordinate increment of a fine / coarse step (approximate)
};

/// One ray's result, from the march to the write stage.
struct RayHit {
  int pixel;
  bool hit;
  float vertex[3];
  ray_sdf_t grad[3];  ///< unnormalised gradient (packed tsdf per two voxels)
};

enum RaySlotState { kRayIdle = 0, kRayFirst = 1, kRayMarch = 2, kRayReeval = 3, kRayGrad = 4 };

/// A ray in flight.
struct RaySlot {
  int state;
  int pixel;
  float dir[3];
  ray_param_t t, t_prev, t_far;  ///< current sample, previous sample, end
  ray_pos_t ds_fine[3], ds_coarse[3];
  bool fine;   ///< fine steps (a sample below 0.8 was seen)
  bool known;  ///< f_t holds the previous sample's value (false: it lay in an empty brick)
  ray_sdf_t f_t, f_tt;
  int grad_k;  ///< next central-difference sample, 0..5 (+x, -x, +y, -y, +z, -z)
  float vertex[3];
  ray_sdf_t grad[3];
};

/// Component k of a vector.
inline float dir_k(const Vec3f& d, int k) { return k == 0 ? d.x : (k == 1 ? d.y : d.z); }

// ---- ray generation -------------------------------------------------------------------------

/// Rays of rows [row_begin, row_end) in tiles of kRaycastTile^2 pixels, raster order inside.
template <int MAX_ROWS, int MAX_COLS>
void raycast_rays(const RaycastArgs& a, hls::stream<RayJob>& rays) {
  Rigid<float> T;
pose_rows:
  for (int i = 0; i < 3; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
    // clang-format on
  pose_cols:
    for (int j = 0; j < 3; ++j) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
      // clang-format on
      T.r[i][j] = a.r[i][j];
    }
    T.t[i] = a.t[i];
  }
  const Vec3f origin{a.t[0], a.t[1], a.t[2]};
tile_rows:
  for (int ty = a.row_begin; ty < a.row_end; ty += kRaycastTile) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS/32
    // clang-format on
  tile_cols:
    for (int tx = 0; tx < a.cols; tx += kRaycastTile) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS/32
      // clang-format on
      const int y_end = ty + kRaycastTile < a.row_end ? ty + kRaycastTile : a.row_end;
      const int x_end = tx + kRaycastTile < a.cols ? tx + kRaycastTile : a.cols;
    tile_y:
      for (int y = ty; y < y_end; ++y) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=32
        // clang-format on
      tile_x:
        for (int x = tx; x < x_end; ++x) {
          // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=32
#pragma HLS PIPELINE II=4  // the march takes a ray per ~35 cycles: a ray per 4 cycles shares the float units 4x
          // clang-format on
          const Vec3f dir = ray_direction(T, static_cast<float>(x), static_cast<float>(y), a.fx, a.fy, a.cx, a.cy);
          float t_near = 0, t_far = 0;
          RayJob j;
          j.pixel = y * a.cols + x;
          j.live = ray_box(origin, dir, a.size_m, a.near_m, a.far_m, t_near, t_far);
          j.dir[0] = dir.x;
          j.dir[1] = dir.y;
          j.dir[2] = dir.z;
          j.t = t_near;
          j.t_far = t_far;
        ray_increments:
          for (int k = 0; k < 3; ++k) {
            // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
            // clang-format on
            // Only for the in-brick skip, which keeps a 2^-10 voxel margin: float is plenty.
            j.ds_fine[k] = dir_k(dir, k) * (a.inv_voxel * a.voxel_m);
            j.ds_coarse[k] = dir_k(dir, k) * (a.inv_voxel * a.coarse_m);
          }
          rays.write(j);
        }
      }
    }
  }
}

// ---- march ----------------------------------------------------------------------------------

/// Cell index (the lower corner voxel, clamped as volume_interp clamps) and trilinear weight of a
/// sample along one axis. Below the volume (floor(s) < 0) the corners clamp to voxel 0: weight 0
/// on cell 0 gives voxel 0 exactly; above it (floor(s) >= n - 1) both corners are voxel n - 1
/// (the brick apron clamps), whatever the weight.
inline void ray_cell(const ray_pos_t& s, int n, int& cell, ray_sdf_t& frac) {
  const ray_upos_t u = s + ray_pos_t(kRaycastPosBias);
  const int iu = u.to_int();  // truncation of a non-negative value: floor
  const int i = iu - kRaycastPosBias;
  frac = u - ray_upos_t(iu);
  cell = i;
  if (i < 0) {
    cell = 0;
    frac = 0;
  } else if (i > n - 1) {
    cell = n - 1;
  }
}

/// ref's float t + step: the exact fixed sum rounded to float (nearest even at the sum's 24th
/// significant bit), so that every sample sits at ref's t.
inline ray_param_t ray_next_t(const ray_param_t& t, const ray_param_t& step) {
  return ray_param_t(ray_param_t(t + step).to_float());
}

/// Cache set of a brick: a hash that spreads a ray front's neighbouring bricks over the sets.
inline int ray_cache_set(int bx, int by, int bz) { return (bx ^ (by * 5) ^ (bz * 11)) & (kRaycastCacheSets - 1); }

/// The 8 corners of cell l (brick-local, 0..7) of cache entry e, interpolated (raycast_core.hpp
/// trilinear) at weights f.
inline ray_sdf_t ray_interp(const RayBrickCache& cache, int e, const int (&l)[3], const ray_sdf_t (&f)[3]) {
  ray_sdf_t c[2][2][2];
  cache.corners(e, l, c);
  return trilinear(c, f[0], f[1], f[2]);
}

/// The march: rays from `rays`, results to `hits`, steps / fetches counted (see HwCounters).
template <int MAX_ROWS, int MAX_COLS, int MAX_RES>
void raycast_march(const VoxelWord* volume, const unsigned* empty_bricks, const RaycastArgs& a,
                   hls::stream<RayJob>& rays, hls::stream<RayHit>& hits, unsigned* steps_out,
                   unsigned* fetches_out) {
  const int n = a.res, nb = (n + kRaycastBrick - 1) >> kRaycastBrickShift;
  const int total = (a.row_end - a.row_begin) * a.cols;
  const ray_param_t fine_q = a.voxel_m, coarse_q = a.coarse_m;
  const ray_sdf_t fine_threshold = kRaycastFinePacked;
  const ray_pos_t skip_margin = kRaycastSkipMargin;
  const Vec3f origin{a.t[0], a.t[1], a.t[2]};
  // The empty-brick bitmap, on chip (bit i of word w: brick 32 w + i, x fastest).
  unsigned empty[kRaycastEmptyWords];
  const int words = (nb * nb * nb + 31) >> 5;
load_empty:
  for (int w = 0; w < words; ++w) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=8192
#pragma HLS PIPELINE II=1
    // clang-format on
    empty[w] = empty_bricks[w];
  }

  // The brick cache (its constructor partitions the banks, tags and ages) and its refill
  // engine's source, the volume in DRAM.
  RayBrickCache cache;
  const RayVolumeTsdf source = {volume, n};

  RaySlot slot[kRaycastSlots];
  // 64 entries of ~850 bits: distributed RAM (as BRAM it would take 24 blocks for its width).
  // clang-format off
#pragma HLS BIND_STORAGE variable=slot type=ram_2p impl=lutram
  // clang-format on
init_slots:
  for (int k = 0; k < kRaycastSlots; ++k) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=64 max=64
#pragma HLS UNROLL
    // clang-format on
    slot[k].state = kRayIdle;
  }

  int issued = 0, finished = 0, cur = 0;
  unsigned steps = 0;

march:
  while (finished < total) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=76800 max=40000000
#pragma HLS PIPELINE II=1
#pragma HLS DEPENDENCE variable=slot inter distance=64 true
#pragma HLS DEPENDENCE variable=cache.bank inter false
    // clang-format on
    ++steps;
    RaySlot r = slot[cur];
    bool wait = false;  // the sample's brick is not in the cache: the slot tries again next turn
    if (r.state == kRayIdle) {
      if (issued < total) {
        const RayJob j = rays.read();
        ++issued;
        r.pixel = j.pixel;
        r.t = j.t;
        r.t_prev = j.t;
        r.t_far = j.t_far;
      ray_load:
        for (int k = 0; k < 3; ++k) {
          // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
          // clang-format on
          r.dir[k] = j.dir[k];
          r.ds_fine[k] = j.ds_fine[k];
          r.ds_coarse[k] = j.ds_coarse[k];
        }
        r.fine = false;
        r.known = false;
        if (j.live) {
          r.state = kRayFirst;
        } else {
          RayHit h;
          h.pixel = j.pixel;
          h.hit = false;
          hits.write(h);
          ++finished;
        }
      }
    } else {
      // The sample this iteration takes: the march's, the previous one again, or a gradient point.
      ray_pos_t q[3];
    sample_position:
      for (int k = 0; k < 3; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
        // clang-format on
        // ref's float expressions: (origin + dir t) / voxel - 0.5, and for the gradient
        // (vertex +- voxel) / voxel - 0.5 on one axis.
        const ray_param_t ts = r.state == kRayReeval ? r.t_prev : r.t;
        const bool on_axis = (r.grad_k >> 1) == k;
        const float pk = r.state != kRayGrad ? a.t[k] + r.dir[k] * ts.to_float()
                         : on_axis             ? r.vertex[k] + ((r.grad_k & 1) ? -a.voxel_m : a.voxel_m)
                                               : r.vertex[k];
        q[k] = pk * a.inv_voxel - 0.5f;
      }
      int cell[3], l[3], bc[3];
      ray_sdf_t f[3];
    sample_cell:
      for (int k = 0; k < 3; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
        // clang-format on
        ray_cell(q[k], n, cell[k], f[k]);
        bc[k] = cell[k] >> kRaycastBrickShift;
        l[k] = cell[k] & (kRaycastBrick - 1);
      }
      const int brick = bc[0] + nb * (bc[1] + nb * bc[2]);
      const bool marching = r.state == kRayFirst || r.state == kRayMarch;
      const bool vouched = marching && ((empty[brick >> 5] >> (brick & 31)) & 1);
      ray_sdf_t v = 0;
      if (!vouched) {
        const int set = ray_cache_set(bc[0], bc[1], bc[2]);
        int victim = 0;
        const int way = cache.lookup(set, brick, victim);
        if (way >= 0) {
          cache.touch(set, way);
          v = ray_interp(cache, set * kRaycastCacheWays + way, l, f);
        } else {
          wait = true;
          // Miss with the engine free: refill the LRU way (invalid until its last voxel).
          if (cache.refill_idle()) cache.start_refill(set, victim, brick, bc[0], bc[1], bc[2]);
        }
      }
      if (!wait) {
        bool hit = false, miss = false, step = false;
        ray_sdf_t hit_ft = r.f_t, hit_ftt = v;
        if (r.state == kRayFirst) {
          // ref: no visible crossing when the ray starts inside or behind a surface.
          if (!vouched && !(v > 0)) {
            miss = true;
          } else {
            r.fine = !vouched && v < fine_threshold;
            r.known = !vouched;
            r.f_t = v;
            step = true;
          }
        } else if (r.state == kRayMarch) {
          if (vouched) {
            r.known = false;
            step = true;
          } else if (v < 0) {
            if (r.known) {
              hit = true;
            } else {
              r.f_tt = v;  // the previous sample lay in an empty brick: sample it again first
              r.state = kRayReeval;
            }
          } else {
            if (v < fine_threshold) r.fine = true;
            r.f_t = v;
            r.known = true;
            step = true;
          }
        } else if (r.state == kRayReeval) {
          hit = true;
          hit_ft = v;
          hit_ftt = r.f_tt;
        } else {  // kRayGrad: g = interp(+) - interp(-) per axis
          const int k = r.grad_k >> 1;
          r.grad[k] = (r.grad_k & 1) ? ray_sdf_t(r.grad[k] - v) : ray_sdf_t(r.grad[k] + v);
          if (++r.grad_k == 6) {
            RayHit h;
            h.pixel = r.pixel;
            h.hit = true;
          grad_out:
            for (int c = 0; c < 3; ++c) {
              // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
              // clang-format on
              h.vertex[c] = r.vertex[c];
              h.grad[c] = r.grad[c];
            }
            hits.write(h);
            ++finished;
            r.state = kRayIdle;
          }
        }
        if (step && vouched) {
          // In-brick skip: the next samples that still lie in this empty brick are vouched too
          // (a brick is convex: if sample m lies inside, so do 1 .. m - 1). Up to kRaycastSkip of
          // them are passed in this iteration, their t stepped exactly as ref steps it, their
          // positions approximated (q + j ds) and kept 2^-10 voxel inside the brick's faces
          // (far more than ref's float rounding of a position). Faces at the volume's edge are
          // open: cells beyond clamp into the edge brick.
          const ray_param_t step_q = r.fine ? fine_q : coarse_q;
          ray_param_t tj = r.t;
          bool inside = true;
        skip_samples:
          for (int jj = 1; jj <= kRaycastSkip; ++jj) {
            // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
#pragma HLS UNROLL
            // clang-format on
            const ray_param_t tn = ray_next_t(tj, step_q);
            bool in = tn < r.t_far;
          skip_axes:
            for (int k = 0; k < 3; ++k) {
              // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
              // clang-format on
              const ray_pos_t qk = q[k] + (r.fine ? r.ds_fine[k] : r.ds_coarse[k]) * jj;
              const int lo = bc[k] << kRaycastBrickShift, hi = lo + kRaycastBrick;
              const ray_pos_t lo_in = ray_pos_t(lo) + skip_margin, hi_in = ray_pos_t(hi) - skip_margin;
              if (bc[k] > 0 && qk < lo_in) in = false;
              if (hi <= n - 1 && !(qk < hi_in)) in = false;
            }
            inside = inside && in;
            if (inside) tj = tn;
          }
          r.t = tj;
        }
        if (step) {
          // ref's float t += step: the exact fixed sum rounded to float (round to nearest even
          // at the sum's 24th significant bit), so that every sample sits at ref's t.
          r.t_prev = r.t;
          r.t = ray_next_t(r.t, r.fine ? fine_q : coarse_q);
          r.state = kRayMarch;
          if (!(r.t < r.t_far)) miss = true;  // ref's loop test
        }
        if (hit) {
          // ref: t + step * f_tt / (f_t - f_tt), vertex = origin + t dir, in float.
          const float step_m = r.fine ? a.voxel_m : a.coarse_m;
          const float ft = hit_ft.to_float(), ftt = hit_ftt.to_float();
          const float th = r.t.to_float() + step_m * ftt / (ft - ftt);
          const Vec3f dir{r.dir[0], r.dir[1], r.dir[2]};
          const Vec3f vtx = origin + dir * th;
          r.vertex[0] = vtx.x;
          r.vertex[1] = vtx.y;
          r.vertex[2] = vtx.z;
          r.grad[0] = r.grad[1] = r.grad[2] = 0;
          r.grad_k = 0;
          r.state = kRayGrad;
        }
        if (miss) {
          RayHit h;
          h.pixel = r.pixel;
          h.hit = false;
          hits.write(h);
          ++finished;
          r.state = kRayIdle;
        }
      }
    }
    slot[cur] = r;
    cur = cur + 1 == kRaycastSlots ? 0 : cur + 1;

    // The refill engine, beside the march (hit under miss): the DRAM latency, then one voxel per
    // iteration (x fastest: 81 bursts of 9 voxels).
    cache.refill_step(source, n);
  }
  *steps_out = steps;
  *fetches_out = cache.refills();
}

// ---- write ----------------------------------------------------------------------------------

/// Normalises each hit's gradient (float, ref's normalize) and writes vertex and normal maps.
template <int MAX_ROWS, int MAX_COLS>
void raycast_write(hls::stream<RayHit>& hits, float* vertex, float* normal, const RaycastArgs& a) {
  const int total = (a.row_end - a.row_begin) * a.cols;
write_pixels:
  for (int i = 0; i < total; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS*MAX_COLS
#pragma HLS PIPELINE II=3  // three scattered 32-bit writes per map and pixel; the march needs ~70 cycles per pixel
    // clang-format on
    const RayHit h = hits.read();
    float v[3] = {0, 0, 0}, nrm[3] = {kRaycastInvalidNormal, 0, 0};
    if (h.hit) {
      const Vec3f g{h.grad[0].to_float(), h.grad[1].to_float(), h.grad[2].to_float()};
      const float len2 = dot(g, g);
      v[0] = h.vertex[0];
      v[1] = h.vertex[1];
      v[2] = h.vertex[2];
      if (len2 > 0) {
        const Vec3f un = g * (1.0f / hls::sqrt(len2));
        nrm[0] = un.x;
        nrm[1] = un.y;
        nrm[2] = un.z;
      }
    }
  write_components:
    for (int c = 0; c < 3; ++c) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
      // clang-format on
      vertex[3 * h.pixel + c] = v[c];
      normal[3 * h.pixel + c] = nrm[c];
    }
  }
}

}  // namespace hw
}  // namespace hf
