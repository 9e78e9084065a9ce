#pragma once
// Host-side helpers of the hw drivers (<kernel>_hw.cpp): not synthesizable, never included by
// src/hw or a <kernel>_hw.hpp.
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <hls_stream.h>

#include "hlsfusion/types.hpp"

namespace hf {
namespace hw {

/// A rigid transform as the 3x4 row-major float array the tops take (the last row 0 0 0 1 left out).
inline void to_array(float (&m)[12], const Rigid<float>& r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[4 * i + j] = r.r[i][j];
    m[4 * i + 3] = r.t[i];
  }
}

/// Stream hygiene of one top call: construct before the call, check() after it. With our
/// C-simulation library a stream destroyed with data left in it is recorded
/// (hls::csim::leftover_count()); check() turns any such record made during the call into an
/// error naming the kernel and the stream. A read from an empty stream already throws
/// hls::csim::stream_error inside the call. With Xilinx's headers there is nothing to check.
class StreamHygiene {
 public:
  explicit StreamHygiene(const char* kernel) : kernel_(kernel) {
#ifdef HF_CSIM_OURS
    before_ = hls::csim::leftover_count();
#endif
  }
  void check() const {
#ifdef HF_CSIM_OURS
    if (hls::csim::leftover_count() != before_)
      throw std::logic_error(std::string("hw ") + kernel_ + ": " + hls::csim::last_leftover());
#endif
  }

 private:
  const char* kernel_;
  unsigned long long before_ = 0;
};

/// Runs `units` independent calls unit(0) .. unit(units - 1) of a top on the OpenMP threads, as
/// that many compute units would run on the chip (each owns a disjoint part of the output, so
/// the result does not depend on the split or the order). An exception thrown inside a unit (a
/// stream read while empty) is rethrown here, on the calling thread, after all units ran.
template <class Unit>
void run_compute_units(int units, const Unit& unit) {
  std::vector<std::exception_ptr> errors(units > 0 ? units : 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int u = 0; u < units; ++u) {
    try {
      unit(u);
    } catch (...) {
      errors[u] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Throws InputError when a runtime size exceeds the top's compile-time maximum.
inline void check_max(const char* kernel, const char* what, int value, int max) {
  if (value > max || value < 0)
    throw InputError(std::string("hw ") + kernel + ": " + what + " " + std::to_string(value) +
                                " exceeds the design's maximum " + std::to_string(max));
}

}  // namespace hw
}  // namespace hf
