#pragma once
// Stream-image adapters: the read and write stages of a top's DATAFLOW region. An image in
// DRAM (an m_axi pointer, row-major, `cols` elements per row) becomes a pixel stream in raster
// order, and back. Runtime rows/cols, compile-time maxima for the trip counts.
#include <hls_stream.h>

namespace hf {
namespace hw {

/// Streams rows x cols elements of `mem` in raster order, one per cycle.
template <int MAX_ROWS, int MAX_COLS, class T>
void read_image(const T* mem, hls::stream<T>& out, int rows, int cols) {
read_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT max=MAX_ROWS
    // clang-format on
  read_cols:
    for (int x = 0; x < cols; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      out.write(mem[y * cols + x]);
    }
  }
}

/// Writes rows x cols elements from `in` to `mem` in raster order, one per cycle.
template <int MAX_ROWS, int MAX_COLS, class T>
void write_image(hls::stream<T>& in, T* mem, int rows, int cols) {
write_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT max=MAX_ROWS
    // clang-format on
  write_cols:
    for (int x = 0; x < cols; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      mem[y * cols + x] = in.read();
    }
  }
}

}  // namespace hw
}  // namespace hf
