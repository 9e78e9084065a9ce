// Cost model of the image kernels' hw designs (hw_cost_model.hpp): mm2m_sample .. vertex2normal.
// Every design is one pipelined loop at II=1, so cycles are its trip count; the trip counts are
// the loop bounds of the <kernel>_hw.hpp files. Pipeline fill (tens of cycles) is left out, as the
// thesis's estimates leave it out. The thesis's figures (SPEC table) are for 640x480 input at
// ratio 2 and three levels; for other sizes they are scaled by the pixels processed, which is the
// thesis's own formula for these streaming designs (pixels x II x 10 ns / PEs).
#include <sstream>

#include "eval/hw_cost_model.hpp"

namespace hf::eval {

namespace {

int ceil_div(int a, int b) { return (a + b - 1) / b; }

int compute_width(const HwCostInputs& in) { return in.input_width / in.ratio; }
int compute_height(const HwCostInputs& in) { return in.input_height / in.ratio; }

// The thesis configuration's pixel counts, the denominators of the scaling.
constexpr double kThesisInputPixels = 640.0 * 480.0;
constexpr double kThesisComputePixels = 320.0 * 240.0;
constexpr double kThesisHalfSampleInputs = 320.0 * 240.0 + 160.0 * 120.0;
constexpr double kThesisPyramidPixels = 320.0 * 240.0 + 160.0 * 120.0 + 80.0 * 60.0;

}  // namespace

HwCostEstimate hw_cost_mm2m_sample(const HwCostInputs& in) {
  // One 128-bit word (8 x u16) per cycle, every input row read (the stream carries them all);
  // ratio 1 makes two 4-float output words per input word, so two cycles per word.
  const int words = ceil_div(in.input_width, 8);
  const int per_word = in.ratio == 1 ? 2 : 1;
  const double cycles = double(in.input_height) * words * per_word;
  std::ostringstream f;
  f << in.input_height << " rows x " << words << " words of 8 px x " << per_word
    << " cycle(s) per word (II=1, 8 PEs, 4 dividers)";
  return make_hw_cost_estimate("mm2m_sample", cycles, 16, 16, 0.38 * in.input_width * in.input_height / kThesisInputPixels,
                f.str());
}

HwCostEstimate hw_cost_bilateral_filter(const HwCostInputs& in) {
  // 5x5 window (radius 2): the loop runs radius extra rows and columns to flush the border
  // (clamped), one pixel per cycle.
  const int r = 2, w = compute_width(in), h = compute_height(in);
  const double cycles = double(h + r) * (w + r);
  std::ostringstream f;
  f << "(" << h << " + " << r << ") x (" << w << " + " << r << ") px at II=1 (5x5 window, radius-2 flush)";
  return make_hw_cost_estimate("bilateral_filter", cycles, 4, 4, 0.77 * w * h / kThesisComputePixels, f.str());
}

HwCostEstimate hw_cost_half_sample(const HwCostInputs& in) {
  // levels - 1 calls (level 0 -> 1 -> 2 for three levels), each reading one 4-pixel word per
  // cycle (4 PEs) over every input row; odd rows emit one 2-float word per cycle.
  double cycles = 0, inputs = 0;
  std::ostringstream f;
  int w = compute_width(in), h = compute_height(in);
  for (int l = 1; l < in.levels; ++l) {
    cycles += double(h) * ceil_div(w, 4);
    inputs += double(w) * h;
    f << (l > 1 ? " + " : "") << h << " x " << ceil_div(w, 4);
    w /= 2;
    h /= 2;
  }
  f << " words of 4 px at II=1 (" << in.levels - 1 << " calls)";
  return make_hw_cost_estimate("half_sample", cycles, 16, 8, 0.25 * inputs / kThesisHalfSampleInputs, f.str());
}

HwCostEstimate hw_cost_depth2vertex(const HwCostInputs& in) {
  double cycles = 0;
  std::ostringstream f;
  int w = compute_width(in), h = compute_height(in);
  for (int l = 0; l < in.levels; ++l) {
    cycles += double(w) * h;
    f << (l ? " + " : "") << w << " x " << h;
    w /= 2;
    h /= 2;
  }
  f << " px at II=1 (" << in.levels << " levels; float in, 3 x float padded to 128 bit out)";
  return make_hw_cost_estimate("depth2vertex", cycles, 4, 16, 1.0 * cycles / kThesisPyramidPixels, f.str());
}

HwCostEstimate hw_cost_vertex2normal(const HwCostInputs& in) {
  // 3x3 cross stencil: one extra row and column per level to flush the clamped border.
  double cycles = 0, pixels = 0;
  std::ostringstream f;
  int w = compute_width(in), h = compute_height(in);
  for (int l = 0; l < in.levels; ++l) {
    cycles += double(h + 1) * (w + 1);
    pixels += double(w) * h;
    f << (l ? " + " : "") << "(" << h << " + 1) x (" << w << " + 1)";
    w /= 2;
    h /= 2;
  }
  f << " px at II=1 (" << in.levels << " levels, radius-1 flush)";
  return make_hw_cost_estimate("vertex2normal", cycles, 16, 16, 1.0 * pixels / kThesisPyramidPixels, f.str());
}

}  // namespace hf::eval
