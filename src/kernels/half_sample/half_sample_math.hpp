#pragma once
// Robust 2x downsampling of a depth map (SLAMBench halfSampleRobustImageKernel, SPEC half_sample).

namespace hf {

/// Sum and count of the 2x2 block's pixels within 3 e_delta of its top-left pixel win[0][0]
/// (which always counts, so count is 1 .. 4). Split from half_sample_pixel so the hw schedule can
/// replace the division by a shift or a multiply (thesis section 4.1.3, "manual division").
template <class T>
inline void half_sample_sum(const T (&win)[2][2], T e_delta_m, T& sum, int& count) {
  const T centre = win[0][0];
  const T limit = T(3) * e_delta_m;
  sum = 0;
  count = 0;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const T d = win[j][i] - centre;
      if (d < limit && -d < limit) {
        sum += win[j][i];
        ++count;
      }
    }
  }
}

/// Mean of the 2x2 block's pixels within 3 e_delta of its top-left pixel win[0][0] (which always
/// counts), so depth edges are not blurred into phantom surfaces.
template <class T>
inline T half_sample_pixel(const T (&win)[2][2], T e_delta_m) {
  T sum;
  int count;
  half_sample_sum(win, e_delta_m, sum, count);
  return sum / T(count);
}

}  // namespace hf
