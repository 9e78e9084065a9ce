// The nine kernels' synthesis tops as data for the resource estimator: arrays and operators read
// off src/kernels/<kernel>/<kernel>_top.cpp and <kernel>_hw.hpp (every line names its source),
// sized by ResourceOptions (defaults: src/hw/hw_limits.hpp). ESTIMATES; rules in resources.cpp.
//
// Conventions: a multiplier's operands are given signed-equivalent (an unsigned w-bit operand as
// w + 1); ap_fixed products keep full precision until assigned, so a product of two 40-bit values
// is a 40x40 multiplier and a sum of such products an 81-bit adder; an ap_fixed quotient
// a / b has W_a + F_b + 1 bits (ap_fixed's operator/). Operators in a pipelined loop at II=1 are
// each their own unit; at II=k they are shared k ways; in non-pipelined setup code they are
// counted at the widest step (what runs in parallel).
#include "fpga/model/resource_designs.hpp"

#include <algorithm>
#include <stdexcept>

namespace hf {
namespace fpga {
namespace detail {

namespace {

int ceil_div(int a, int b) { return (a + b - 1) / b; }

// ---- the first five: core + read / write stages + AXI adapters (src/kernels/<k>/<k>_top.cpp) ----

/// A top's DATAFLOW around its kernel stage: read_image -> stream -> kernel -> stream ->
/// write_image, an m_axi bundle for each image (gmem0 in, gmem1 out) and the AXI-Lite registers.
void stream_top(DesignSpec& d, const std::string& top, int in_bits, int out_bits, const std::string& regs, int nregs) {
  image_stage(d, top + " read_image", in_bits);
  image_stage(d, top + " write_image", out_bits);
  fifo(d, top + " s_in (hls::stream, depth 2)", 2, in_bits);
  fifo(d, top + " s_out (hls::stream, depth 2)", 2, out_bits);
  m_axi(d, top + " gmem0 (in)", in_bits, true, false);
  m_axi(d, top + " gmem1 (out)", out_bits, false, true);
  axilite(d, top + " (" + regs + ")", nregs);
}

DesignSpec mm2m_top(const ResourceOptions& o) {
  DesignSpec d{"mm2m_sample", {}, {}, {}};
  mm2m_core(d, o.sensor_cols / 8);
  op(d, "mm2m_write: out words (mm2m_out_words)", Op::add, 32, 0, 2);
  stream_top(d, "mm2m_sample_top", 128, 128, "in, out, in_rows, in_words, ratio_log2, units_per_metre, ctrl", 7);
  return d;
}

DesignSpec bilateral_top(const ResourceOptions& o) {
  DesignSpec d{"bilateral_filter", {}, {}, {}};
  bilateral_core(d, 2 * o.bilateral_radius + 1, o.max_cols);
  stream_top(d, "bilateral_filter_top", 32, 32, "in, out, rows, cols, gaussian_delta, e_delta_m, ctrl", 7);
  return d;
}

DesignSpec half_sample_top(const ResourceOptions& o) {
  DesignSpec d{"half_sample", {}, {}, {}};
  half_sample_core(d, o.max_cols / 4);  // half_sample_top.hpp kHalfSampleMaxWords
  stream_top(d, "half_sample_top", 128, 64, "in, out, in_rows, in_words, e_delta_m, ctrl", 6);
  return d;
}

DesignSpec depth2vertex_top(const ResourceOptions&) {
  DesignSpec d{"depth2vertex", {}, {}, {}};
  depth2vertex_core(d);
  stream_top(d, "depth2vertex_top", 32, 128, "in, out, rows, cols, fx, fy, cx, cy, ctrl", 9);
  return d;
}

DesignSpec vertex2normal_top(const ResourceOptions& o) {
  DesignSpec d{"vertex2normal", {}, {}, {}};
  vertex2normal_core(d, o.max_cols);
  stream_top(d, "vertex2normal_top", 128, 128, "in, out, rows, cols, ctrl", 5);
  return d;
}

// ---- track (track_hw.hpp track_kernel / track_pixel_hw, track_top.cpp track_top) ---------------

DesignSpec track_top(const ResourceOptions& o) {
  DesignSpec d{"track", {}, {}, {}};
  const std::string k = "track_kernel", p = "track_pixel_hw";
  // track_t = ap_fixed<40,6>, track_proj_t = ap_fixed<38,16> (hw_types.hpp)
  array(d, k + " pad[2 MAX_DY + 1][MAX_REF_COLS] (TrackModelPixel: Vec3<track_t> vertex, normal, one array per member)",
        static_cast<int64_t>(2 * o.track_dy + 1) * o.max_cols, 40, 1, 6);
  op(d, k + ": track_rigid<track_t>(pose) (once per call, unrolled)", Op::f2fix, 40, 0, 12);
  op(d, k + ": track_rigid<track_proj_t>(view) (once per call, unrolled)", Op::f2fix, 38, 0, 12);
  op(d, k + ": T, view registers", Op::reg, 12 * 40 + 12 * 38);
  op(d, p + ": dist_threshold, normal_threshold -> track_t", Op::f2fix, 40, 0, 2);
  op(d, p + ": dist_threshold^2 (loop-invariant, hoisted)", Op::mul, 40, 40);
  mul_low(d, k + ": centre = y * ref_rows / rows (per row)", 32, 32, 32);
  op(d, k + ": centre = y * ref_rows / rows (per row, int division)", Op::div, 32, 32);
  op(d, k + ": want_hi, refills, slot_hi", Op::add, 32, 0, 3);
  op(d, k + ": want_hi clamp, slot wrap", Op::cmp, 32, 0, 2);
  loop_nest(d, k + " track_refill_rows / track_refill_cols", 2);
  mul_low(d, k + ": ref[loaded_hi * ref_cols + x]", 32, 32, 32);
  op(d, k + ": refill track_fixed(w.vertex), track_fixed(w.normal)", Op::f2fix, 40, 0, 6);
  loop_nest(d, k + " track_rows / track_cols", 2);
  op(d, p + ": in.normal.x == kTrackInvalidNormal", Op::fcmp);
  op(d, p + ": track_fixed(in.vertex), track_fixed(in.normal)", Op::f2fix, 40, 0, 6);
  op(d, p + ": transform(T, v) = R v + t (track_t products)", Op::mul, 40, 40, 9);
  op(d, p + ": transform(T, v) sums", Op::add, 82, 0, 9);
  op(d, p + ": rotate(T, n)", Op::mul, 40, 40, 9);
  op(d, p + ": rotate(T, n) sums", Op::add, 82, 0, 6);
  op(d, p + ": p_proj = track_proj_t(p_world) (rounding)", Op::add, 38, 0, 3);
  op(d, p + ": track_project transform(view, p_proj)", Op::mul, 38, 38, 9);
  op(d, p + ": track_project transform sums", Op::add, 78, 0, 9);
  op(d, p + ": track_project q.z > 0", Op::cmp, 38);
  op(d, p + ": track_project q.x / q.z, q.y / q.z (38 + 22 + 1 bits)", Op::div, 61, 38, 2);
  op(d, p + ": track_project + 0.5", Op::add, 61, 0, 2);
  op(d, p + ": track_project u, v inside the model image", Op::cmp, 61, 0, 4);
  op(d, p + ": window test py vs centre +- dy, slot", Op::add, 32, 0, 4);
  op(d, p + ": window test py vs centre +- dy, slot", Op::cmp, 32, 0, 3);
  op(d, p + ": pad[slot][px] address (slot * MAX_REF_COLS, a constant)", Op::mul, 32, 0);
  op(d, p + ": m.normal.x == invalid", Op::cmp, 40);
  op(d, p + ": track_residual diff = ref_vertex - p_world", Op::add, 41, 0, 3);
  op(d, p + ": track_residual dot(diff, diff), dot(n_world, ref_normal), dot(ref_normal, diff)", Op::mul, 40, 40, 9);
  op(d, p + ": track_residual dot sums", Op::add, 82, 0, 6);
  op(d, p + ": track_residual |diff|^2 > dist^2, n . n_ref < threshold", Op::cmp, 82, 0, 2);
  op(d, p + ": track_residual cross(p_world, ref_normal)", Op::mul, 40, 40, 6);
  op(d, p + ": track_residual cross differences", Op::add, 81, 0, 3);
  op(d, p + ": e, J[0..5] .to_float()", Op::fix2f, 40, 0, 7);
  op(d, p + ": result / inlier select of the 8 output lanes", Op::mux, 32, 0, 16);
  op(d, k + ": n_lookups, n_misses", Op::add, 32, 0, 2);
  image_stage(d, "track_top read_image (TrackInWord, 6 floats)", 192);
  image_stage(d, "track_top write_image (TrackWord, 256 bits)", 256);
  fifo(d, "track_top pixels (hls::stream<TrackInWord>)", 2, 192);
  fifo(d, "track_top results (hls::stream<TrackWord>)", 2, 256);
  m_axi(d, "track_top gmem0 (in, 24-byte words on a 256-bit port)", 256, true, false);
  m_axi(d, "track_top gmem1 (ref)", 256, true, false);
  m_axi(d, "track_top gmem2 (out)", 256, false, true);
  axilite(d, "track_top (TrackHwParams: 5 ints, 26 floats; lookups, misses; 3 pointers; ctrl)", 37);
  return d;
}

// ---- reduce (reduce_hw.hpp reduce_kernel, reduce_top.cpp) -------------------------------------

DesignSpec reduce_top(const ResourceOptions&) {
  DesignSpec d{"reduce", {}, {}, {}};
  const std::string k = "reduce_kernel";
  // reduce_in_t = ap_fixed<40,6>, reduce_acc_t = ap_fixed<98,30>
  array(d, k + " s[32] (reduce_acc_t, ARRAY_PARTITION complete)", 32, 98, 1, 1, Storage::registers);
  op(d, k + ": w.result < 1, == -4, == -5", Op::cmp, 32, 0, 3);
  op(d, k + ": reduce_in_t(w.error), reduce_in_t(w.J[k])", Op::f2fix, 40, 0, 7);
  op(d, k + ": reduce_products e e, e J (6), J J upper triangle (21)", Op::mul, 40, 40, 28);
  op(d, k + ": reduce_products s[k] += product", Op::add, 98, 0, 28);
  op(d, k + ": s[28] += 1, reduce_count_failure s[29..31] += 1", Op::add, 98, 0, 4);
  op(d, k + " reduce_out: s[k] at a runtime k (32:1)", Op::mux, 98, 0, 31);
  loop_nest(d, k + " reduce_pixels, reduce_out", 2);
  image_stage(d, "reduce_top read_image (TrackWord)", 256);
  image_stage(d, "reduce_top write_image (reduce_acc_t)", 98);
  fifo(d, "reduce_top pixels (hls::stream<TrackWord>)", 2, 256);
  fifo(d, "reduce_top result (hls::stream<reduce_acc_t>)", 2, 98);
  m_axi(d, "reduce_top gmem0 (in)", 256, true, false);
  m_axi(d, "reduce_top gmem1 (sums, 98-bit words on a 128-bit port)", 128, false, true);
  axilite(d, "reduce_top (in, sums, n, ctrl)", 4);
  return d;
}

// ---- integrate (integrate_hw.hpp integrate_kernel, integrate_top.cpp) --------------------------

DesignSpec integrate_top(const ResourceOptions& o) {
  DesignSpec d{"integrate", {}, {}, {}};
  const std::string k = "integrate_kernel", f = "integrate_frustum_box + step setup";
  array(d, k + " depth[MAX_ROWS][MAX_COLS] (integrate_depth_t = ap_ufixed<24,5>, the on-chip block)",
        static_cast<int64_t>(o.max_rows) * o.max_cols, 24);
  loop_nest(d, k + " integrate_load_rows / integrate_load_cols", 2);
  op(d, k + ": integrate_depth_t(d > 0 ? d : 0)", Op::f2fix, 24);
  op(d, k + ": d > 0, d > d_max", Op::fcmp, 0, 0, 2);
  op(d, k + ": d_max register and select", Op::mux, 32);
  // Setup once per call in float; not pipelined, so counted at its widest step: the three
  // unrolled axes of a frustum corner (3 x 3 multiply-adds) and the four field-of-view divisions.
  op(d, f + " (float, widest step): corner w = R q + t, voxel steps m * vs", Op::fmul, 0, 0, 9);
  op(d, f + " (float, widest step): sums, bounds", Op::fadd, 0, 0, 9);
  op(d, f + " (float, widest step): (-cx - 0.5) / fx and the other three", Op::fdiv, 0, 0, 4);
  op(d, f + " (float, widest step): min / max / clip", Op::fcmp, 0, 0, 12);
  op(d, f + ": integrate_floor (float -> int, int -> float)", Op::f2fix, 32, 0, 6);
  op(d, f + ": integrate_floor (float -> int, int -> float)", Op::fix2f, 32, 0, 6);
  op(d, f + ": e[], p0, mu, max_w -> fixed", Op::f2fix, 32, 0, 14);
  op(d, f + ": fx, fy, cx, cy -> integrate_pix_t", Op::f2fix, 40, 0, 4);
  mul_low(d, f + ": count = nx ny nz", 32, 32, 32, 2);
  const std::string v = "integrate_voxels";
  loop_nest(d, k + " " + v, 1);
  op(d, v + ": x, y, z stepping over the box", Op::add, 32, 0, 3);
  op(d, v + ": x, y, z stepping over the box", Op::cmp, 32, 0, 2);
  op(d, v + ": x, y, z stepping over the box", Op::mux, 32, 0, 2);
  op(d, v + ": integrate_centre x Ex + y Ey + z Ez (int x integrate_step_t)", Op::mul, 32, 32, 9);
  op(d, v + ": integrate_centre P0 + ...", Op::add, 66, 0, 9);
  op(d, v + ": pc.z < min_z", Op::cmp, 32);
  op(d, v + ": integrate_pixel fx x, fy y (integrate_pix_t = ap_fixed<40,17>)", Op::mul, 40, 40, 2);
  op(d, v + ": integrate_pixel (fx x) / z (80-bit product / 40 bits: 80 + 23 + 1)", Op::div, 104, 40, 2);
  op(d, v + ": integrate_pixel + cx + 0.5", Op::add, 104, 0, 4);
  op(d, v + ": u, v inside the image", Op::cmp, 40, 0, 4);
  op(d, v + ": depth[v][u] address (v * MAX_COLS, a constant)", Op::mul, 32, 0);
  op(d, v + ": depth[v][u] address", Op::add, 32);
  op(d, v + ": d != 0", Op::cmp, 24);
  mul_low(d, v + ": idx = x + y n + z n^2", 32, 32, 32, 2);
  mul_low(d, v + ": n^2 (loop-invariant)", 32, 32, 32, 1);
  op(d, v + ": idx sums", Op::add, 32, 0, 2);
  op(d, v + ": old.tsdf * unpack (int16 x ap_ufixed<32,-14>)", Op::mul, 16, 33);
  op(d, v + ": integrate_sdf 1 / z (integrate_sdf_t = ap_fixed<42,16>: 42 + 26 + 1)", Op::div, 69, 42);
  op(d, v + ": integrate_sdf a = x inv_z, b = y inv_z", Op::mul, 42, 42, 2);
  op(d, v + ": integrate_sdf a a, b b", Op::mul, 42, 42, 2);
  op(d, v + ": integrate_sdf 1 + a^2 + b^2", Op::add, 85, 0, 2);
  op(d, v + ": integrate_sdf hls::sqrt(r2) (42-bit in, 34-bit root)", Op::sqrt, 42, 34);
  op(d, v + ": integrate_sdf depth - z", Op::add, 43);
  op(d, v + ": integrate_sdf (depth - z) * root", Op::mul, 43, 42);
  op(d, v + ": integrate_voxel sdf > -mu (integrate_tsdf_t = ap_fixed<32,10>)", Op::add, 32);
  op(d, v + ": integrate_voxel sdf > -mu", Op::cmp, 32);
  op(d, v + ": integrate_voxel f = sdf / mu (32 + 22 + 1)", Op::div, 55, 32);
  op(d, v + ": integrate_voxel min(1, f), clamp to [-1, 1], weight cap", Op::cmp, 32, 0, 4);
  op(d, v + ": integrate_voxel min(1, f), clamp to [-1, 1], weight cap", Op::mux, 32, 0, 4);
  op(d, v + ": integrate_voxel weight * tsdf", Op::mul, 32, 32);
  op(d, v + ": integrate_voxel weight * tsdf + f", Op::add, 65);
  op(d, v + ": integrate_voxel weight + 1", Op::add, 33);
  op(d, v + ": integrate_voxel (w tsdf + f) / (w + 1) (65-bit numerator: 65 + 22 + 1)", Op::div, 88, 33);
  op(d, v + ": tsdf * 32766 (a constant)", Op::mul, 32, 0);
  image_stage(d, "integrate_top read_image", 32);
  fifo(d, "integrate_top pixels (hls::stream<float>)", 2, 32);
  m_axi(d, "integrate_top gmem0 (depth)", 32, true, false);
  m_axi(d, "integrate_top gmem1 (vol, read-modify-write)", 32, true, true);
  axilite(d, "integrate_top (IntegrateHwParams: 36 words; visited; 2 pointers; ctrl)", 40);
  return d;
}

// ---- raycast (raycast_hw.hpp raycast_rays / raycast_march / raycast_write, brick_cache.hpp) ----

void raycast_rays(DesignSpec& d) {
  const std::string r = "raycast_rays (II=4: a unit serves 4 operations of its kind)";
  // Per ray: ray_direction 2 fsub, 2 fdiv, rotate 9 fmul + 6 fadd; ray_box 3 slabs of 1 fdiv,
  // 2 fmul, 1 fsub, 6 fcmp, plus t_near < t_far; ds_fine / ds_coarse 6 fmul (+2 invariant).
  op(d, r + ": ray_direction, ray_box (5 divisions)", Op::fdiv, 0, 0, ceil_div(5, 4));
  op(d, r + ": rotate, ray_slab, increments (23 products)", Op::fmul, 0, 0, ceil_div(23, 4));
  op(d, r + ": x - cx, y - cy, rotate sums, size - o (11 sums)", Op::fadd, 0, 0, ceil_div(11, 4));
  op(d, r + ": ray_slab tests, t_near < t_far (19 compares)", Op::fcmp, 0, 0, ceil_div(19, 4));
  op(d, r + ": t, t_far, ds_fine, ds_coarse -> fixed (8 conversions)", Op::f2fix, 40, 0, ceil_div(8, 4));
  op(d, r + ": float(x), float(y)", Op::fix2f, 32, 0, 1);
  mul_low(d, r + ": pixel = y * cols + x", 32, 32, 32);
  loop_nest(d, r + " tile_rows / tile_cols / tile_y / tile_x", 4);
  op(d, r + ": y_end, x_end", Op::add, 32, 0, 2);
  op(d, r + ": y_end, x_end", Op::mux, 32, 0, 2);
}

void raycast_march(DesignSpec& d, const ResourceOptions& o) {
  const std::string m = "raycast_march (II=1)", c = "BrickCache";
  const int bricks = o.volume_res / 8;
  array(d, m + " empty[kRaycastEmptyWords] (the empty-brick bitmap)",
        std::max<int64_t>(1, static_cast<int64_t>(bricks) * bricks * bricks / 32), 32);
  array(d, c + "::bank[8][kEntries * kBankWords] (8 parity banks, 32 entries x 125 voxels of int16)", 8 * 32 * 125, 16,
        8);
  array(d, c + "::tag[32], age[32] (ARRAY_PARTITION complete)", 64, 32, 1, 1, Storage::registers);
  array(d, m + " slot[64] (RaySlot, ~830 bits, BIND_STORAGE impl=lutram)", 64, 830, 1, 1, Storage::lutram);
  op(d, m + ": RaySlot r, the slot in flight", Op::reg, 830);
  op(d, m + ": RaySlot r updates (state machine, several sources per field)", Op::mux, 830, 0, 3);
  loop_nest(d, m + " load_empty", 1);
  loop_nest(d, m + " march", 1);
  op(d, m + ": issued, finished, steps, cur", Op::add, 32, 0, 4);
  op(d, m + ": issued, finished, steps, cur", Op::cmp, 32, 0, 3);
  // sample_position, per axis: origin + dir t (or the gradient point) -> * inv_voxel - 0.5
  op(d, m + " sample_position: ts.to_float()", Op::fix2f, 40);
  op(d, m + " sample_position: dir t, p inv_voxel", Op::fmul, 0, 0, 6);
  op(d, m + " sample_position: origin +, vertex +- voxel, - 0.5", Op::fadd, 0, 0, 9);
  op(d, m + " sample_position: march / gradient select", Op::mux, 32, 0, 6);
  op(d, m + " sample_position: q[k] = ray_pos_t(float)", Op::f2fix, 40, 0, 3);
  op(d, m + " ray_cell: s + bias, frac", Op::add, 40, 0, 6);
  op(d, m + " ray_cell: clamps", Op::cmp, 32, 0, 6);
  op(d, m + " ray_cell: clamps", Op::mux, 36, 0, 6);
  mul_low(d, m + ": brick = bc0 + nb (bc1 + nb bc2)", 32, 32, 32, 2);
  op(d, m + ": brick index sums", Op::add, 32, 0, 2);
  op(d, m + ": empty[brick >> 5] bit (32:1)", Op::mux, 1, 0, 31);
  op(d, m + ": ray_cache_set by * 5, bz * 11 (constants, 3 bits used)", Op::mul, 3, 0, 2);
  op(d, c + "::lookup: tag == k, age == WAYS - 1 (4 ways)", Op::cmp, 32, 0, 8);
  op(d, c + "::lookup: tag / age of the set (runtime set, 8:1 per way)", Op::mux, 32, 0, 56);
  op(d, c + "::touch / start_refill: age updates", Op::cmp, 32, 0, 4);
  op(d, c + "::touch / start_refill: age updates", Op::add, 32, 0, 4);
  op(d, c + "::touch / start_refill: writes into the 32 partitioned tags and ages", Op::mux, 32, 0, 64);
  op(d, c + "::corners: 8 bank addresses (e * 125 + ..., constants)", Op::mul, 12, 0, 24);
  op(d, c + "::corners: 8 bank addresses", Op::add, 12, 0, 24);
  op(d, m + " trilinear (raycast_core.hpp, ray_sdf_t = ap_fixed<36,18>): 7 x b - a", Op::add, 37, 0, 7);
  op(d, m + " trilinear: 7 x (b - a) * f", Op::mul, 37, 36, 7);
  op(d, m + " trilinear: 7 x a + ...", Op::add, 73, 0, 7);
  op(d, m + ": v > 0, v < fine_threshold, v < 0", Op::cmp, 36, 0, 3);
  op(d, m + ": grad[k] +- v", Op::add, 36);
  op(d, m + ": grad[k] +- v", Op::mux, 36, 0, 3);
  op(d, m + " skip_samples (4 unrolled): ray_next_t t + step", Op::add, 40, 0, 4);
  op(d, m + " skip_samples: ray_next_t rounding to float", Op::fix2f, 40, 0, 4);
  op(d, m + " skip_samples: ray_next_t rounding to float", Op::f2fix, 40, 0, 4);
  op(d, m + " skip_samples: tn < t_far", Op::cmp, 40, 0, 4);
  op(d, m + " skip_samples: q + ds jj (jj a constant per unrolled sample)", Op::mul, 40, 0, 12);
  op(d, m + " skip_samples: q + ds jj", Op::add, 40, 0, 12);
  op(d, m + " skip_samples: fine / coarse ds", Op::mux, 40, 0, 3);
  op(d, m + " skip_samples: brick faces lo_in, hi_in", Op::add, 40, 0, 6);
  op(d, m + " skip_samples: inside the brick's faces", Op::cmp, 40, 0, 24);
  op(d, m + " step: ray_next_t", Op::add, 40);
  op(d, m + " step: ray_next_t rounding to float", Op::fix2f, 40);
  op(d, m + " step: ray_next_t rounding to float", Op::f2fix, 40);
  op(d, m + " step: t < t_far", Op::cmp, 40);
  op(d, m + " hit: f_t, f_tt, t .to_float()", Op::fix2f, 40, 0, 3);
  op(d, m + " hit: ft - ftt, t + ..., origin + dir th", Op::fadd, 0, 0, 5);
  op(d, m + " hit: step ftt, dir th", Op::fmul, 0, 0, 4);
  op(d, m + " hit: / (ft - ftt)", Op::fdiv);
  op(d, c + "::refill_step: clamps to n - 1, counters ri, rj, rk", Op::add, 32, 0, 6);
  op(d, c + "::refill_step: clamps to n - 1, counters ri, rj, rk", Op::cmp, 32, 0, 6);
  op(d, c + "::refill_step: clamps to n - 1", Op::mux, 32, 0, 3);
  mul_low(d, "RayVolumeTsdf: volume[x + n (y + n z)]", 32, 32, 32, 2);
  op(d, "RayVolumeTsdf: address sums", Op::add, 32, 0, 2);
  op(d, c + "::refill_step: bank address (entry * 125 + ..., constants)", Op::mul, 12, 0, 2);
  op(d, c + "::refill_step: bank address", Op::add, 12, 0, 3);
  op(d, c + "::refill_step: latency counter, state", Op::add, 32);
  op(d, c + "::refill_step: latency counter, state", Op::cmp, 32);
}

void raycast_write(DesignSpec& d) {
  const std::string w = "raycast_write (II=3: a unit serves 3 operations of its kind)";
  op(d, w + ": grad .to_float() (3)", Op::fix2f, 36, 0, 1);
  op(d, w + ": dot(g, g), g * (1 / sqrt) (6 products)", Op::fmul, 0, 0, 2);
  op(d, w + ": dot sums (2)", Op::fadd, 0, 0, 1);
  op(d, w + ": len2 > 0", Op::fcmp);
  op(d, w + ": hls::sqrt(len2)", Op::fsqrt);
  op(d, w + ": 1 / sqrt", Op::fdiv);
  op(d, w + ": 3 h.pixel + c (a constant)", Op::mul, 32, 0);
  op(d, w + ": 3 h.pixel + c", Op::add, 32, 0, 3);
  op(d, w + ": hit ? v : 0, hit ? n : invalid", Op::mux, 32, 0, 6);
  loop_nest(d, w + " write_pixels", 1);
}

DesignSpec raycast_top(const ResourceOptions& o) {
  DesignSpec d{"raycast", {}, {}, {}};
  raycast_rays(d);
  raycast_march(d, o);
  raycast_write(d);
  fifo(d, "raycast_top rays (RayJob, 449 bits, STREAM depth=16)", 16, 449);
  fifo(d, "raycast_top hits (RayHit, 237 bits, STREAM depth=16)", 16, 237);
  m_axi(d, "raycast_top gmem0 (volume, num_read_outstanding=16, max_read_burst_length=16)", 32, true, false);
  m_axi(d, "raycast_top gmem1 (empty_bricks)", 32, true, false);
  m_axi(d, "raycast_top gmem2 (vertex)", 32, false, true);
  m_axi(d, "raycast_top gmem3 (normal)", 32, false, true);
  axilite(d, "raycast_top (RaycastArgs: 27 words; steps, fetches; 4 pointers; ctrl)", 34);
  return d;
}

}  // namespace

DesignSpec kernel_top_spec(const std::string& kernel, const ResourceOptions& o) {
  if (kernel == "mm2m_sample") return mm2m_top(o);
  if (kernel == "bilateral_filter") {
    if (o.bilateral_radius != 1 && o.bilateral_radius != 2)
      throw std::invalid_argument("bilateral_radius " + std::to_string(o.bilateral_radius) +
                                  ": the hw designs are 3x3 (1) and 5x5 (2)");
    return bilateral_top(o);
  }
  if (kernel == "half_sample") return half_sample_top(o);
  if (kernel == "depth2vertex") return depth2vertex_top(o);
  if (kernel == "vertex2normal") return vertex2normal_top(o);
  if (kernel == "track") return track_top(o);
  if (kernel == "reduce") return reduce_top(o);
  if (kernel == "integrate") return integrate_top(o);
  if (kernel == "raycast") return raycast_top(o);
  std::string known;
  for (const std::string& k : resource_kernel_names()) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown kernel '" + kernel + "' for the resource estimate (known: " + known + ")");
}

}  // namespace detail
}  // namespace fpga
}  // namespace hf
