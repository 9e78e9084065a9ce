#pragma once
// The fast schedule's reduction of one image row (used by fast::reduce and fast::track_reduce).
// A row's inliers are first packed as doubles (e, J0..J5), two pixels side by side, then summed two
// pixels at a time in SIMD lanes through reduce_products: no branch per pixel in the 28 products
// and no work for failed pixels, which are only counted. Sums stay in double, as ref's do.
#include <cstring>
#include <vector>

#include "kernels/reduce/reduce_math.hpp"

namespace hf {
namespace fast_detail {

/// Two doubles, one per pixel (GCC/Clang vector extension: SSE2 on x86-64, NEON on AArch64).
typedef double Lane2 __attribute__((vector_size(16)));

inline Lane2 load_lane2(const double* p) {
  Lane2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// One row being reduced: inliers packed in pairs, each pair 7 Lane2 values (e, J0..J5) in a
/// buffer the thread owns, so the stores run sequentially and a pair loads without shuffles;
/// failures are only counted. A plain local object, so its counters stay in registers.
struct RowSums {
  double* pairs;
  size_t n = 0;
  double counts[32] = {};  ///< reduce_count_failure's layout; only [29..31] are used

  void add_inlier(float error, const float (&J)[6]) {
    double* c = pairs + 14 * (n >> 1) + (n & 1);
    c[0] = error;
#pragma GCC unroll 6  // keeps J in registers (a loop would store it and reload each element)
    for (int i = 0; i < 6; ++i) c[2 * (1 + i)] = J[i];
    ++n;
  }
  void add_failure(int result) { reduce_count_failure(counts, result); }
  /// The row's 32 sums: the products summed in two lanes (even and odd inliers), lane 0 + lane 1.
  void finish(double* out) {
    if (n & 1) {  // a zero pixel completes the last pair and adds nothing
      for (int k = 0; k < 7; ++k) pairs[14 * (n >> 1) + 2 * k + 1] = 0.0;
    }
    Lane2 s[32] = {};
    for (size_t i = 0; i < n; i += 2) {
      const double* c = pairs + 7 * i;
      const Lane2 e = load_lane2(c);
      Lane2 j[6];
#pragma GCC unroll 6
      for (int k = 0; k < 6; ++k) j[k] = load_lane2(c + 2 * (1 + k));
      reduce_products(s, e, j);
    }
    for (int k = 0; k < 28; ++k) out[k] = s[k][0] + s[k][1];
    out[28] = static_cast<double>(n);
    for (int k = 29; k < 32; ++k) out[k] = counts[k];
  }
};

/// Starts a row of up to `width` pixels in the calling thread's buffer (OpenMP workers each have
/// their own, allocated on their first row of a new width and reused for every later row and call).
inline RowSums begin_row(int width) {
  static thread_local std::vector<double> buf;
  const size_t size = 14 * (static_cast<size_t>(width) / 2 + 1);  // room to pad an odd count to a pair
  if (buf.size() < size) buf.assign(size, 0.0);
  return RowSums{buf.data()};
}

/// 32 partial sums per row, owned by the calling thread and grown only when a taller image comes.
inline double* thread_row_sums(int rows) {
  static thread_local std::vector<double> buf;
  if (buf.size() < 32 * static_cast<size_t>(rows)) buf.resize(32 * static_cast<size_t>(rows));
  return buf.data();
}

}  // namespace fast_detail
}  // namespace hf
