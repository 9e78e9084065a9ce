#pragma once
// The fast schedule's reduction of one image row (used by fast::reduce and fast::track_reduce).
// Sums stay in double, as ref's do; only their grouping differs from ref's single running sum.
//
// The grouping is fixed by pixel position, not by which pixels are inliers, so that an AVX2 loop
// can sum eight pixels at once without compacting its inliers, and an SSE machine still computes
// the same bits: pixel x belongs to the aligned octet [8k, 8k + 8) and to lane x mod 4 of four
// running sums. Per octet and lane L, the products of pixels 8k + L and 8k + 4 + L are added
// first, then that pair to the lane's sum; a failed pixel enters as e = J = 0, whose products
// add exactly nothing (+0; the running sums start at +0 and never become -0). The row's sum is
// (lane 0 + lane 1) + (lane 2 + lane 3).
#include <cstring>
#include <vector>

#include "hlsfusion/vec.hpp"
#include "kernels/reduce/reduce_math.hpp"

namespace hf {
namespace fast_detail {

/// Two or four doubles, one per lane (GCC/Clang vector extensions: SSE2 or AVX on x86-64, NEON on
/// AArch64). Lane4 is only used inside AVX2 functions.
typedef double Lane2 __attribute__((vector_size(16)));
typedef double Lane4 __attribute__((vector_size(32)));

/// acc[k][lane ..] += (products of pixel a) + (products of pixel b), k over reduce_products's 28
/// terms ([0] e^2, [1..6] e J, [7..27] J^T J's upper triangle row by row), V lanes at a time.
template <class V>
HF_ALWAYS_INLINE void add_pair_products(double (*acc)[4], int lane, const V& ea, const V (&ja)[6], const V& eb,
                                        const V (&jb)[6]) {
  V terms[28];
  terms[0] = ea * ea + eb * eb;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) terms[1 + i] = ea * ja[i] + eb * jb[i];
  int k = 7;
#pragma GCC unroll 6
  for (int r = 0; r < 6; ++r)
#pragma GCC unroll 6
    for (int c = r; c < 6; ++c) terms[k++] = ja[r] * ja[c] + jb[r] * jb[c];
#pragma GCC unroll 28
  for (k = 0; k < 28; ++k) {
    V s;
    std::memcpy(&s, &acc[k][lane], sizeof s);
    s = s + terms[k];
    std::memcpy(&acc[k][lane], &s, sizeof s);
  }
}

/// One row being reduced: its lane sums, the octet of pixels not yet summed, the counts.
/// Pixels must come in increasing x (each at most once); a fast path may instead add whole
/// octets itself through add_pair_products and add_counts, before any pixel of the row's tail.
struct RowSums {
  alignas(32) double acc[28][4] = {};  ///< lane sums of the 28 products
  double octet[7][8] = {};             ///< e, J0..J5 of the pending octet's inliers (0 elsewhere)
  int octet_base = -1;                 ///< x of the pending octet's first pixel, -1 for none
  double inliers = 0;
  double counts[32] = {};  ///< reduce_count_failure's layout; only [29..31] are used

  void add_inlier(int x, float error, const float (&J)[6]) {
    const int base = x & ~7;
    if (base != octet_base) {
      flush();
      octet_base = base;
    }
    const int i = x & 7;
    octet[0][i] = error;
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) octet[1 + k][i] = J[k];
    inliers += 1;
  }
  void add_failure(int result) { reduce_count_failure(counts, result); }
  /// Counts of whole octets a fast path summed itself.
  void add_counts(int inlier_count, int too_far, int normal_mismatch, int other) {
    inliers += inlier_count;
    counts[29] += too_far;
    counts[30] += normal_mismatch;
    counts[31] += other;
  }
  /// The row's 32 sums (reduce_accumulate's layout).
  void finish(double* out) {
    flush();
    for (int k = 0; k < 28; ++k) out[k] = (acc[k][0] + acc[k][1]) + (acc[k][2] + acc[k][3]);
    out[28] = inliers;
    for (int k = 29; k < 32; ++k) out[k] = counts[k];
  }

 private:
  /// Adds the pending octet to the lane sums (lanes 0-1 and 2-3 as two Lane2 steps) and clears it.
  void flush() {
    if (octet_base < 0) return;
    for (int half = 0; half < 2; ++half) {
      const int l = 2 * half;  // pixels l, l + 1 pair with l + 4, l + 5
      Lane2 ea, eb, ja[6], jb[6];
      std::memcpy(&ea, &octet[0][l], sizeof ea);
      std::memcpy(&eb, &octet[0][l + 4], sizeof eb);
      for (int k = 0; k < 6; ++k) {
        std::memcpy(&ja[k], &octet[1 + k][l], sizeof ja[k]);
        std::memcpy(&jb[k], &octet[1 + k][l + 4], sizeof jb[k]);
      }
      add_pair_products(acc, l, ea, ja, eb, jb);
    }
    std::memset(octet, 0, sizeof octet);
    octet_base = -1;
  }
};

/// 32 partial sums per row, owned by the calling thread and grown only when a taller image comes.
inline double* thread_row_sums(int rows) {
  static thread_local std::vector<double> buf;
  if (buf.size() < 32 * static_cast<size_t>(rows)) buf.resize(32 * static_cast<size_t>(rows));
  return buf.data();
}

}  // namespace fast_detail
}  // namespace hf
