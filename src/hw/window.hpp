#pragma once
// Sliding window of a streaming stencil (thesis section 3.2.3, figure 3.15; Vitis Vision
// xf::cv::Window): ROWS x COLS registers holding the neighbourhood of the pixel being computed.
// Each cycle it shifts one column left and takes a new rightmost column (from the line buffer
// plus the incoming pixel). Fully partitioned: the processing function reads all ROWS x COLS
// values in the same cycle.
//
// Plain C++ (no ap_ types), so it is unit-tested and reused with any element type.

namespace hf {
namespace hw {

template <class T, int ROWS, int COLS>
class Window {
  static_assert(ROWS >= 1 && COLS >= 1, "Window needs at least one row and column");

 public:
  static constexpr int kRows = ROWS;
  static constexpr int kCols = COLS;

  Window() {
    // clang-format off
#pragma HLS ARRAY_PARTITION variable=val complete dim=0
    // clang-format on
  }

  /// Every column moves one to the left; the leftmost is dropped, the rightmost keeps its values
  /// until insert_right_col overwrites it.
  void shift_pixels_left() {
  win_shift_rows:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
    win_shift_cols:
      for (int c = 0; c + 1 < COLS; ++c) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=COLS-1 max=COLS-1
#pragma HLS UNROLL
        // clang-format on
        val[r][c] = val[r][c + 1];
      }
    }
  }

  /// The rightmost column becomes `col` (top first).
  void insert_right_col(const T (&col)[ROWS]) {
  win_insert:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
      val[r][COLS - 1] = col[r];
    }
  }

  /// Every column becomes `col`: the first image column replicated leftwards, which is how a
  /// stencil clamps its columns at the left border.
  void fill(const T (&col)[ROWS]) {
  win_fill_rows:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
    win_fill_cols:
      for (int c = 0; c < COLS; ++c) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=COLS max=COLS
#pragma HLS UNROLL
        // clang-format on
        val[r][c] = col[r];
      }
    }
  }

  /// The rightmost column (top first): what a stencil repeats past the right border.
  void get_right_col(T (&out)[ROWS]) const {
  win_get_right:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
      out[r] = val[r][COLS - 1];
    }
  }

  const T& getval(int row, int col) const { return val[row][col]; }
  void setval(const T& v, int row, int col) { val[row][col] = v; }

  T val[ROWS][COLS];
};

}  // namespace hw
}  // namespace hf
