// reduce (SLAMBench reduceKernel): over inliers (result 1): [0] sum e^2, [1..6] sum e J,
// [7..27] upper triangle of sum J^T J row-major; [28] inliers; [29] count of -4, [30] count of -5,
// [31] other failures (-1, -2, -3). Failed pixels contribute nothing else.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

Image<TrackData> random_track(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> err(-0.05f, 0.05f), jac(-3.0f, 3.0f);
  const int codes[] = {1, 1, 1, 1, -1, -2, -3, -4, -5};
  std::uniform_int_distribution<int> pick(0, 8);
  Image<TrackData> t(w, h);
  for (TrackData& d : t.data) {
    d.result = codes[pick(rng)];
    d.error = err(rng);  // failures carry garbage too: it must not be summed
    for (float& j : d.J) j = jac(rng);
  }
  return t;
}

/// Direct double sums, and the sums of |terms| that bound their rounding error.
void direct_sums(const Image<TrackData>& t, std::array<double, 32>& s, std::array<double, 32>& mag) {
  s.fill(0);
  mag.fill(0);
  for (const TrackData& d : t.data) {
    if (d.result < 1) {
      s[29] += d.result == -4;
      s[30] += d.result == -5;
      s[31] += d.result != -4 && d.result != -5;
      continue;
    }
    const double e = d.error;
    s[0] += e * e;
    mag[0] += e * e;
    for (int i = 0; i < 6; ++i) {
      s[1 + i] += e * d.J[i];
      mag[1 + i] += std::fabs(e * d.J[i]);
    }
    int k = 7;
    for (int r = 0; r < 6; ++r) {
      for (int c = r; c < 6; ++c, ++k) {
        s[k] += static_cast<double>(d.J[r]) * d.J[c];
        mag[k] += std::fabs(static_cast<double>(d.J[r]) * d.J[c]);
      }
    }
    s[28] += 1;
  }
}

void expect_sums(const ReduceSums& got, const Image<TrackData>& t, double rel_tol) {
  std::array<double, 32> s, mag;
  direct_sums(t, s, mag);
  for (int i = 0; i < 28; ++i) EXPECT_NEAR(got.v[i], s[i], rel_tol * (mag[i] + 1e-12)) << "sum " << i;
  for (int i = 28; i < 32; ++i) EXPECT_EQ(got.v[i], s[i]) << "count " << i;
  EXPECT_EQ(got.inliers(), s[28]);
  EXPECT_EQ(got.error_sq(), got.v[0]);
}

class Reduce : public ScheduleTest {};

TEST_P(Reduce, HandBuiltImageMatchesDirectSums) {
  const Image<TrackData> t = random_track(9, 7, 3u);
  ReduceSums got;
  reduce(got, t, GetParam());
  expect_sums(got, t, 1e-6);
}

TEST_P(Reduce, SingleInlierLayout) {
  // One inlier with J = (1..6), e = 0.5: pins the index of every product.
  Image<TrackData> t(3, 1);
  t(0, 0).result = -4;
  t(0, 0).error = 7;
  t(1, 0).result = 1;
  t(1, 0).error = 0.5f;
  for (int i = 0; i < 6; ++i) t(1, 0).J[i] = static_cast<float>(i + 1);
  t(2, 0).result = -2;
  ReduceSums got;
  reduce(got, t, GetParam());
  EXPECT_DOUBLE_EQ(got.v[0], 0.25);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(got.v[1 + i], 0.5 * (i + 1)) << "J^T e " << i;
  const double jtj[21] = {1, 2, 3, 4, 5, 6, 4, 6, 8, 10, 12, 9, 12, 15, 18, 16, 20, 24, 25, 30, 36};
  for (int k = 0; k < 21; ++k) EXPECT_DOUBLE_EQ(got.v[7 + k], jtj[k]) << "J^T J " << k;
  EXPECT_EQ(got.v[28], 1);
  EXPECT_EQ(got.v[29], 1);
  EXPECT_EQ(got.v[30], 0);
  EXPECT_EQ(got.v[31], 1);
}

TEST_P(Reduce, FullSizeImage) {
  const Image<TrackData> t = random_track(kW, kH, 11u);
  ReduceSums got;
  reduce(got, t, GetParam());
  expect_sums(got, t, 1e-5);
}

TEST_P(Reduce, OverwritesPreviousSums) {
  ReduceSums got;
  got.v.fill(123.0);
  Image<TrackData> t(2, 2);
  for (TrackData& d : t.data) d.result = -5;
  reduce(got, t, GetParam());
  for (int i = 0; i < 30; ++i) EXPECT_EQ(got.v[i], 0.0) << "sum " << i;
  EXPECT_EQ(got.v[30], 4.0);
  EXPECT_EQ(got.v[31], 0.0);
}

HF_INSTANTIATE_SCHEDULES(Reduce);

}  // namespace
}  // namespace hf::test
