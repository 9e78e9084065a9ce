// The hw designs' loops for the timed model (design_timing.hpp). The trip counts follow the loop
// bounds of the designs; lane counts come from the designs' own constants.
#include "fpga/model/design_timing.hpp"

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

sim::KernelSpec broadcast(const char* name, int64_t elems) { return map(name, elems, elems, elems, kStreamIpDepth); }

sim::KernelSpec width_converter(const char* name, int64_t in_elems, int64_t out_elems) {
  return map(name, in_elems > out_elems ? in_elems : out_elems, in_elems, out_elems, kStreamIpDepth);
}

}  // namespace timing
}  // namespace fpga
}  // namespace hf
