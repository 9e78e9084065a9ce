#pragma once
// track in HLS (thesis sec. 4.1.6): the current frame's vertex/normal pixels stream in raster
// order; the model maps (vertex + normal per pixel, world frame) stay in DRAM and reach the
// pipeline through a scratchpad of 2 dy + 1 model rows centred on the current row, refilled by
// one burst per model row as the current row advances. A projection landing outside the window
// is a scratchpad miss: the design cannot see the model there, so the pixel gets
// kTrackNoModel (-3), the code ref gives where the model has no data (reduce counts it among
// the "other" failures, exactly like a hole in the model). Arithmetic is fixed point
// (hw_types.hpp track_t / track_proj_t) through the same track_math.hpp functions ref uses.
#include <hls_stream.h>

#include "hlsfusion/vec.hpp"
#include "hw/hw_limits.hpp"
#include "hw/hw_types.hpp"
#include "kernels/track/track_math.hpp"

namespace hf {
namespace hw {

/// hf::kInvalidNormal (kernels.hpp, not synthesizable): normals with x == -2 are invalid.
constexpr float kTrackInvalidNormal = -2.0f;
/// The thesis's window: 41 model rows (|dy| <= 20).
constexpr int kTrackDefaultDy = kHwTrackDy;

/// A vertex and its normal (floats, as the CPU keeps them): the current frame's stream word and
/// the model maps' DRAM word (24 bytes, padded to 256 bits on an AXI stream).
struct TrackInWord {
  Vec3f vertex;
  Vec3f normal;
};

/// What stays fixed over one call (s_axilite registers of the top).
struct TrackHwParams {
  int rows, cols;          ///< current frame (the level being tracked)
  int ref_rows, ref_cols;  ///< model maps (the raycast's size)
  int dy;                  ///< scratchpad half-height in model rows: 2 dy + 1 rows, dy <= MAX_DY
  float pose[12];          ///< current camera to world, row-major 3x4 [R | t]
  float view[12];          ///< world to the model camera's (u z, v z, z): K [R_ref^T | -R_ref^T t_ref]
  float dist_threshold_m, normal_threshold;
};

/// The scratchpad's element: one model pixel in fixed point (converted once, at refill).
struct TrackModelPixel {
  Vec3<track_t> vertex, normal;
};

template <class T>
inline Rigid<T> track_rigid(const float (&m)[12]) {
  Rigid<T> r;
track_rigid_rows:
  for (int i = 0; i < 3; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
    // clang-format on
  track_rigid_cols:
    for (int j = 0; j < 3; ++j) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=3 max=3
#pragma HLS UNROLL
      // clang-format on
      r.r[i][j] = T(m[4 * i + j]);
    }
    r.t[i] = T(m[4 * i + 3]);
  }
  return r;
}

inline Vec3<track_t> track_fixed(const Vec3f& v) { return {track_t(v.x), track_t(v.y), track_t(v.z)}; }

/// The scratchpad as track_associate reads the model: row py sits in slot slot_hi - (loaded_hi -
/// py) (mod 2 dy + 1) when it lies within dy of `centre`; a row outside the window is a miss
/// (no model there, kTrackNoModel), as is a model pixel without a normal. Records whether the
/// pixel looked the model up and whether it missed.
template <int MAX_DY, int MAX_REF_COLS>
struct TrackWindowModel {
  const TrackModelPixel (*pad)[MAX_REF_COLS];
  int centre, dy, loaded_hi, slot_hi;
  bool looked_up, missed;
  bool lookup(int px, int py, Vec3<track_t>& vertex, Vec3<track_t>& normal) {
    looked_up = true;
    if (py < centre - dy || py > centre + dy) {
      missed = true;
      return false;
    }
    int slot = slot_hi - (loaded_hi - py);
    if (slot < 0) slot += 2 * dy + 1;
    const TrackModelPixel m = pad[slot][px];
    if (m.normal.x == track_t(kTrackInvalidNormal)) return false;
    vertex = m.vertex;
    normal = m.normal;
    return true;
  }
};

/// One pixel's association with the window: ref's chain (track_associate) in fixed point, the
/// transform and residual in track_t, the projection in track_proj_t. `centre` is the model row
/// the window is centred on; `slot_hi` holds model row `loaded_hi`.
template <int MAX_DY, int MAX_REF_COLS>
TrackWord track_pixel_hw(const TrackInWord& in, const Rigid<track_t>& T, const Rigid<track_proj_t>& view,
                         const TrackModelPixel (&pad)[2 * MAX_DY + 1][MAX_REF_COLS], const TrackHwParams& p,
                         int centre, int loaded_hi, int slot_hi, bool& lookup, bool& miss) {
  TrackWord o;
  o.error = 0.0f;
track_clear_j:
  for (int i = 0; i < 6; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=6 max=6
#pragma HLS UNROLL
    // clang-format on
    o.J[i] = 0.0f;
  }
  TrackWindowModel<MAX_DY, MAX_REF_COLS> model = {pad, centre, p.dy, loaded_hi, slot_hi, false, false};
  track_t e = 0;
  track_t J[6];
  o.result = track_associate(in.normal.x != kTrackInvalidNormal, track_fixed(in.vertex), track_fixed(in.normal), T,
                             view, p.ref_cols, p.ref_rows, model, track_t(p.dist_threshold_m),
                             track_t(p.normal_threshold), e, J);
  lookup = model.looked_up;
  miss = model.missed;
  if (o.result == kTrackInlier) {
    o.error = e.to_float();
  track_out_j:
    for (int i = 0; i < 6; ++i) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=6 max=6
#pragma HLS UNROLL
      // clang-format on
      o.J[i] = J[i].to_float();
    }
  }
  return o;
}

/// The kernel stage: rows x cols pixels in, the same count of TrackWord out. Before each row,
/// the model rows up to centre + dy are burst into the scratchpad (each model row once per
/// call); `lookups` / `misses` count projections inside the model image and those of them
/// outside the window.
template <int MAX_ROWS, int MAX_COLS, int MAX_REF_ROWS, int MAX_REF_COLS, int MAX_DY>
void track_kernel(hls::stream<TrackInWord>& in, hls::stream<TrackWord>& out, const TrackInWord* ref,
                  const TrackHwParams& p, unsigned& lookups, unsigned& misses) {
  // Static: the 2 MAX_DY + 1 rows are the design's BRAM (and too large for a C-simulation stack).
  static TrackModelPixel pad[2 * MAX_DY + 1][MAX_REF_COLS];
  const Rigid<track_t> T = track_rigid<track_t>(p.pose);
  const Rigid<track_proj_t> view = track_rigid<track_proj_t>(p.view);
  const int window = 2 * p.dy + 1;
  int loaded_hi = -1, slot_hi = window - 1;
  unsigned n_lookups = 0, n_misses = 0;
track_rows:
  for (int y = 0; y < p.rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
    // The model row seen straight across: the current frame may be a coarser pyramid level.
    const int centre = y * p.ref_rows / p.rows;
    const int want_hi = centre + p.dy < p.ref_rows - 1 ? centre + p.dy : p.ref_rows - 1;
    const int refills = want_hi - loaded_hi;
  track_refill_rows:
    for (int k = 0; k < refills; ++k) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=0 max=MAX_REF_ROWS
      // clang-format on
      ++loaded_hi;
      slot_hi = slot_hi + 1 == window ? 0 : slot_hi + 1;
      // One burst: model row loaded_hi into slot slot_hi, converted to fixed point on the way.
    track_refill_cols:
      for (int x = 0; x < p.ref_cols; ++x) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_REF_COLS
#pragma HLS PIPELINE II=1
        // clang-format on
        const TrackInWord w = ref[loaded_hi * p.ref_cols + x];
        pad[slot_hi][x].vertex = track_fixed(w.vertex);
        pad[slot_hi][x].normal = track_fixed(w.normal);
      }
    }
  track_cols:
    for (int x = 0; x < p.cols; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      bool lookup, miss;
      out.write(track_pixel_hw<MAX_DY, MAX_REF_COLS>(in.read(), T, view, pad, p, centre, loaded_hi, slot_hi,
                                                     lookup, miss));
      n_lookups += lookup ? 1u : 0u;
      n_misses += miss ? 1u : 0u;
    }
  }
  lookups = n_lookups;
  misses = n_misses;
}

}  // namespace hw
}  // namespace hf
