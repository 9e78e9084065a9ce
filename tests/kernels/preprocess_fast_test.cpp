// The fast schedule of the five preprocessing kernels (mm2m_sample, bilateral_filter, half_sample,
// depth2vertex, vertex2normal) against ref, on real frames: noisy synthetic-room frames 0, 300 and
// 600 pushed through ref's stages so each kernel sees the input it sees in the pipeline. Every
// tolerance says why it is what it is; the analytic cases are the schedule-parameterised tests in
// the kernels' own files.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "hlsfusion/kernels.hpp"
#include "io/synthetic/synthetic.hpp"
#include "kernels/bilateral_filter/exp_neg_exact.hpp"
#include "kernels/simd_dispatch.hpp"
#include "support/compare.hpp"

namespace hf::test {
namespace {

constexpr int kLevels = 3;

/// One frame through ref's preprocessing, as the pipeline runs it at ratio 2 (320x240).
struct RefFrame {
  size_t index = 0;             ///< in the sequence
  DepthFrame raw;
  Intrinsics K;                 ///< level-0 (compute size) camera
  Image<float> depth;           ///< mm2m_sample
  Image<float> pyramid[kLevels];  ///< [0] bilateral_filter, [1], [2] half_sample
  Image<Vec3f> vertex[kLevels];
  Image<Vec3f> normal[kLevels];
};

/// Rendered once for the whole file (about 0.1 s per frame).
const std::vector<RefFrame>& frames() {
  static const std::vector<RefFrame> all = [] {
    io::SyntheticOptions o;
    o.trajectory_path = std::string(HF_SHARED_DIR) + "/data/icl_nuim_lr2.gt.freiburg";
    o.noise.enabled = true;
    io::SyntheticDataset ds(o);
    std::vector<RefFrame> v;
    for (size_t i : {0, 300, 600}) {
      RefFrame f;
      f.index = i;
      f.raw = ds.frame(i);
      f.K = ds.info().camera.scaled(2.0f);
      mm2m_sample(f.depth, f.raw.depth, Mm2mParams{2, f.raw.units_per_metre}, Schedule::ref);
      bilateral_filter(f.pyramid[0], f.depth, BilateralParams{}, Schedule::ref);
      for (int l = 1; l < kLevels; ++l) half_sample(f.pyramid[l], f.pyramid[l - 1], HalfSampleParams{}, Schedule::ref);
      for (int l = 0; l < kLevels; ++l) {
        depth2vertex(f.vertex[l], f.pyramid[l], f.K.level(l), Schedule::ref);
        vertex2normal(f.normal[l], f.vertex[l], Schedule::ref);
      }
      v.push_back(std::move(f));
    }
    return v;
  }();
  return all;
}

std::string frame_name(size_t i) { return "frame " + std::to_string(frames()[i].index); }

/// Runs `fn` with `n` OpenMP threads and restores the previous count.
template <class Fn>
void with_threads(int n, Fn fn) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(n);
  fn();
  omp_set_num_threads(saved);
}

template <class T>
bool bitwise_equal(const Image<T>& a, const Image<T>& b) {
  return a.width == b.width && a.height == b.height && a.data.size() == b.data.size() &&
         std::equal(a.data.begin(), a.data.end(), b.data.begin(), [](const T& x, const T& y) {
           return std::memcmp(&x, &y, sizeof(T)) == 0;
         });
}

// ---------------------------------------------------------------------------------------------
// exp_neg_exact: the fast bilateral_filter's range weight, std::exp's floats bit for bit

/// Compares every path (AVX2 and AVX2 + FMA where the CPU has them) with std::exp(-u) for the
/// given arguments; returns the number of mismatches and names the first few.
size_t exp_mismatches(const std::vector<float>& u) {
  const int n = static_cast<int>(u.size());
  std::vector<float> sse(u.size()), avx2(u.size()), fma(u.size());
  fast::exp_neg_exact(u.data(), sse.data(), n);
  const bool has_avx2 = fast::cpu_has_avx2(), has_fma = fast::cpu_has_fma();
  if (has_avx2) fast::exp_neg_exact_avx2(u.data(), avx2.data(), n);
  if (has_fma) fast::exp_neg_exact_fma(u.data(), fma.data(), n);
  size_t bad = 0;
  for (size_t k = 0; k < u.size(); ++k) {
    const float want = std::exp(-u[k]);
    const bool ok = std::memcmp(&want, &sse[k], 4) == 0 && (!has_avx2 || std::memcmp(&want, &avx2[k], 4) == 0) &&
                    (!has_fma || std::memcmp(&want, &fma[k], 4) == 0);
    if (!ok && bad++ < 5)
      ADD_FAILURE() << "u " << std::hexfloat << u[k] << ": std::exp " << want << ", sse " << sse[k] << ", avx2 "
                    << (has_avx2 ? avx2[k] : 0.0f) << ", fma " << (has_fma ? fma[k] : 0.0f);
  }
  return bad;
}

TEST(ExpNegExact, EqualsStdExpOverTheFloatsFromZeroTo105) {
  // Every float u in [0, 105.5] by its bit pattern with a stride (every float with
  // HF_EXP_EXHAUSTIVE=1: 1.12e9 arguments, about a minute), so every binade and the subnormal
  // results past u = 87.3 are covered. Checked exhaustively on 2026-12-17 (glibc 2.36, x86-64,
  // SSE and AVX2) and on 2026-12-25 (the same and AVX2 + FMA, 36 s on one core): no mismatch.
  const char* all = std::getenv("HF_EXP_EXHAUSTIVE");
  const uint32_t stride = all && std::string(all) == "1" ? 1u : 97u;
  const float top = 105.5f;
  uint32_t last;
  std::memcpy(&last, &top, 4);
  std::vector<float> u;
  size_t checked = 0, bad = 0;
  for (uint64_t b = 0; b <= last; b += stride) {
    const uint32_t bits = static_cast<uint32_t>(b);
    float f;
    std::memcpy(&f, &bits, 4);
    u.push_back(f);
    if (u.size() == (1u << 20) || b + stride > last) {
      bad += exp_mismatches(u);
      checked += u.size();
      u.clear();
    }
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(checked, last / stride);
  RecordProperty("arguments_checked", std::to_string(checked));
}

TEST(ExpNegExact, SpecialArgumentsAndEveryLengthAndTail) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  // 0 (weight 1), the underflow edges, a no-data neighbour's huge argument, inf, NaN.
  EXPECT_EQ(exp_mismatches({0.0f, -0.0f, 87.33f, 103.27f, 103.28f, 103.97f, 103.98f, 105.0f, 1e30f, 5e37f, inf}), 0u);
  std::vector<float> out(1);
  fast::exp_neg_exact(&nan, out.data(), 1);
  EXPECT_TRUE(std::isnan(out[0]));  // as std::exp(NaN)
  std::vector<float> nans(9, nan);  // one full vector and a tail, on the vector paths
  out.assign(9, 0.0f);
  if (fast::cpu_has_fma()) {
    fast::exp_neg_exact_fma(nans.data(), out.data(), 9);
    for (float o : out) EXPECT_TRUE(std::isnan(o));
  }
  // Lengths around the vector widths and the 256-argument chunks, values near many midpoints.
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 255, 256, 257, 513}) {
    std::vector<float> u(n);
    for (int k = 0; k < n; ++k) u[k] = 0.001f * static_cast<float>(k * k) + 0.37f * static_cast<float>(k % 5);
    EXPECT_EQ(exp_mismatches(u), 0u) << "n " << n;
  }
}

// ---------------------------------------------------------------------------------------------
// mm2m_sample

TEST(Mm2mSampleFast, EqualsRefOnSyntheticFramesAtEveryRatio) {
  // Same conversion and the same division as ref: bit for bit.
  for (size_t i = 0; i < frames().size(); ++i) {
    for (int ratio : {1, 2, 4, 8}) {
      SCOPED_TRACE(frame_name(i) + ", ratio " + std::to_string(ratio));
      const Mm2mParams p{ratio, frames()[i].raw.units_per_metre};
      Image<float> ref, fast;
      mm2m_sample(ref, frames()[i].raw.depth, p, Schedule::ref);
      mm2m_sample(fast, frames()[i].raw.depth, p, Schedule::fast);
      EXPECT_TRUE(images_near(fast, ref, 0.0));
      EXPECT_TRUE(bitwise_equal(fast, ref));
    }
  }
}

TEST(Mm2mSampleFast, RejectsBadParametersAndImages) {
  const Image<uint16_t> in(16, 8, 1000);
  Image<float> out;
  EXPECT_THROW(mm2m_sample(out, in, Mm2mParams{0, 1000.0f}, Schedule::fast), InputError);
  EXPECT_THROW(mm2m_sample(out, in, Mm2mParams{-2, 1000.0f}, Schedule::fast), InputError);
  EXPECT_THROW(mm2m_sample(out, in, Mm2mParams{2, 0.0f}, Schedule::fast), InputError);
  EXPECT_THROW(mm2m_sample(out, in, Mm2mParams{2, std::nanf("")}, Schedule::fast), InputError);
  Image<uint16_t> broken = in;
  broken.data.pop_back();
  EXPECT_THROW(mm2m_sample(out, broken, Mm2mParams{}, Schedule::fast), InputError);
}

// ---------------------------------------------------------------------------------------------
// bilateral_filter

TEST(BilateralFilterFast, EqualsRefOnSyntheticFrames) {
  // The range weights are std::exp's (exp_neg_exact), the interior runs, the no-data sentinel and
  // the precombined spatial table add bilateral_pixel's floats in its order: no tolerance at all.
  // Holes, edges and the sensor's noise are in these frames.
  for (size_t i = 0; i < frames().size(); ++i) {
    SCOPED_TRACE(frame_name(i));
    Image<float> fast;
    bilateral_filter(fast, frames()[i].depth, BilateralParams{}, Schedule::fast);
    EXPECT_TRUE(bitwise_equal(fast, frames()[i].pyramid[0]));
    EXPECT_GT(diff_images(fast, frames()[i].pyramid[0], 0.0).compared, static_cast<size_t>(fast.size() / 2));
  }
}

TEST(BilateralFilterFast, OtherRadiiAndSigmasEqualRef) {
  const Image<float>& in = frames()[1].depth;
  for (int radius : {1, 2, 3}) {
    for (float e_delta : {0.01f, 0.05f, 0.1f, 0.25f}) {
      SCOPED_TRACE("radius " + std::to_string(radius) + ", e_delta " + std::to_string(e_delta));
      const BilateralParams p{radius, 4.0f, e_delta};
      Image<float> ref, fast;
      bilateral_filter(ref, in, p, Schedule::ref);
      bilateral_filter(fast, in, p, Schedule::fast);
      EXPECT_TRUE(bitwise_equal(fast, ref));
    }
  }
}

TEST(BilateralFilterFast, NegativeAndNaNPixelsTakeTheDirectPathAndStillEqualRef) {
  // A pair's weight serves both of its pixels only when no centre is negative or NaN (a negative
  // centre enters ref's differences raw); such an image takes the per-offset path everywhere.
  Image<float> in = frames()[0].depth;
  for (int k = 0; k < 40; ++k) in(7 * k + 3, 5 * k + 2) = -0.25f * static_cast<float>(k % 3 + 1);
  Image<float> ref, fast;
  bilateral_filter(ref, in, BilateralParams{}, Schedule::ref);
  bilateral_filter(fast, in, BilateralParams{}, Schedule::fast);
  EXPECT_TRUE(bitwise_equal(fast, ref));
  in(100, 100) = std::numeric_limits<float>::quiet_NaN();
  bilateral_filter(ref, in, BilateralParams{}, Schedule::ref);
  bilateral_filter(fast, in, BilateralParams{}, Schedule::fast);
  size_t nan_pixels = 0;
  for (size_t k = 0; k < ref.data.size(); ++k) {
    ASSERT_EQ(std::isnan(fast.data[k]), std::isnan(ref.data[k])) << "pixel " << k;
    if (std::isnan(ref.data[k])) {
      ++nan_pixels;
    } else {
      ASSERT_EQ(std::memcmp(&fast.data[k], &ref.data[k], 4), 0) << "pixel " << k;
    }
  }
  // The NaN centre, and the 40 negative centres: 25 cm below every valid neighbour, whose weights
  // all underflow (0 / 0 in ref too). A NaN neighbour is skipped as no data.
  EXPECT_EQ(nan_pixels, 41u);
}

TEST(BilateralFilterFast, TinyImagesHandleTheBorderExactly) {
  // Images narrower or lower than the window are all border: every pixel clamps. Cut from a real
  // frame so holes and edges are in them.
  const Image<float>& src = frames()[2].depth;
  for (int w = 1; w <= 9; ++w) {
    for (int h = 1; h <= 9; ++h) {
      Image<float> in(w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) in(x, y) = src(150 + x, 100 + y);
      for (int radius : {1, 3}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + ", radius " + std::to_string(radius));
        const BilateralParams p{radius, 4.0f, 0.1f};
        Image<float> ref, fast;
        bilateral_filter(ref, in, p, Schedule::ref);
        bilateral_filter(fast, in, p, Schedule::fast);
        ASSERT_TRUE(bitwise_equal(fast, ref));
      }
    }
  }
  Image<float> out(3, 3, 1.0f);
  bilateral_filter(out, Image<float>(0, 0), BilateralParams{}, Schedule::fast);
  EXPECT_TRUE(out.empty());
}

TEST(BilateralFilterFast, SameResultForAnyThreadCountAndReusesItsBuffer) {
  const Image<float>& in = frames()[0].depth;
  Image<float> one, three;
  with_threads(1, [&] { bilateral_filter(one, in, BilateralParams{}, Schedule::fast); });
  const float* buffer = one.data.data();
  with_threads(3, [&] { bilateral_filter(three, in, BilateralParams{}, Schedule::fast); });
  EXPECT_TRUE(bitwise_equal(one, three));
  bilateral_filter(one, frames()[1].depth, BilateralParams{}, Schedule::fast);
  EXPECT_EQ(one.data.data(), buffer) << "a same-size frame must not reallocate the output";
}

TEST(BilateralFilterFast, RejectsBadParametersAndImages) {
  const Image<float> in(8, 6, 1.0f);
  Image<float> out;
  for (int radius : {0, 4, -1}) {
    BilateralParams p;
    p.radius = radius;
    EXPECT_THROW(bilateral_filter(out, in, p, Schedule::fast), InputError) << "radius " << radius;
  }
  for (float bad : {0.0f, -0.1f, std::nanf(""), std::numeric_limits<float>::infinity()}) {
    BilateralParams p;
    p.e_delta_m = bad;
    EXPECT_THROW(bilateral_filter(out, in, p, Schedule::fast), InputError) << "e_delta " << bad;
    p = BilateralParams{};
    p.gaussian_delta = bad;
    EXPECT_THROW(bilateral_filter(out, in, p, Schedule::fast), InputError) << "gaussian_delta " << bad;
  }
  Image<float> broken = in;
  broken.width = 9;
  EXPECT_THROW(bilateral_filter(out, broken, BilateralParams{}, Schedule::fast), InputError);
}

// ---------------------------------------------------------------------------------------------
// half_sample, depth2vertex, vertex2normal: the same math calls on the same values as ref.

TEST(HalfSampleFast, EqualsRefOnSyntheticPyramids) {
  // Same sums and the same division by the count as ref: bit for bit.
  for (size_t i = 0; i < frames().size(); ++i) {
    for (int l = 1; l < kLevels; ++l) {
      SCOPED_TRACE(frame_name(i) + ", level " + std::to_string(l));
      Image<float> fast;
      half_sample(fast, frames()[i].pyramid[l - 1], HalfSampleParams{}, Schedule::fast);
      EXPECT_TRUE(images_near(fast, frames()[i].pyramid[l], 0.0));
      EXPECT_TRUE(bitwise_equal(fast, frames()[i].pyramid[l]));
    }
  }
  // Odd sizes drop the last column / row as ref does.
  Image<float> odd(9, 7), ref, fast;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) odd(x, y) = frames()[0].depth(100 + x, 80 + y);
  half_sample(ref, odd, HalfSampleParams{}, Schedule::ref);
  half_sample(fast, odd, HalfSampleParams{}, Schedule::fast);
  EXPECT_TRUE(bitwise_equal(fast, ref));
  Image<float> broken = odd;
  broken.data.resize(3);
  EXPECT_THROW(half_sample(fast, broken, HalfSampleParams{}, Schedule::fast), InputError);
  for (float bad : {0.0f, -0.1f, std::nanf("")})
    EXPECT_THROW(half_sample(fast, odd, HalfSampleParams{bad}, Schedule::fast), InputError) << "e_delta " << bad;
}

TEST(Depth2VertexFast, EqualsRefOnSyntheticPyramids) {
  // Same reciprocal focal lengths and products as ref, and no multiply-add to contract: bit for
  // bit (the issue allows 1e-6 relative; none is needed).
  for (size_t i = 0; i < frames().size(); ++i) {
    for (int l = 0; l < kLevels; ++l) {
      SCOPED_TRACE(frame_name(i) + ", level " + std::to_string(l));
      Image<Vec3f> fast;
      depth2vertex(fast, frames()[i].pyramid[l], frames()[i].K.level(l), Schedule::fast);
      EXPECT_TRUE(images_near(fast, frames()[i].vertex[l], 0.0));
      EXPECT_TRUE(bitwise_equal(fast, frames()[i].vertex[l]));
    }
  }
  Image<Vec3f> out;
  EXPECT_THROW(depth2vertex(out, frames()[0].depth, Intrinsics{0, 240, 160, 120}, Schedule::fast), InputError);
  EXPECT_THROW(depth2vertex(out, frames()[0].depth, Intrinsics{240, std::nanf(""), 160, 120}, Schedule::fast),
               InputError);
}

TEST(Vertex2NormalFast, NearRefOnSyntheticPyramids) {
  // vertex2normal_pixel on the same neighbours as ref: bit for bit on x86-64 (measured). 1e-6
  // (unit vectors) leaves room for a compiler that contracts the cross product into multiply-adds
  // differently in the two loops; invalid normals must match exactly.
  for (size_t i = 0; i < frames().size(); ++i) {
    for (int l = 0; l < kLevels; ++l) {
      SCOPED_TRACE(frame_name(i) + ", level " + std::to_string(l));
      Image<Vec3f> fast;
      vertex2normal(fast, frames()[i].vertex[l], Schedule::fast);
      EXPECT_TRUE(images_near(fast, frames()[i].normal[l], 1e-6));
    }
  }
}

TEST(Vertex2NormalFast, TinyImagesClampLikeRef) {
  const Image<Vec3f>& src = frames()[1].vertex[0];
  for (int w = 1; w <= 4; ++w) {
    for (int h = 1; h <= 4; ++h) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
      Image<Vec3f> in(w, h), ref, fast;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) in(x, y) = src(160 + x, 120 + y);
      vertex2normal(ref, in, Schedule::ref);
      vertex2normal(fast, in, Schedule::fast);
      EXPECT_TRUE(images_near(fast, ref, 1e-6));
    }
  }
}

TEST(PreprocessFast, ThreadCountDoesNotChangeAnyKernel) {
  const RefFrame& f = frames()[2];
  Image<float> mm[2], hs[2];
  Image<Vec3f> v[2], n[2];
  for (int k = 0; k < 2; ++k) {
    with_threads(k == 0 ? 1 : 3, [&] {
      mm2m_sample(mm[k], f.raw.depth, Mm2mParams{2, f.raw.units_per_metre}, Schedule::fast);
      half_sample(hs[k], f.pyramid[0], HalfSampleParams{}, Schedule::fast);
      depth2vertex(v[k], f.pyramid[0], f.K, Schedule::fast);
      vertex2normal(n[k], f.vertex[0], Schedule::fast);
    });
  }
  EXPECT_TRUE(bitwise_equal(mm[0], mm[1]));
  EXPECT_TRUE(bitwise_equal(hs[0], hs[1]));
  EXPECT_TRUE(bitwise_equal(v[0], v[1]));
  EXPECT_TRUE(bitwise_equal(n[0], n[1]));
}

TEST(PreprocessFast, WholeChainEqualsRef) {
  // All five kernels chained in fast, as the pipeline runs them, against ref's chain: every
  // kernel but vertex2normal is bit for bit ref's (so are the inputs each sees), vertex2normal is
  // held to its own bound (1e-6, Vertex2NormalFast above).
  for (size_t i = 0; i < frames().size(); ++i) {
    SCOPED_TRACE(frame_name(i));
    const RefFrame& f = frames()[i];
    Image<float> depth, pyr[kLevels];
    Image<Vec3f> vertex[kLevels], normal[kLevels];
    mm2m_sample(depth, f.raw.depth, Mm2mParams{2, f.raw.units_per_metre}, Schedule::fast);
    bilateral_filter(pyr[0], depth, BilateralParams{}, Schedule::fast);
    for (int l = 1; l < kLevels; ++l) half_sample(pyr[l], pyr[l - 1], HalfSampleParams{}, Schedule::fast);
    for (int l = 0; l < kLevels; ++l) {
      SCOPED_TRACE("level " + std::to_string(l));
      depth2vertex(vertex[l], pyr[l], f.K.level(l), Schedule::fast);
      vertex2normal(normal[l], vertex[l], Schedule::fast);
      EXPECT_TRUE(bitwise_equal(pyr[l], f.pyramid[l]));
      EXPECT_TRUE(bitwise_equal(vertex[l], f.vertex[l]));
      EXPECT_TRUE(images_near(normal[l], f.normal[l], 1e-6));
    }
  }
}

}  // namespace
}  // namespace hf::test
