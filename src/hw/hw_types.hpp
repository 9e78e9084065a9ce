#pragma once
// One named fixed-point type per quantity the hw schedule computes with. Each says its range,
// its resolution and the error it was measured to cause (`hlsfusion kernels --accuracy`,
// docs/RESULTS.md). Starting points are the thesis's widths (SPEC.md "The HLS designs"):
// depth ap_ufixed<16,6>, geometry ap_fixed<32,16>.
//
// Sections belong to kernel families; widen a type only with the measurement that justifies it.
#include <ap_fixed.h>
#include <ap_int.h>

namespace hf {
namespace hw {

// ---- preprocessing: mm2m_sample, bilateral_filter, half_sample -------------------------------
// mm2m_sample stays float (thesis 4.1.1: a conversion would cost more than its one division).

/// bilateral_filter's depth as the line buffer holds it (the thesis's ap_ufixed<16,6>): metres,
/// range [0, 64), resolution 2^-10 = 0.98 mm, rounded from the float input (half the mean error
/// of truncation), saturating. Measured: see bf_calc_t; truncating instead: 0.021 %.
typedef ap_ufixed<16, 6, AP_RND, AP_SAT> depth_t;
/// bilateral_filter's arithmetic (bilateral_pixel's T): differences, spatial and range weights,
/// the two sums and the quotient. Range +-2048 (sum_wd <= 25 x 64 m), resolution 2^-20 (weights
/// to 1e-6, the output to 1e-6 m, far below depth_t's step). Measured
/// (tests/hw/bilateral_filter_hw_test, lr2 frames 0/300/600, noise-free / noisy), mean rel
/// error vs ref: 5x5 pwl 0.0082 / 0.0067 %, 5x5 exact exp 0.0034 / 0.0043 %, 3x3 pwl
/// 0.0065 / 0.0060 %, 3x3 exact 0.0042 / 0.0048 % (thesis target 0.03 %); max abs 6.2e-2 m
/// (pwl, across depth edges), 8.5e-4 m (exact); no validity mismatches.
typedef ap_fixed<32, 12> bf_calc_t;
/// The range weight's argument u = d^2 / (2 e_delta^2): range [0, 32), saturating (both exp(-u)
/// and the piecewise-linear fit are 0 to bf_calc_t's resolution long before), resolution 2^-19.
typedef ap_ufixed<24, 5, AP_TRN, AP_SAT> bf_u_t;
/// 1 / (2 e_delta^2) (50 m^-2 for e_delta 0.1 m): range [0, 16384) (e_delta >= 6 mm),
/// resolution 2^-10.
typedef ap_ufixed<24, 14, AP_RND, AP_SAT> bf_inv_t;
/// half_sample's depth and sum (half_sample_sum's T, signed for the differences): range +-128
/// (a sum of four depths below 32 m), resolution 2^-16 = 15 um, rounded from the float input,
/// saturating. The thesis's 10 fractional bits would cost ~0.01 % alone (rounding at 2.5 m mean
/// depth), the whole target: measured 0.013 % with ap_fixed<17,7> (signed 16,6), rounded.
/// Measured with this type (tests/hw/half_sample_hw_test, both levels): 0.0002 % mean rel,
/// max abs 1.9e-5 m, no validity mismatches (thesis target 0.01 %).
typedef ap_fixed<24, 8, AP_RND, AP_SAT> hs_depth_t;
/// 1/3 for half_sample's division of a three-pixel sum: 2^-24 resolution (6e-8 relative).
typedef ap_ufixed<24, 0, AP_RND, AP_SAT> hs_third_t;

// ---- geometry: depth2vertex, vertex2normal -------------------------------------------------
// vertex2normal stays float (thesis 4.1.5: a fixed-point sqrt costs more than float's).

/// depth2vertex's depth, pixel coordinates, principal point and vertex (the thesis's
/// ap_fixed<32,16>): metres or pixels, range +-32768, resolution 2^-16 = 15 um, input rounded.
typedef ap_fixed<32, 16, AP_RND, AP_SAT> coord_t;
/// 1 / fx and 1 / fy (K^-1's diagonal): range [0, 1) (fx > 1 px), resolution 2^-32. With 16
/// fractional bits (coord_t) 1/fx = 0.0042 would be off by up to 0.2 % relative.
typedef ap_ufixed<32, 0, AP_RND, AP_SAT> kinv_t;
/// The ray K^-1 (x, y, 1)'s x and y, (x - cx) / fx: range +-8 (a 165-degree field of view),
/// resolution 2^-28. Measured (tests/hw/depth2vertex_hw_test, three levels): 0.00024 % mean
/// rel, max abs 1.8e-5 m, no validity mismatches (thesis target 0.09 %); with everything in
/// coord_t, as the thesis, 0.042 %.
typedef ap_fixed<32, 4, AP_RND, AP_SAT> ray_t;

// ---- tracking: track, reduce ------------------------------------------------------------------

/// track's geometry: world/camera positions (m), normals, pose and model-view rotation entries,
/// e and J. Range +-32 (|p| of any point the 8 m volume's sensor sees, |p x n| <= |p|),
/// resolution 2^-34 = 5.8e-11: the pose's rotation entries multiply metres, so their rounding
/// times |v| ~ 5 m must stay far below ref's own float rounding (2.4e-7 m at 5 m); with 26
/// fractional bits it was 1e-7 m and J's mean relative error 100x larger. Saturating so that a
/// wildly wrong association's |diff|^2 (up to 3 * 64^2) stays "too far".
/// Measured (tests/hw/track_hw_test.cpp, lr2 frames, 54 calls): mean rel error of e and J vs
/// ref 0.024 % (target 0.1 %), at most 1 result-code mismatch per call.
typedef ap_fixed<40, 6, AP_RND, AP_SAT> track_t;
/// track's projection into the model image: the 3x4 model-view K [R^T | -R^T t] (entries up to
/// ~fx * 16 m) and (u z, v z, z). Range +-32768, resolution 2^-22 = 2.4e-7: u = (u z) / z is
/// good to ~1e-6 px, far inside ref's own float error (~1e-4 px), which is what the rare
/// neighbouring-pixel picks measure. 38 bits keep the divider's dividend within 64 bits.
typedef ap_fixed<38, 16, AP_RND, AP_SAT> track_proj_t;

/// One pixel of track's output, the stream word between track and reduce (hf::TrackData's
/// layout: int result, float error, float J[6]; 32 bytes = one 256-bit AXI word).
struct TrackWord {
  int result;
  float error;
  float J[6];
};

/// reduce's inputs e and J[0..5] once converted from TrackData's floats: |e| <= 0.1 for inliers,
/// |J0..2| <= 1, |J3..5| = |p x n| <= 32 (saturated beyond); resolution 2^-34 = 5.8e-11 (with
/// 2^-26 a sum that cancels, e.g. sum e n_x, was off by 0.3 % in hls/reduce/reduce_tb.cpp).
typedef ap_fixed<40, 6, AP_RND, AP_SAT> reduce_in_t;
/// reduce's 32 accumulators (sums and counts). Derivation for a 640x480 frame (N = 307200):
/// every product of two reduce_in_t is at most 32 * 32 = 1024 in magnitude, so every sum stays
/// below 1024 N = 3.1e8 < 2^29 (the widest, sum of (p x n)^2; e^2 sums stay below 0.01 N = 3072,
/// counts below N): 30 integer bits with the sign can never overflow, whatever the input.
/// The products are exact (80 bits, 68 fractional) and so is the accumulation (68 fractional
/// bits): the only error is the inputs' rounding. Measured (tests/hw/reduce_hw_test.cpp):
/// mean rel error of the 32 sums vs ref's double at most 4.1e-6 % per call (target 0.47 %).
typedef ap_fixed<98, 30, AP_TRN, AP_WRAP> reduce_acc_t;

// ---- integrate ------------------------------------------------------------------------------------

/// Depth held in the on-chip copy of the frame: metres, range [0, 32), resolution 2^-19 =
/// 1.9e-6 m (mm2m's 1 mm and TUM's 0.2 mm steps are far coarser), saturating.
typedef ap_ufixed<24, 5, AP_RND, AP_SAT> integrate_depth_t;
/// The camera-frame step of one voxel along x, y, z (world_to_cam R * voxel size): |.| < 2 m,
/// resolution 2^-30, so 512 steps drift at most 2.4e-7 m.
typedef ap_fixed<32, 2, AP_RND, AP_WRAP> integrate_step_t;
/// Camera-frame voxel centres (m): range +-32 m, resolution 1.5e-8 m (ref's incrementally
/// stepped float positions are themselves off by up to ~1e-5 m).
typedef ap_fixed<32, 6, AP_RND, AP_SAT> integrate_pos_t;
/// Pixel coordinates u, v and the intrinsics: range +-65536 px (a voxel just in front of the
/// camera plane saturates, and so fails the pixel test as in float), resolution 1.2e-7 px.
typedef ap_fixed<40, 17, AP_RND, AP_SAT> integrate_pix_t;
/// integrate_sdf's scalar: depth, 1/z (<= 1e4 for z >= 1e-4 m), x/z, y/z, the ray factor and
/// the sdf (m). Range +-32768, resolution 1.5e-8.
typedef ap_fixed<42, 16, AP_RND, AP_SAT> integrate_sdf_t;
/// integrate_voxel's scalar: tsdf in [-1, 1], weight up to 100 (101 before the clamp), sdf/mu
/// (saturates at +-512 before min(1, .)). Resolution 2^-22 = 2.4e-7 (packed tsdf's step is
/// 3.1e-5). Measured with the types above (tests/hw/integrate_hw_test.cpp, 3 lr2 frames into
/// 256^3): mean rel tsdf error vs ref 0.0032 % clean, 0.12 % noisy (target 0.32 %), almost all
/// from voxels at pixel boundaries where ref's float position picks the neighbouring pixel.
typedef ap_fixed<32, 10, AP_RND, AP_SAT> integrate_tsdf_t;

/// One voxel as the volume holds it in DRAM (hf::Voxel's layout: int16 tsdf x 32766, int16 weight).
struct VoxelWord {
  short tsdf;
  short weight;
};

// ---- raycast --------------------------------------------------------------------------------------
// raycast_hw.hpp. Ray parameter and sample positions follow ref's float expressions exactly (t is
// held in ray_param_t but rounded as float; p = origin + dir t and s = p / voxel - 0.5 in float),
// everything from the cell on is fixed point. Measured against ref (tests/hw/raycast_hw_test.cpp,
// 4 lr2 frames into 256^3 over 8 m, noisy and noise-free, poses of frames 0 and 24, 320x240):
// vertex mean rel. error <= 2.0e-8 %, max 8.3e-7 m; normal mean rel. error <= 9.4e-6 %, max
// 1.3e-4; 0 validity mismatches in ~290k hits. Fixed-point positions instead (s = s_origin + dv t,
// 56-bit factors) flip the rare sample lying within ~1e-5 voxel of the surface (noise-free scene:
// 1 ray of 150k ends 1.5 m further; vertex mean 3e-6 %); an exact fixed t sum as well (no float
// rounding) drifts ~1e-6 m from ref's t: 3 such rays and 1 mismatch, vertex mean 1e-4 %.

/// Ray parameter t, metres along the ray (= camera depth: the direction has camera z = 1):
/// [-128, 128) m, resolution 2^-32 m. Each step's exact sum t + step is rounded to float
/// precision (nearest even at the 24th significant bit): ref's float t, bit for bit.
typedef ap_fixed<40, 8> ray_param_t;
/// Sample position in cell coordinates s = p / voxel - 0.5 (voxels), from ref's float s:
/// [-2048, 2048) voxels (volumes up to 512^3 plus margin), resolution 2^-28 voxel (exact for
/// |s| >= 2^-5).
typedef ap_fixed<40, 12> ray_pos_t;
/// s + 2048: non-negative, so that its integer part is floor(s) by truncation.
typedef ap_ufixed<40, 12> ray_upos_t;
/// Interpolated tsdf in packed units (tsdf x 32766, exact for the int16 corners), trilinear
/// weights and central differences: [-131072, 131072), resolution 2^-18 packed (1.2e-10 in tsdf;
/// ref's float rounding is ~6e-8).
typedef ap_fixed<36, 18> ray_sdf_t;

}  // namespace hw
}  // namespace hf
