// The hw designs' loops for the timed model (design_timing.hpp). The trip counts follow the loop
// bounds of the designs; lane counts come from the designs' own constants.
#include "fpga/model/design_timing.hpp"

#include <cmath>

#include "eval/hw_cost_model.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"

namespace hf {
namespace fpga {
namespace timing {

namespace {

int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

// Pipeline depths (cycles from an input to its output): estimates for float dividers (mm2m,
// bilateral's quotient), float sqrt + divide (vertex2normal's normalisation) and fixed-point
// multiply chains at 100 MHz.
constexpr int kMm2mDepth = 30, kBilateralDepth = 40, kHalfSampleDepth = 10, kDepth2VertexDepth = 20,
              kVertex2NormalDepth = 60, kStreamIpDepth = 2;

/// An R-border clamped stencil over w x h (clamped_stencil.hpp): input read while x < w and
/// y < h, output (x, y) leaving at iteration (x + R, y + R).
sim::KernelSpec clamped_stencil(const char* name, int w, int h, int r, int depth) {
  sim::KernelSpec k;
  k.name = name;
  k.iterations = int64_t(h + r) * (w + r);
  k.in_elems = int64_t(w) * h;
  k.in_end_iter = int64_t(h - 1) * (w + r) + w;
  k.out_elems = int64_t(w) * h;
  k.out_start_iter = int64_t(r) * (w + r) + r;
  k.latency_cycles = depth;
  return k;
}

sim::KernelSpec map(const char* name, int64_t iterations, int64_t in, int64_t out, int depth) {
  sim::KernelSpec k;
  k.name = name;
  k.iterations = iterations;
  k.in_elems = in;
  k.in_end_iter = iterations;
  k.out_elems = out;
  k.out_start_iter = 0;
  k.latency_cycles = depth;
  return k;
}

}  // namespace

sim::KernelSpec mm2m_sample(int in_w, int in_h, int ratio) {
  const int64_t words = int64_t(in_h) * ceil_div(in_w, hw::kMm2mInLanes);
  const int out_w = in_w / ratio, out_h = in_h / ratio;
  const int64_t out_words = int64_t(out_h) * ceil_div(out_w, hw::kMm2mOutLanes);
  return map("mm2m_sample", ratio == 1 ? 2 * words : words, words, out_words, kMm2mDepth);
}

sim::KernelSpec bilateral_filter(int w, int h, int radius) {
  return clamped_stencil("bilateral_filter", w, h, radius, kBilateralDepth);
}

sim::KernelSpec half_sample(int in_w, int in_h) {
  const int64_t words_per_row = ceil_div(in_w, hw::kHalfSampleInLanes);
  sim::KernelSpec k = map("half_sample", int64_t(in_h) * words_per_row, int64_t(in_h) * words_per_row,
                          int64_t(in_h / 2) * ceil_div(in_w / 2, hw::kHalfSampleOutLanes), kHalfSampleDepth);
  k.out_start_iter = words_per_row;  // the first output leaves on row 1
  return k;
}

sim::KernelSpec depth2vertex(int w, int h) {
  return map("depth2vertex", int64_t(w) * h, int64_t(w) * h, int64_t(w) * h, kDepth2VertexDepth);
}

sim::KernelSpec vertex2normal(int w, int h) { return clamped_stencil("vertex2normal", w, h, 1, kVertex2NormalDepth); }

sim::KernelSpec hls_stage_input(int in_w, int in_h, int ratio, bool level0) {
  if (level0) {
    const int64_t words = int64_t(in_h) * ceil_div(in_w, 4);
    return map("mm2m_sample", words, words, int64_t(in_w / ratio) * (in_h / ratio), kMm2mDepth);
  }
  const int64_t words = ceil_div(int64_t(in_w) * in_h, 2);
  return map("pass-through", words, words, int64_t(in_w) * in_h, kStreamIpDepth);
}

sim::KernelSpec hls_stage_window(int in_w, int in_h, int radius, bool level0) {
  if (level0) return clamped_stencil("bilateral_filter", in_w, in_h, radius, kBilateralDepth);
  sim::KernelSpec k = map("half_sample", int64_t(in_w) * in_h, int64_t(in_w) * in_h,
                          int64_t(in_w / 2) * (in_h / 2), kHalfSampleDepth);
  k.out_start_iter = in_w + 1;  // the first 2x2 block is complete at pixel (1, 1)
  return k;
}

namespace {

/// The cost model's inputs for one call at level `level` (the other levels run no iteration).
eval::HwCostInputs one_call(int w, int h, int level) {
  eval::HwCostInputs in;
  in.input_width = w;
  in.input_height = h;
  in.ratio = 1;
  in.levels = 3;
  for (int& it : in.icp_iterations) it = 0;
  in.icp_iterations[level] = 1;
  return in;
}

int64_t cycles_of(const eval::HwCostEstimate& e) { return static_cast<int64_t>(std::llround(e.cycles)); }

}  // namespace

sim::KernelSpec track(int w, int h, int level) {
  const int64_t px = int64_t(w >> level) * (h >> level);
  sim::KernelSpec k = map("track", cycles_of(eval::hw_cost_track(one_call(w, h, level))), px + int64_t(w) * h, px,
                          60);
  return k;
}

sim::KernelSpec reduce(int w, int h, int level) {
  const int64_t px = int64_t(w >> level) * (h >> level);
  sim::KernelSpec k = map("reduce", cycles_of(eval::hw_cost_reduce(one_call(w, h, level))), px, 32, 10);
  k.in_end_iter = px;
  k.out_start_iter = k.iterations - 32;  // the sums leave once the last pixel is in
  return k;
}

sim::KernelSpec integrate(int w, int h, int volume_res, double voxels) {
  eval::HwCostInputs in = one_call(w, h, 0);
  in.volume_resolution = volume_res;
  in.integrate_voxels_per_frame = voxels > 0 ? voxels : 1;
  const int64_t v = static_cast<int64_t>(std::llround(voxels));
  sim::KernelSpec k = map("integrate", cycles_of(eval::hw_cost_integrate(in)), int64_t(w) * h + v, v, 80);
  k.out_start_iter = int64_t(w) * h;  // the voxel loop starts once the depth block is on chip
  return k;
}

int64_t raycast_bitmap_words(int volume_res) {
  const int64_t nb = (volume_res + 7) / 8;
  return (nb * nb * nb + 31) / 32;
}

sim::KernelSpec raycast(int w, int h, int volume_res, double steps, double fetches) {
  eval::HwCostInputs in = one_call(w, h, 0);
  in.volume_resolution = volume_res;
  in.raycast_steps_per_frame = steps > 0 ? steps : 1;
  in.raycast_brick_fetches_per_frame = fetches > 0 ? fetches : 1;
  const int64_t voxels = static_cast<int64_t>(std::llround(fetches)) * kBrickVoxels;
  sim::KernelSpec k = map("raycast", cycles_of(eval::hw_cost_raycast(in)), raycast_bitmap_words(volume_res) + voxels,
                          int64_t(w) * h, 100);
  k.out_start_iter = raycast_bitmap_words(volume_res);  // rays start once the bitmap is on chip
  return k;
}

sim::KernelSpec broadcast(const char* name, int64_t elems) { return map(name, elems, elems, elems, kStreamIpDepth); }

sim::KernelSpec width_converter(const char* name, int64_t in_elems, int64_t out_elems) {
  return map(name, in_elems > out_elems ? in_elems : out_elems, in_elems, out_elems, kStreamIpDepth);
}

}  // namespace timing
}  // namespace fpga
}  // namespace hf
