#pragma once
// Line buffer of a streaming stencil (thesis section 3.2.3, figure 3.15; Vitis Vision
// xf::cv::LineBuffer): ROWS full image rows of up to MAX_COLS elements, the newest row at the
// bottom (row ROWS - 1). Each cycle a stencil touches one column: it reads that column's ROWS
// values, moves them up one row and puts the new pixel at the bottom, so after a full image row
// every row has moved up by one. Partitioned by rows: the ROWS reads and writes of one column
// hit ROWS different memories, which is what lets the pixel loop run at II=1.
//
// Plain C++ (no ap_ types), so it is unit-tested and reused with any element type.

namespace hf {
namespace hw {

template <class T, int ROWS, int MAX_COLS>
class LineBuffer {
  static_assert(ROWS >= 1 && MAX_COLS >= 1, "LineBuffer needs at least one row and column");

 public:
  static constexpr int kRows = ROWS;
  static constexpr int kMaxCols = MAX_COLS;

  LineBuffer() {
    // clang-format off
#pragma HLS ARRAY_PARTITION variable=val complete dim=1
    // clang-format on
  }

  /// Column `col` moves up one row: row r takes row r + 1's value; the bottom row keeps its own.
  void shift_pixels_up(int col) {
  lb_shift_up:
    for (int r = 0; r + 1 < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS-1 max=ROWS-1
#pragma HLS UNROLL
      // clang-format on
      val[r][col] = val[r + 1][col];
    }
  }

  /// The bottom row of column `col` becomes v.
  void insert_bottom(const T& v, int col) { val[ROWS - 1][col] = v; }

  /// Every row of column `col` becomes v: the first image row replicated upwards, which is how a
  /// stencil clamps its rows at the top border.
  void fill_column(const T& v, int col) {
  lb_fill:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
      val[r][col] = v;
    }
  }

  /// The ROWS values of column `col`, top (oldest row) first.
  void get_column(T (&out)[ROWS], int col) const {
  lb_get_col:
    for (int r = 0; r < ROWS; ++r) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=ROWS max=ROWS
#pragma HLS UNROLL
      // clang-format on
      out[r] = val[r][col];
    }
  }

  const T& getval(int row, int col) const { return val[row][col]; }
  void setval(const T& v, int row, int col) { val[row][col] = v; }

  T val[ROWS][MAX_COLS];
};

}  // namespace hw
}  // namespace hf
