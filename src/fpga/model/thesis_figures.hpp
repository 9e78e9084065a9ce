#pragma once
// The dissertation's measured chapter-5 figures (Van Hoorick 2019; ../shared/SPEC.md), for the
// thesis's setup only: a Zedboard (zynq7020) at 100 MHz, 640x480 sensor frames at ratio 2, three
// levels. What `hlsfusion fpga` prints beside the model and what tests/fpga holds it to.
#include <string>

#include "fpga/arch/architectures.hpp"

namespace hf {
namespace fpga {
namespace thesis {

/// Table 5.2: isolated time per kernel (all its levels), "HLS report" and "actual" (measured).
struct KernelFigure {
  const char* kernel;
  double hls_report_ms;
  double actual_ms;
};
constexpr KernelFigure kTable52[] = {
    {"mm2m_sample", 0.38, 0.77},  {"bilateral_filter", 0.77, 0.78}, {"half_sample", 0.24, 0.50},
    {"depth2vertex", 1.01, 2.05}, {"vertex2normal", 1.01, 2.06},
};
/// bilateral_filter alone on the coexistence bitstream (section 5.3.1): the thesis could not
/// explain it; the model does not try to.
constexpr double kBilateralCoexistingMs = 0.97;

/// Figure 5.6a: one frame through the coexisting accelerators.
constexpr double kSingleFrameTheoryMs = 5.09;
constexpr double kSingleFrameMeasuredMs = 5.31;

/// Table 5.4: initiation interval, iteration latency, frame rate and resources (% of xc7z020).
struct ArchFigure {
  Arch arch;
  double ii_ms, latency_ms, fps;
  int bram_pct, dsp_pct, ff_pct, lut_pct;
};
constexpr ArchFigure kTable54[] = {
    {Arch::coexistence, 2.53, 6.02, 395, 24, 46, 48, 88},
    {Arch::block, 2.10, 2.10, 476, 25, 46, 40, 69},
    {Arch::hls, 4.13, 4.13, 242, 16, 51, 25, 48},
};

/// Table 4.2: resource utilisation Vivado HLS estimated for each kernel's top function, % of the
/// xc7z020 (chapter 4's designs: bilateral_filter 5x5; no raycast).
struct KernelResourceFigure {
  const char* kernel;
  int bram_pct, dsp_pct, ff_pct, lut_pct;
};
constexpr KernelResourceFigure kTable42[] = {
    {"mm2m_sample", 0, 0, 5, 13},   {"bilateral_filter", 0, 21, 10, 19}, {"half_sample", 1, 2, 4, 17},
    {"depth2vertex", 0, 4, 3, 11},  {"vertex2normal", 6, 16, 18, 35},   {"track", 89, 57, 43, 42},
    {"reduce", 1, 38, 4, 11},       {"integrate", 100, 74, 48, 93},
};
inline const KernelResourceFigure* table42(const std::string& kernel) {
  for (const KernelResourceFigure& f : kTable42)
    if (kernel == f.kernel) return &f;
  return nullptr;
}

/// The thesis's figure for architecture a, or nullptr (the hybrid was left as an open question).
inline const ArchFigure* table54(Arch a) {
  for (const ArchFigure& f : kTable54)
    if (f.arch == a) return &f;
  return nullptr;
}
inline const KernelFigure* table52(const std::string& kernel) {
  for (const KernelFigure& f : kTable52)
    if (kernel == f.kernel) return &f;
  return nullptr;
}

}  // namespace thesis
}  // namespace fpga
}  // namespace hf
