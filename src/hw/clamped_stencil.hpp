#pragma once
// A streaming N x N stencil whose neighbours are clamped at the image border, the way ref reads
// them (bilateral_filter, vertex2normal: in(clamp(x + i), clamp(y + j))). Built from the line
// buffer and the window (thesis section 3.2.3): one pixel in and, once the window has filled,
// one pixel out per cycle, in raster order.
//
// Clamping without branches in the stencil itself: the first row of an image is written into
// all N - 1 line-buffer rows (rows above the image repeat row 0), the first column into all N
// window columns (columns left of the image repeat column 0); after the last row and column the
// loop runs R = N / 2 more rows and columns feeding the last row and column again. So the loop
// runs (rows + R) x (cols + R) times and writes rows x cols outputs, output (x, y) leaving at
// iteration (x + R, y + R).
#include <hls_stream.h>

#include "hw/line_buffer.hpp"
#include "hw/window.hpp"

namespace hf {
namespace hw {

/// One pixel p into column x (< cols) of row y: the line buffer takes it (row 0 fills every
/// line-buffer row, so rows above the image repeat row 0) and the window shifts in the column
/// above it (column 0 fills every window column, so columns left of the image repeat column 0).
template <int N, int MAX_COLS, class PixT>
void clamped_window_push(LineBuffer<PixT, N - 1, MAX_COLS>& lines, Window<PixT, N, N>& win, const PixT& p, int x,
                         int y) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  PixT column[N];
  PixT above[N - 1];
  lines.get_column(above, x);
stencil_column:
  for (int k = 0; k < N - 1; ++k) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=N-1 max=N-1
#pragma HLS UNROLL
    // clang-format on
    column[k] = y == 0 ? p : above[k];
  }
  column[N - 1] = p;
  if (y == 0) {
    lines.fill_column(p, x);
  } else {
    lines.shift_pixels_up(x);
    lines.insert_bottom(p, x);
  }
  if (x == 0) {
    win.fill(column);
  } else {
    win.shift_pixels_left();
    win.insert_right_col(column);
  }
}

/// Right of the image the last column comes in again.
template <int N, class PixT>
void clamped_window_repeat_right(Window<PixT, N, N>& win) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  PixT column[N];
  win.get_right_col(column);
  win.shift_pixels_left();
  win.insert_right_col(column);
}

/// `convert` maps a stream element to the window's pixel type (e.g. float -> depth_t) as it
/// enters; `process` maps a full window to the output element. Both are inlined into the
/// pipelined loop. rows, cols >= 1.
template <int N, int MAX_ROWS, int MAX_COLS, class InT, class PixT, class OutT, class Convert, class Process>
void clamped_stencil(hls::stream<InT>& in, hls::stream<OutT>& out, int rows, int cols, const Convert& convert,
                     const Process& process) {
  static_assert(N >= 3 && N % 2 == 1, "clamped_stencil needs an odd window of at least 3");
  constexpr int R = N / 2;
  LineBuffer<PixT, N - 1, MAX_COLS> lines;
  Window<PixT, N, N> win;
stencil_rows:
  for (int y = 0; y < rows + R; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1+R max=MAX_ROWS+R
    // clang-format on
  stencil_cols:
    for (int x = 0; x < cols + R; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1+R max=MAX_COLS+R
#pragma HLS PIPELINE II=1
      // clang-format on
      if (x < cols) {
        // Below the image the bottom line-buffer row (the last image row) comes in again.
        const PixT p = y < rows ? PixT(convert(in.read())) : lines.getval(N - 2, x);
        clamped_window_push<N>(lines, win, p, x, y);
      } else {
        clamped_window_repeat_right(win);
      }
      if (y >= R && x >= R) out.write(process(win));
    }
  }
}

}  // namespace hw
}  // namespace hf
