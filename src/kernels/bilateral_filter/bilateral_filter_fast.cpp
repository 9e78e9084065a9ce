// bilateral_filter of the fast schedule. Savings over ref, all in the range term or the loops:
// - LutRangeWeight (a table of exp, bilateral_filter_math.hpp) instead of an exp per neighbour;
// - the spatial weights precombined into a D x D table g_ij = gs[i] * gs[j] (the same product
//   bilateral_pixel forms, so the same floats);
// - interior columns without border clamping, vectorised across pixels: for each window offset
//   one pass over a run of up to kRun pixels adds that offset's term (bilateral_accumulate) into
//   per-pixel sums, so the sums are added in bilateral_pixel's (j, i) order; the 2 r border
//   columns build the clamped window and call bilateral_pixel itself;
// - rows in parallel (OpenMP, static schedule); every pixel is computed on its own, so the output
//   does not depend on the thread count.
// The result equals ref with LutRangeWeight in place of ExactRangeWeight bit for bit; against ref
// it differs only by the table's error (<= 3e-7 per weight): max 1.4e-6 m, mean 1e-7 m on noisy
// synthetic-room frames (tests/kernels/preprocess_fast_test.cpp bounds it by 1e-5 m).
#include <algorithm>
#include <cmath>
#include <string>

#include "kernels/bilateral_filter/bilateral_filter_math.hpp"
#include "kernels/fast.hpp"
#include "kernels/input_checks.hpp"
#include "kernels/simd_dispatch.hpp"

namespace hf::fast {

namespace {

/// Pixels per run: the two sums of a run (2 x 512 B) stay in L1 while the D*D offsets pass.
constexpr int kRun = 128;

/// Below this many pixels (~25 us of work) waking a second thread costs more than it saves.
constexpr int kBilateralMinParallelPixels = 1024;

/// Adds one window offset's term to the sums of n consecutive interior pixels.
void accumulate_run(float* __restrict sum_w, float* __restrict sum_wd, const float* __restrict neighbour,
                    const float* __restrict centre, int n, float g_ij, const LutRangeWeight range) {
#pragma omp simd
  for (int k = 0; k < n; ++k) bilateral_accumulate(neighbour[k], centre[k], g_ij, range, sum_w[k], sum_wd[k]);
}

/// accumulate_run compiled for AVX2 (run-time dispatch, simd_dispatch.hpp): the same loop, eight
/// pixels per instruction, each lane the same float operations in the same order.
HF_TARGET_AVX2 void accumulate_run_avx2(float* __restrict sum_w, float* __restrict sum_wd,
                                        const float* __restrict neighbour, const float* __restrict centre, int n,
                                        float g_ij, const LutRangeWeight range) {
#pragma omp simd
  for (int k = 0; k < n; ++k) bilateral_accumulate(neighbour[k], centre[k], g_ij, range, sum_w[k], sum_wd[k]);
}

using AccumulateRun = void (*)(float* __restrict, float* __restrict, const float* __restrict,
                               const float* __restrict, int, float, const LutRangeWeight);

template <int D>
void filter(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  constexpr int r = D / 2;
  float gs[D];
  for (int i = 0; i < D; ++i) gs[i] = bilateral_spatial_weight(i - r, p.gaussian_delta);
  float g[D][D];
  for (int j = 0; j < D; ++j)
    for (int i = 0; i < D; ++i) g[j][i] = gs[i] * gs[j];
  const LutRangeWeight range(1.0f / (2.0f * p.e_delta_m * p.e_delta_m));
  const int w = in.width, h = in.height;
  // Interior columns [x0, x1): the whole window lies inside the row.
  const int x0 = std::min(r, w), x1 = std::max(w - r, x0);
  const float* src = in.data.data();
  float* dst = out.data.data();
  const AccumulateRun accumulate = use_avx2() ? accumulate_run_avx2 : accumulate_run;
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kBilateralMinParallelPixels)
  for (int y = 0; y < h; ++y) {
    // Rows are clamped to the image here, columns below (border) or not at all (interior).
    const float* row[D];
    for (int j = 0; j < D; ++j) row[j] = src + static_cast<size_t>(std::clamp(y + j - r, 0, h - 1)) * w;
    float* o = dst + static_cast<size_t>(y) * w;
    for (int xs = x0; xs < x1; xs += kRun) {
      const int n = std::min(kRun, x1 - xs);
      float sum_w[kRun] = {}, sum_wd[kRun] = {};
      const float* c = row[r] + xs;
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i) accumulate(sum_w, sum_wd, row[j] + xs + i - r, c, n, g[j][i], range);
      for (int k = 0; k < n; ++k) o[xs + k] = bilateral_normalise(c[k], sum_w[k], sum_wd[k]);
    }
    float win[D][D];
    auto border_pixel = [&](int x) {
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i) win[j][i] = row[j][std::clamp(x + i - r, 0, w - 1)];
      o[x] = bilateral_pixel<D>(win, gs, range);
    };
    for (int x = 0; x < x0; ++x) border_pixel(x);
    for (int x = x1; x < w; ++x) border_pixel(x);
  }
}

}  // namespace

void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  check_image_shape("bilateral_filter", "depth image", in);
  if (!(p.e_delta_m > 0.0f) || !std::isfinite(p.e_delta_m) || !(p.gaussian_delta > 0.0f) ||
      !std::isfinite(p.gaussian_delta))
    throw InputError("bilateral_filter: e_delta_m (" + std::to_string(p.e_delta_m) + ") and gaussian_delta (" +
                     std::to_string(p.gaussian_delta) + ") must be positive and finite");
  out.resize(in.width, in.height);
  switch (p.radius) {
    case 1: return filter<3>(out, in, p);
    case 2: return filter<5>(out, in, p);
    case 3: return filter<7>(out, in, p);
    default:
      throw InputError("bilateral_filter: radius must be 1, 2 or 3 (got " + std::to_string(p.radius) + ")");
  }
}

}  // namespace hf::fast
