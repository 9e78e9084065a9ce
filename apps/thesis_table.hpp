#pragma once
// The dissertation's table 4.1 (SPEC.md "The HLS designs"): per kernel, the mean relative error
// its HLS design had against the float reference, the HLS latency estimate, and our target.
#include <string>

namespace hf::cli {

struct ThesisKernelFigures {
  const char* kernel;       ///< the thesis's name
  double thesis_error_pct;  ///< table 4.1; < 0: not attempted
  double target_error_pct;  ///< issue 3's target for our design; < 0: none
  const char* note;
};

inline constexpr ThesisKernelFigures kThesisTable[] = {
    {"mm2m_sample", 0.0, 0.0, ""},
    {"bilateral_filter", 0.03, 0.03, ""},
    {"half_sample", 0.01, 0.01, ""},
    {"depth2vertex", 0.09, 0.09, ""},
    {"vertex2normal", 0.02, 0.02, ""},
    {"track", 1.13, 0.1, "the thesis's 1.13 % was a bug it never found"},
    {"reduce", 0.47, 0.47, ""},
    {"integrate", 0.32, 0.32, ""},
    {"raycast", -1, -1, "not attempted by the thesis"},
};

inline const ThesisKernelFigures* thesis_figures(const std::string& kernel) {
  for (const auto& f : kThesisTable)
    if (kernel == f.kernel) return &f;
  return nullptr;
}

}  // namespace hf::cli
