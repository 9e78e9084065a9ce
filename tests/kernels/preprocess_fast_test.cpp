// The fast schedule of the five preprocessing kernels (mm2m_sample, bilateral_filter, half_sample,
// depth2vertex, vertex2normal) against ref, on real frames: noisy synthetic-room frames 0, 300 and
// 600 pushed through ref's stages so each kernel sees the input it sees in the pipeline. Every
// tolerance says why it is what it is; the analytic cases are the schedule-parameterised tests in
// the kernels' own files.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hlsfusion/kernels.hpp"
#include "io/synthetic/synthetic.hpp"
#include "kernels/bilateral_filter/bilateral_filter_math.hpp"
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

/// Bound on |fast - ref| for bilateral_filter, metres. The schedules differ only in the range
/// weight (table, <= 3e-7 per weight). The output is a weighted mean with sum_w >= 1 (the centre's
/// own weight), so it moves by at most sum_n |dw_n| |I_n - out|; a neighbour the table weighs
/// differs from the centre by < 5.7 e_delta (its cut-off), so |I_n - out| < 11.4 e_delta, and
/// past the cut-off exp(-u) |I_n - out| only shrinks. Plus 2e-6 m for the float rounding of the
/// sums and the quotient (a few ulps at the sensor's 4.5 m range). Default parameters: 1e-5 m.
double bilateral_tolerance(const BilateralParams& p) {
  const int d = 2 * p.radius + 1;
  return (d * d - 1) * 3e-7 * 11.4 * p.e_delta_m + 2e-6;
}

std::string sci(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(3) << v;
  return s.str();
}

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

/// ref's loop (clamped window, bilateral_pixel) with the table weight in place of exp: what the
/// fast schedule must reproduce bit for bit, whatever its loop structure.
template <int D>
Image<float> ref_with_lut(const Image<float>& in, const BilateralParams& p) {
  constexpr int r = D / 2;
  float gs[D];
  for (int i = 0; i < D; ++i) gs[i] = bilateral_spatial_weight(i - r, p.gaussian_delta);
  const LutRangeWeight range(1.0f / (2.0f * p.e_delta_m * p.e_delta_m));
  Image<float> out(in.width, in.height);
  float win[D][D];
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i)
          win[j][i] = in(std::clamp(x + i - r, 0, in.width - 1), std::clamp(y + j - r, 0, in.height - 1));
      out(x, y) = bilateral_pixel<D>(win, gs, range);
    }
  }
  return out;
}

Image<float> ref_with_lut(const Image<float>& in, const BilateralParams& p) {
  switch (p.radius) {
    case 1: return ref_with_lut<3>(in, p);
    case 2: return ref_with_lut<5>(in, p);
    default: return ref_with_lut<7>(in, p);
  }
}

// ---------------------------------------------------------------------------------------------
// LutRangeWeight

TEST(LutRangeWeight, WithinStatedErrorOfExp) {
  // Dense sweep of depth differences for several range sigmas, against exp of the same float
  // argument in double: the stated bound (bilateral_filter_math.hpp) is 3e-7 absolute.
  double worst = 0;
  for (float e_delta : {0.02f, 0.1f, 0.25f, 1.0f}) {
    const float inv_2sr2 = 1.0f / (2.0f * e_delta * e_delta);
    const LutRangeWeight lut(inv_2sr2);
    for (int k = 0; k <= 200000; ++k) {
      const float d = (k - 100000) * (7.0f * e_delta / 100000);  // |d| up to 7 e_delta, past the cut-off
      const double exact = std::exp(-static_cast<double>(d * d * inv_2sr2));
      const double err = std::fabs(lut(d) - exact);
      worst = std::max(worst, err);
      ASSERT_LE(err, 3e-7) << "e_delta " << e_delta << ", d " << d;
    }
  }
  EXPECT_GT(worst, 0.0);  // the sweep reached the cut-off and the nodes' rounding
  RecordProperty("lut_max_abs_error", sci(worst));
}

TEST(LutRangeWeight, ExactAtZeroZeroPastCutOffAndForNaN) {
  const LutRangeWeight lut(50.0f);  // e_delta 0.1 m
  EXPECT_EQ(lut(0.0f), 1.0f);
  EXPECT_EQ(lut(0.5656f), lut(-0.5656f));
  EXPECT_EQ(lut(0.6f), 0.0f);  // u = 18 > 16
  EXPECT_EQ(lut(1e18f), 0.0f);
  EXPECT_EQ(lut(std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_EQ(lut(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_GT(lut(0.55f), 0.0f);  // u = 15.1, still inside the table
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

TEST(BilateralFilterFast, NearRefOnSyntheticFrames) {
  // Tolerance: bilateral_tolerance (1e-5 m, from the table's error bound). Holes must stay holes
  // everywhere (validity identical).
  const double tol = bilateral_tolerance(BilateralParams{});
  for (size_t i = 0; i < frames().size(); ++i) {
    SCOPED_TRACE(frame_name(i));
    Image<float> fast;
    bilateral_filter(fast, frames()[i].depth, BilateralParams{}, Schedule::fast);
    const ImageDiff d = diff_images(fast, frames()[i].pyramid[0], tol);
    EXPECT_TRUE(images_near(fast, frames()[i].pyramid[0], tol));
    EXPECT_GT(d.compared, static_cast<size_t>(fast.size() / 2));  // a real frame, mostly valid
    RecordProperty("bilateral_max_abs_m_" + std::to_string(i), sci(d.max_abs));
    RecordProperty("bilateral_mean_abs_m_" + std::to_string(i), sci(d.mean_abs));
  }
}

TEST(BilateralFilterFast, OtherRadiiAndSigmasNearRef) {
  // bilateral_tolerance scales with the window (D^2 - 1 neighbours) and e_delta (the cut-off).
  const Image<float>& in = frames()[1].depth;
  for (int radius : {1, 2, 3}) {
    for (float e_delta : {0.05f, 0.1f, 0.25f}) {
      SCOPED_TRACE("radius " + std::to_string(radius) + ", e_delta " + std::to_string(e_delta));
      const BilateralParams p{radius, 4.0f, e_delta};
      Image<float> ref, fast;
      bilateral_filter(ref, in, p, Schedule::ref);
      bilateral_filter(fast, in, p, Schedule::fast);
      EXPECT_TRUE(images_near(fast, ref, bilateral_tolerance(p)));
    }
  }
}

TEST(BilateralFilterFast, EqualsRefLoopWithTableWeightBitForBit) {
  // Interior runs, the sentinel for holes and the precombined spatial table must add exactly
  // bilateral_pixel's floats in its order: no tolerance at all against ref's loop with the table.
  for (size_t i = 0; i < frames().size(); ++i) {
    for (int radius : {1, 2, 3}) {
      SCOPED_TRACE(frame_name(i) + ", radius " + std::to_string(radius));
      const BilateralParams p{radius, 4.0f, 0.1f};
      Image<float> fast;
      bilateral_filter(fast, frames()[i].depth, p, Schedule::fast);
      EXPECT_TRUE(bitwise_equal(fast, ref_with_lut(frames()[i].depth, p)));
    }
  }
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
        Image<float> fast;
        bilateral_filter(fast, in, p, Schedule::fast);
        ASSERT_TRUE(bitwise_equal(fast, ref_with_lut(in, p)));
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

TEST(PreprocessFast, WholeChainStaysCloseToRef) {
  // All five kernels chained in fast, as the pipeline runs them, against ref's chain. The
  // bilateral difference (bilateral_tolerance) propagates: half_sample averages it (same bound)
  // but may flip its 3 e_delta test on a pixel sitting on the threshold (allowed: a tiny
  // fraction); a vertex d (x', y', 1) moves by |(x', y', 1)| <= 1.3 times the depth's change; a
  // normal, a cross product of neighbour differences ~1 cm long, by ~1e-3 at most.
  for (size_t i = 0; i < frames().size(); ++i) {
    SCOPED_TRACE(frame_name(i));
    const RefFrame& f = frames()[i];
    Image<float> depth, pyr[kLevels];
    Image<Vec3f> vertex[kLevels], normal[kLevels];
    mm2m_sample(depth, f.raw.depth, Mm2mParams{2, f.raw.units_per_metre}, Schedule::fast);
    bilateral_filter(pyr[0], depth, BilateralParams{}, Schedule::fast);
    for (int l = 1; l < kLevels; ++l) half_sample(pyr[l], pyr[l - 1], HalfSampleParams{}, Schedule::fast);
    const NearOptions rare{1e-3, 1e-3};
    const double tol = bilateral_tolerance(BilateralParams{});
    for (int l = 0; l < kLevels; ++l) {
      SCOPED_TRACE("level " + std::to_string(l));
      depth2vertex(vertex[l], pyr[l], f.K.level(l), Schedule::fast);
      vertex2normal(normal[l], vertex[l], Schedule::fast);
      EXPECT_TRUE(images_near(pyr[l], f.pyramid[l], tol, l == 0 ? NearOptions{} : rare));
      EXPECT_TRUE(images_near(vertex[l], f.vertex[l], 1.3 * tol, l == 0 ? NearOptions{} : rare));
      EXPECT_TRUE(images_near(normal[l], f.normal[l], 1e-3, rare));
    }
  }
}

}  // namespace
}  // namespace hf::test
