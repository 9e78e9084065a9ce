#pragma once
// Hardware cost model of the hw schedule's designs: cycles from loop trip counts, initiation
// interval (II) and processing elements (PE) at the thesis's 10 ns clock, and bytes per stream
// word, beside the thesis's HLS estimates (SPEC.md table 4.1, timing column). Data-dependent
// designs (integrate's frustum box, raycast's march, track's scratchpad misses) take the figures
// the C-simulation counted (hf::hw::HwCounters) through HwCostInputs.
#include <cstdint>
#include <string>
#include <vector>

namespace hf::eval {

/// The target clock: hls/settings.tcl's hf_clock_ns (a unit test keeps the two equal).
constexpr double kHwClockNs = 10.0;

struct HwCostInputs {
  int input_width = 640, input_height = 480;  ///< sensor frame (mm2m_sample's input)
  int ratio = 2;                              ///< compute size = input / ratio
  int levels = 3;                             ///< pyramid levels
  int icp_iterations[3] = {10, 5, 4};         ///< per level (level 0 finest): track+reduce passes
  int volume_resolution = 256;
  /// Per-frame figures counted by the C-simulation (0: the model uses its own typical value and
  /// says so in the formula text).
  double integrate_voxels_per_frame = 0;
  double raycast_steps_per_frame = 0;
  double raycast_brick_fetches_per_frame = 0;
};

struct HwCostEstimate {
  std::string kernel;            ///< the thesis's name
  double cycles = 0;             ///< per frame, all levels / iterations the pipeline runs
  double ms = 0;                 ///< cycles * kHwClockNs
  int in_word_bytes = 0;         ///< bytes per input stream word
  int out_word_bytes = 0;        ///< bytes per output stream word
  double thesis_ms = -1;         ///< the thesis's HLS estimate for the same sizes (-1: none)
  std::string formula;           ///< how `cycles` was computed, in words and numbers
};

/// An estimate from its parts: ms follows from cycles at kHwClockNs.
HwCostEstimate make_hw_cost_estimate(const char* kernel, double cycles, int in_word_bytes, int out_word_bytes,
                                     double thesis_ms, const std::string& formula);

// One function per kernel; each is defined in the file of its kernel family
// (hw_cost_images.cpp: mm2m_sample .. vertex2normal; hw_cost_tracking.cpp: track, reduce,
// integrate; hw_cost_raycast.cpp: raycast). hw_cost_model() is in hw_cost_model.cpp.
HwCostEstimate hw_cost_mm2m_sample(const HwCostInputs& in);
HwCostEstimate hw_cost_bilateral_filter(const HwCostInputs& in);
HwCostEstimate hw_cost_half_sample(const HwCostInputs& in);
HwCostEstimate hw_cost_depth2vertex(const HwCostInputs& in);
HwCostEstimate hw_cost_vertex2normal(const HwCostInputs& in);
HwCostEstimate hw_cost_track(const HwCostInputs& in);
HwCostEstimate hw_cost_reduce(const HwCostInputs& in);
HwCostEstimate hw_cost_integrate(const HwCostInputs& in);
HwCostEstimate hw_cost_raycast(const HwCostInputs& in);

/// Whether the configuration fits the synthesis target's maxima (src/hw/hw_limits.hpp as Vitis
/// compiles it: 320x240 compute size, a 640x480 sensor, 256^3 volumes by default).
bool fits_synthesis_target(const HwCostInputs& in);

/// All nine, in pipeline order. Beyond the synthesis target's maxima every formula says so: the
/// cycles hold for designs rebuilt with larger maxima, on a part with the BRAM for them.
std::vector<HwCostEstimate> hw_cost_model(const HwCostInputs& in);

}  // namespace hf::eval
