#pragma once
// Accumulation of the ICP normal equations (SLAMBench reduceKernel, SPEC reduce).

namespace hf {

/// The 28 terms one inlier adds to the normal equations J^T J xi = J^T e (SLAMBench reduceKernel):
/// s[0] += e^2, s[1..6] += e J, s[7..27] += the upper triangle of J^T J row by row. Acc needs only
/// + and *, so it may also be a SIMD type holding several pixels' terms, one per lane. The inputs
/// may have a narrower type In than the sums (fixed point: exact narrow products added into wide
/// accumulators); by default they are Acc.
template <class Acc, class In = Acc>
inline void reduce_products(Acc (&s)[32], const In& e, const In (&j)[6]) {
  // Fully unrolled (-O2 would keep the loops and the sums in memory): the 28 terms are independent.
  s[0] += e * e;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) s[1 + i] += e * j[i];
  int k = 7;
#pragma GCC unroll 6
  for (int r = 0; r < 6; ++r)
#pragma GCC unroll 6
    for (int c = r; c < 6; ++c) s[k++] += j[r] * j[c];
}

/// Counts one failed association (result < 1): [29] too far (-4), [30] normal mismatch (-5),
/// [31] any other failure (-1, -2, -3).
template <class Acc>
inline void reduce_count_failure(Acc (&s)[32], int result) {
  if (result == -4) s[29] += Acc(1);
  else if (result == -5) s[30] += Acc(1);
  else s[31] += Acc(1);
}

/// Adds one pixel's track result to the 32 sums: [0] e^2, [1..6] J^T e, [7..27] upper triangle of
/// J^T J row by row, [28] inliers, [29] too far (-4), [30] normal mismatch (-5), [31] other failures.
template <class Acc, class T>
inline void reduce_accumulate(Acc (&s)[32], int result, T error, const T (&J)[6]) {
  if (result < 1) {
    reduce_count_failure(s, result);
    return;
  }
  Acc j[6];
  for (int i = 0; i < 6; ++i) j[i] = Acc(J[i]);
  reduce_products(s, Acc(error), j);
  s[28] += Acc(1);
}

/// s = sum over i of parts[32 i + k], taken in index order: a parallel reduction over fixed parts
/// (rows) then gives the same sums whatever the thread count.
template <class Acc>
inline void reduce_combine(Acc (&s)[32], const Acc* parts, int n) {
  for (int k = 0; k < 32; ++k) s[k] = Acc(0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 32; ++k) s[k] += parts[32 * i + k];
}

}  // namespace hf
