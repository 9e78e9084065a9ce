#pragma once
#include <cstdint>

namespace hf {

/// depth_m = raw / units_per_metre (SPEC mm2m_sample; SLAMBench mm2metersKernel divides by 1000).
/// The caller picks the top-left pixel of each ratio x ratio block.
template <class T>
inline T mm2m_pixel(uint16_t raw, T units_per_metre) {
  return static_cast<T>(raw) / units_per_metre;
}

}  // namespace hf
