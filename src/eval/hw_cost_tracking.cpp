// Cost model of track, reduce and integrate's hw designs (hw_cost_model.hpp); trip counts are
// the loop bounds of track_hw.hpp, reduce_hw.hpp and integrate_hw.hpp.
//
// What the thesis's figures cover (table 4.1 is "the timing of a single run times the average
// number of re-executions per frame"): reduce's 3.31 ms at II=1 and 10 ns is 331k pixel passes
// per frame, and track's intermediate designs agree (265 ms at II=10 / 80 ns and 132 ms at
// II=10 / 40 ns are 331k passes too; reduce's float design, 13.2 ms at II=4, as well). That is
// 0.375 of the full 10/5/4-iteration schedule at 320x240 (883,200 passes), i.e. tracking every
// second frame with about three quarters of the iterations run. thesis_ms below is the thesis's
// per-pass time times this model's passes, so that both columns cover the same work. integrate's
// 168 ms is the whole 256^3 volume at II=1 (16.8M cycles) and its "typical" 16.2 ms the 9.7 % of
// it inside the frustum box at the start of the sequence.
#include <sstream>

#include "eval/hw_cost_model.hpp"

namespace hf::eval {

namespace {

constexpr double kThesisPassesPerFrame = 331000.0;  // see the file comment
constexpr double kThesisTrackMs = 23.0, kThesisReduceMs = 3.31;
constexpr double kThesisIntegrateTypicalFraction = 0.097;
// Estimated pipeline depths (fill per pipelined row / call; not synthesis results): track's
// chain is a 48-bit divider (~50 stages) plus the transforms and the residual.
constexpr double kTrackRowLatency = 60, kReduceLatency = 10, kIntegrateLatency = 80;

/// Pixel passes of track + reduce per frame: sum over levels of iterations x level pixels.
double passes(const HwCostInputs& in, std::ostringstream* f) {
  const int w = in.input_width / in.ratio, h = in.input_height / in.ratio;
  double total = 0;
  for (int l = 0; l < in.levels && l < 3; ++l) {
    const double px = double(w >> l) * (h >> l);
    total += in.icp_iterations[l] * px;
    if (f) *f << (l ? " + " : "") << in.icp_iterations[l] << " x " << (w >> l) << "x" << (h >> l);
  }
  return total;
}

}  // namespace

HwCostEstimate hw_cost_track(const HwCostInputs& in) {
  // Per call: the pixel loop at II=1 (1 PE), plus every model row burst into the scratchpad once
  // (between rows, not overlapped: ref_w x ref_h cycles, the model maps being compute-sized at
  // every level), plus the pipeline fill of each row.
  const int w = in.input_width / in.ratio, h = in.input_height / in.ratio;
  double cycles = 0;
  std::ostringstream f;
  f << "sum over levels of iterations x (level px at II=1 + " << w << "x" << h << " model refill + rows x "
    << kTrackRowLatency << " fill):";
  for (int l = 0; l < in.levels && l < 3; ++l) {
    const double px = double(w >> l) * (h >> l);
    const double call = px + double(w) * h + (h >> l) * kTrackRowLatency;
    cycles += in.icp_iterations[l] * call;
    f << (l ? " +" : "") << " " << in.icp_iterations[l] << " x " << call;
  }
  const double p = passes(in, nullptr);
  f << "; thesis: " << kThesisTrackMs << " ms per " << kThesisPassesPerFrame << " passes (~7 cycles per pixel, its "
    << "II) scaled to " << p << " passes";
  return make_hw_cost_estimate("track", cycles, 24, 32, kThesisTrackMs * p / kThesisPassesPerFrame, f.str());
}

HwCostEstimate hw_cost_reduce(const HwCostInputs& in) {
  std::ostringstream f;
  const double p = passes(in, &f);
  const int calls = in.icp_iterations[0] + (in.levels > 1 ? in.icp_iterations[1] : 0) +
                    (in.levels > 2 ? in.icp_iterations[2] : 0);
  const double cycles = p + calls * (32 + kReduceLatency);
  std::ostringstream g;
  g << "(" << f.str() << ") px at II=1 (32 partitioned 98-bit accumulators, written as 128-bit words) + " << calls << " calls x (32 sums out + "
    << kReduceLatency << " fill); thesis: " << kThesisReduceMs << " ms per " << kThesisPassesPerFrame
    << " passes scaled to " << p;
  return make_hw_cost_estimate("reduce", cycles, 32, 16, kThesisReduceMs * p / kThesisPassesPerFrame, g.str());
}

HwCostEstimate hw_cost_integrate(const HwCostInputs& in) {
  const int w = in.input_width / in.ratio, h = in.input_height / in.ratio;
  const double n3 = double(in.volume_resolution) * in.volume_resolution * in.volume_resolution;
  const bool measured = in.integrate_voxels_per_frame > 0;
  const double voxels = measured ? in.integrate_voxels_per_frame : kThesisIntegrateTypicalFraction * n3;
  const double cycles = double(w) * h + voxels + kIntegrateLatency;
  std::ostringstream f;
  f << w << "x" << h << " depth copy + " << voxels << " frustum-box voxels at II=1 ("
    << (measured ? "measured by the C-simulation" : "typical: 9.7 % of the volume, the thesis's figure") << ") + "
    << kIntegrateLatency << " fill; thesis: the same box at II=1 (16.2 ms = 9.7 % of 256^3, 168 ms the whole volume)";
  return make_hw_cost_estimate("integrate", cycles, 4, 4, voxels * kHwClockNs * 1e-6, f.str());
}

}  // namespace hf::eval
