// The stencil building blocks (src/hw/line_buffer.hpp, window.hpp, clamped_stencil.hpp): each
// operation on its own, then the clamped stencil against a direct clamped read of the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "hw/clamped_stencil.hpp"
#include "hw/line_buffer.hpp"
#include "hw/window.hpp"

namespace hf::hw {
namespace {

TEST(LineBuffer, ShiftUpMovesOneColumnAndInsertsAtTheBottom) {
  LineBuffer<int, 3, 4> lb;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) lb.setval(10 * r + c, r, c);
  lb.shift_pixels_up(2);
  lb.insert_bottom(99, 2);
  for (int c = 0; c < 4; ++c) {
    if (c == 2) continue;
    for (int r = 0; r < 3; ++r) EXPECT_EQ(lb.getval(r, c), 10 * r + c) << "untouched column " << c;
  }
  EXPECT_EQ(lb.getval(0, 2), 12);
  EXPECT_EQ(lb.getval(1, 2), 22);
  EXPECT_EQ(lb.getval(2, 2), 99);
  int col[3];
  lb.get_column(col, 2);
  EXPECT_EQ(col[0], 12);
  EXPECT_EQ(col[1], 22);
  EXPECT_EQ(col[2], 99);
  lb.fill_column(7, 0);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(lb.getval(r, 0), 7);
}

TEST(LineBuffer, OneRowBufferKeepsThePreviousRow) {
  LineBuffer<float, 1, 8> lb;
  for (int c = 0; c < 8; ++c) lb.insert_bottom(float(c), c);
  lb.shift_pixels_up(3);  // a single row: nothing moves
  EXPECT_EQ(lb.getval(0, 3), 3.0f);
}

TEST(Window, ShiftLeftAndInsertRightColumn) {
  Window<int, 3, 3> w;
  const int c0[3] = {1, 2, 3};
  w.fill(c0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(w.getval(r, c), c0[r]);
  const int c1[3] = {4, 5, 6};
  w.shift_pixels_left();
  w.insert_right_col(c1);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(w.getval(r, 0), c0[r]);
    EXPECT_EQ(w.getval(r, 1), c0[r]);
    EXPECT_EQ(w.getval(r, 2), c1[r]);
  }
  int right[3];
  w.get_right_col(right);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(right[r], c1[r]);
}

/// Encodes the whole window so any misplaced neighbour shows: a polynomial in the pixel values.
template <int N>
struct WindowHash {
  long long operator()(const Window<int, N, N>& w) const {
    long long h = 0;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) h = h * 131 + w.getval(r, c);
    return h;
  }
};

template <int N>
void check_clamped_stencil(int rows, int cols) {
  constexpr int R = N / 2;
  std::vector<int> img(static_cast<size_t>(rows) * cols);
  for (size_t i = 0; i < img.size(); ++i) img[i] = static_cast<int>((i * 37 + 11) % 97);
  hls::stream<int> in;
  hls::stream<long long> out;
  for (int v : img) in.write(v);
  clamped_stencil<N, 64, 64, int, int, long long>(
      in, out, rows, cols, [](int v) { return v; }, WindowHash<N>());
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      long long h = 0;
      for (int j = -R; j <= R; ++j)
        for (int i = -R; i <= R; ++i)
          h = h * 131 + img[static_cast<size_t>(std::clamp(y + j, 0, rows - 1)) * cols + std::clamp(x + i, 0, cols - 1)];
      ASSERT_FALSE(out.empty()) << "output ended early at (" << x << ", " << y << ")";
      ASSERT_EQ(out.read(), h) << N << "x" << N << " window at (" << x << ", " << y << ") of " << cols << "x" << rows;
    }
  EXPECT_TRUE(out.empty()) << "more outputs than pixels";
  EXPECT_TRUE(in.empty()) << "input not fully read";
}

TEST(ClampedStencil, MatchesDirectClampedReads) {
  for (int rows : {1, 2, 3, 7})
    for (int cols : {1, 2, 5, 9}) {
      check_clamped_stencil<3>(rows, cols);
      check_clamped_stencil<5>(rows, cols);
    }
}

}  // namespace
}  // namespace hf::hw
