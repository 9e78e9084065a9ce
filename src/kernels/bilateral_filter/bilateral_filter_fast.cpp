// bilateral_filter of the fast schedule: ref's results bit for bit, faster by its loops.
// - the range weights exp(-d^2 / (2 e_delta^2)) of a row of pixels at once, by exp_neg_exact
//   (vectorised, equal to the std::exp ref calls: exp_neg_exact.hpp);
// - each range weight computed once for both pixels of a pair: the weight of neighbour B in A's
//   window is that of A in B's (d = B - A and A - B differ only in sign, exactly, so d * d is the
//   same float). Per row, a "pair row" per forward offset (dj, di) (dj > 0, or dj = 0 and di > 0:
//   12 of the 24 offsets for 5x5) holds the weights of (y, x) with (y + dj, x + di); a pixel's
//   backward offsets read the pair rows of the rows above (a ring of r + 1 rows per thread), so
//   12 instead of 24 exps per pixel;
// - the spatial weights precombined into a D x D table g_ij = gs[i] * gs[j] (the same product
//   bilateral_pixel forms, so the same floats);
// - interior pixels (the whole window inside the image) without clamping, vectorised across
//   pixels: for each window offset one pass over a run of up to kRun pixels adds that offset's
//   term into per-pixel sums, so the sums are added in bilateral_pixel's (j, i) order (a no-data
//   neighbour adds a zero weight where ref skips it: the same sums); the border columns build the
//   clamped window and call bilateral_pixel itself with ref's range weight; the top and bottom
//   r rows (clamped rows, no pairs) compute each offset's weights on their own;
// - blocks of rows in parallel (OpenMP); every pixel's floats are the same whichever thread
//   computes it, so the output does not depend on the thread count.
// tests/kernels/preprocess_fast_test.cpp requires the output to equal ref's bit for bit.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kernels/bilateral_filter/bilateral_filter_math.hpp"
#include "kernels/bilateral_filter/exp_neg_exact.hpp"
#include "kernels/fast.hpp"
#include "kernels/input_checks.hpp"
#include "kernels/simd_dispatch.hpp"

namespace hf::fast {

namespace {

/// Pixels per run: the two sums of a run (2 x 512 B) stay in L1 while the D*D offsets pass.
constexpr int kRun = 128;

/// Below this many pixels (~25 us of work) waking a second thread costs more than it saves.
constexpr int kBilateralMinParallelPixels = 1024;

/// A depth as a window term sees it: no data (<= 0, NaN) becomes kBilateralNoData (weight 0).
inline float term_depth(float d) { return d > 0.0f ? d : kBilateralNoData; }

using ExpNeg = void (*)(const float*, float*, int);

/// The vector loops, compiled twice: for the baseline and for AVX2 (run-time dispatch,
/// simd_dispatch.hpp), each lane the same float operations in the same order either way.
struct Loops {
  /// sum_w += g w, sum_wd += g w p over n pixels (p: the neighbours as term_depth).
  void (*add_terms)(float* __restrict sum_w, float* __restrict sum_wd, const float* __restrict neighbour,
                    const float* __restrict weight, int n, float g_ij);
  /// u = range.argument(term_depth(a) - b) over n pixels: a term's argument, the centre b raw as
  /// in ref's d = pix - centre.
  void (*term_arguments)(float* __restrict u, const float* __restrict a, const float* __restrict b, int n,
                         ExactRangeWeight<float> range);
  /// u = range.argument(term_depth(a) - term_depth(b)): a pair's argument, the same whichever of the
  /// two is the centre (both valid), 0 weight where either is no data.
  void (*pair_arguments)(float* __restrict u, const float* __restrict a, const float* __restrict b, int n,
                         ExactRangeWeight<float> range);
  ExpNeg exp_neg;
};

__attribute__((always_inline)) inline void add_terms_body(float* __restrict sum_w, float* __restrict sum_wd,
                                                          const float* __restrict neighbour,
                                                          const float* __restrict weight, int n, float g_ij) {
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const float w = g_ij * weight[k];
    sum_w[k] += w;
    sum_wd[k] += w * term_depth(neighbour[k]);
  }
}

template <bool kPair>
__attribute__((always_inline)) inline void arguments_body(float* __restrict u, const float* __restrict a,
                                                          const float* __restrict b, int n,
                                                          ExactRangeWeight<float> range) {
#pragma omp simd
  for (int k = 0; k < n; ++k) u[k] = range.argument(term_depth(a[k]) - (kPair ? term_depth(b[k]) : b[k]));
}

void add_terms_sse(float* __restrict sum_w, float* __restrict sum_wd, const float* __restrict neighbour,
                   const float* __restrict weight, int n, float g_ij) {
  add_terms_body(sum_w, sum_wd, neighbour, weight, n, g_ij);
}
template <bool kPair>
void arguments_sse(float* __restrict u, const float* __restrict a, const float* __restrict b, int n,
                   ExactRangeWeight<float> range) {
  arguments_body<kPair>(u, a, b, n, range);
}
HF_TARGET_AVX2 void add_terms_avx2(float* __restrict sum_w, float* __restrict sum_wd, const float* __restrict neighbour,
                                   const float* __restrict weight, int n, float g_ij) {
  add_terms_body(sum_w, sum_wd, neighbour, weight, n, g_ij);
}
template <bool kPair>
HF_TARGET_AVX2 void arguments_avx2(float* __restrict u, const float* __restrict a, const float* __restrict b, int n,
                                   ExactRangeWeight<float> range) {
  arguments_body<kPair>(u, a, b, n, range);
}

Loops loops() {
  if (use_avx2())
    return {add_terms_avx2, arguments_avx2<false>, arguments_avx2<true>, cpu_has_fma() ? exp_neg_exact_fma : exp_neg_exact_avx2};
  return {add_terms_sse, arguments_sse<false>, arguments_sse<true>, exp_neg_exact};
}

/// Everything one call shares: the image, the weights, the loops.
template <int D>
struct Filter {
  static constexpr int r = D / 2;
  /// Forward offsets (dj > 0, or dj = 0 and di > 0), numbered: (0, 1) .. (0, r), then row by row.
  static constexpr int kForward = (D * D - 1) / 2;
  static int forward_index(int dj, int di) { return dj == 0 ? di - 1 : r + (dj - 1) * D + (di + r); }

  const float* src;
  float* dst;
  int w, h;
  float gs[D], g[D][D];
  ExactRangeWeight<float> range;
  Loops fn;

  const float* row(int y) const { return src + static_cast<size_t>(y) * w; }

  /// The pair rows of one thread: weights of (y, x) with (y + dj, x + di), for the last r + 1
  /// rows, each over x in [0, w) (entries whose partner lies outside the image are not written),
  /// and a row of arguments. In the thread's scratch, kept from call to call (grown only for a
  /// wider image), so frames allocate nothing.
  struct PairRows {
    int w;
    float* weight;
    float* u;
    explicit PairRows(int width) : w(width) {
      static thread_local std::vector<float> scratch;
      const size_t rows = static_cast<size_t>(kForward) * (r + 1) * width;
      if (scratch.size() < rows + width) scratch.resize(rows + width);
      weight = scratch.data();
      u = weight + rows;
    }
    float* at(int o, int y) { return weight + (static_cast<size_t>(o) * (r + 1) + y % (r + 1)) * w; }
  };

  /// Fills the pair rows of row y (offsets whose partner row exists).
  void pair_row(PairRows& pr, int y) const {
    for (int dj = 0; dj <= r && y + dj < h; ++dj)
      for (int di = dj == 0 ? 1 : -r; di <= r; ++di) {
        const int lo = std::max(0, -di), hi = std::min(w, w - di);
        if (hi <= lo) continue;
        float* out = pr.at(forward_index(dj, di), y);
        fn.pair_arguments(pr.u, row(y + dj) + lo + di, row(y) + lo, hi - lo, range);
        fn.exp_neg(pr.u, out + lo, hi - lo);
      }
  }

  /// Interior pixels [x0, x1) of an interior row y (r <= y < h - r), from the pair rows.
  void interior_from_pairs(PairRows& pr, int y, int x0, int x1) const {
    float* o = dst + static_cast<size_t>(y) * w;
    float centre_weight[kRun];
    for (int xs = x0; xs < x1; xs += kRun) {
      const int n = std::min(kRun, x1 - xs);
      float sum_w[kRun] = {}, sum_wd[kRun] = {};
      const float* c = row(y) + xs;
      for (int k = 0; k < n; ++k) centre_weight[k] = c[k] > 0.0f ? 1.0f : 0.0f;  // exp(-0), or no data
      for (int j = 0; j < D; ++j) {
        const int dj = j - r;
        for (int i = 0; i < D; ++i) {
          const int di = i - r;
          const float* weight;
          if (dj == 0 && di == 0) {
            weight = centre_weight;
          } else if (dj > 0 || (dj == 0 && di > 0)) {
            weight = pr.at(forward_index(dj, di), y) + xs;  // (y, x) with (y + dj, x + di)
          } else {
            weight = pr.at(forward_index(-dj, -di), y + dj) + xs + di;  // (y + dj, x + di) with (y, x)
          }
          fn.add_terms(sum_w, sum_wd, row(y + dj) + xs + di, weight, n, g[j][i]);
        }
      }
      for (int k = 0; k < n; ++k) o[xs + k] = bilateral_normalise(c[k], sum_w[k], sum_wd[k]);
    }
  }

  /// Interior pixels [x0, x1) of any row, each offset's weights computed on their own (rows
  /// clamped to the image, as ref's window clamps them).
  void interior_direct(int y, int x0, int x1) const {
    const float* rows[D];
    for (int j = 0; j < D; ++j) rows[j] = row(std::clamp(y + j - r, 0, h - 1));
    float* o = dst + static_cast<size_t>(y) * w;
    float u[kRun], weight[kRun];
    for (int xs = x0; xs < x1; xs += kRun) {
      const int n = std::min(kRun, x1 - xs);
      float sum_w[kRun] = {}, sum_wd[kRun] = {};
      const float* c = rows[r] + xs;
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i) {
          const float* neighbour = rows[j] + xs + i - r;
          fn.term_arguments(u, neighbour, c, n, range);
          fn.exp_neg(u, weight, n);
          fn.add_terms(sum_w, sum_wd, neighbour, weight, n, g[j][i]);
        }
      for (int k = 0; k < n; ++k) o[xs + k] = bilateral_normalise(c[k], sum_w[k], sum_wd[k]);
    }
  }
  /// The columns whose window leaves the image: ref's clamped window and bilateral_pixel.
  void border(int y, int x) const {
    float win[D][D];
    for (int j = 0; j < D; ++j)
      for (int i = 0; i < D; ++i) win[j][i] = row(std::clamp(y + j - r, 0, h - 1))[std::clamp(x + i - r, 0, w - 1)];
    dst[static_cast<size_t>(y) * w + x] = bilateral_pixel<D>(win, gs, range);
  }
};

/// Whether every pixel is >= 0 (depths and holes): then a pair's weight is the same in both
/// windows (a centre that is no data has output 0 whatever its sums). Negative or NaN pixels take
/// the direct path everywhere, where the centre enters raw as in ref.
bool pairs_apply(const Image<float>& in) {
  for (const float d : in.data)
    if (!(d >= 0.0f)) return false;
  return true;
}

template <int D>
void filter(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  Filter<D> f{in.data.data(), out.data.data(), in.width, in.height, {}, {}, {}, loops()};
  constexpr int r = Filter<D>::r;
  for (int i = 0; i < D; ++i) f.gs[i] = bilateral_spatial_weight(i - r, p.gaussian_delta);
  for (int j = 0; j < D; ++j)
    for (int i = 0; i < D; ++i) f.g[j][i] = f.gs[i] * f.gs[j];
  f.range = ExactRangeWeight<float>{1.0f / (2.0f * p.e_delta_m * p.e_delta_m)};
  const int w = in.width, h = in.height;
  // Interior columns [x0, x1) and rows [y0, y1): the whole window lies inside the image.
  const int x0 = std::min(r, w), x1 = std::max(w - r, x0);
  const int y0 = std::min(r, h), y1 = std::max(h - r, y0);
  const bool pairs = pairs_apply(in);
#pragma omp parallel if (static_cast<long long>(w) * h >= kBilateralMinParallelPixels)
  {
    // Each thread a contiguous block of the interior rows; its pair rows start r rows above it.
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
    const int begin = y0 + static_cast<int>(static_cast<long long>(y1 - y0) * t / threads);
    const int end = y0 + static_cast<int>(static_cast<long long>(y1 - y0) * (t + 1) / threads);
    if (pairs && begin < end) {
      typename Filter<D>::PairRows pr(w);
      for (int y = std::max(0, begin - r); y < end; ++y) {
        f.pair_row(pr, y);
        if (y >= begin) f.interior_from_pairs(pr, y, x0, x1);
      }
    } else {
      for (int y = begin; y < end; ++y) f.interior_direct(y, x0, x1);
    }
#pragma omp for schedule(static)
    for (int y = 0; y < h; ++y) {
      if (y < y0 || y >= y1) f.interior_direct(y, x0, x1);  // clamped rows
      for (int x = 0; x < x0; ++x) f.border(y, x);
      for (int x = x1; x < w; ++x) f.border(y, x);
    }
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
