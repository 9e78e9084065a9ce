#pragma once
// The block-level dataflow architecture's HLS IP cores (thesis section 5.4.3, figure 5.12): each
// kernel's own stream design (src/kernels/<kernel>/<kernel>_hw.hpp) behind AXI-Stream ports
// (INTERFACE axis pragmas) and AXI-Lite scalars, so the Vivado block design
// (block_design.hpp) chains them with stream switches, broadcasts and one-way DMAs. Plus the
// three width converters the chain needs between the kernels' word formats, row-aware (they drop or
// add the zero padding that fills each row to whole words), which is what makes them HLS blocks
// rather than Vivado's AXI4-Stream Data Width Converter (identical to it when a row is whole words,
// as at 320, 160 and 80 columns).
#include <ap_int.h>
#include <hls_stream.h>

namespace hf {
namespace fpga {

constexpr int kBlockMaxRows = 480, kBlockMaxCols = 640;  ///< the per-kernel designs' maxima
constexpr int kBlockMaxWords8 = kBlockMaxCols / 8;       ///< 128-bit words of 8 uint16 per row
constexpr int kBlockMaxWords4 = kBlockMaxCols / 4;       ///< 128-bit words of 4 floats per row

// ---- the kernels (ports and scalars as their m_axi tops in src/kernels/<kernel>/<kernel>_top.hpp) ----------

/// 128-bit words of 8 uint16 in, 128-bit words of 4 floats out (mm2m_sample_hw.hpp).
void mm2m_sample_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int in_rows, int in_words,
                    int ratio_log2, float units_per_metre);
/// float in, float out; piecewise-linear range weight (bilateral_filter_hw.hpp), 3x3 or 5x5.
void bilateral_filter_3x3_ip(hls::stream<float>& in, hls::stream<float>& out, int rows, int cols, float gaussian_delta,
                             float e_delta_m);
void bilateral_filter_5x5_ip(hls::stream<float>& in, hls::stream<float>& out, int rows, int cols, float gaussian_delta,
                             float e_delta_m);
/// 128-bit words of 4 floats in, 64-bit words of 2 floats out (half_sample_hw.hpp).
void half_sample_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<64> >& out, int in_rows, int in_words,
                    float e_delta_m);
/// float in, 128-bit points out (depth2vertex_hw.hpp).
void depth2vertex_ip(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols, float fx, float fy,
                     float cx, float cy);
/// 128-bit points in and out (vertex2normal_hw.hpp).
void vertex2normal_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int rows, int cols);

// ---- row-aware width converters ----------------------------------------------------------------

/// 128 -> 32: rows of `words` 4-float words in, the first `cols` floats of each row out.
void dwc_unpack4_ip(hls::stream<ap_uint<128> >& in, hls::stream<float>& out, int rows, int words, int cols);
/// 64 -> 32: rows of `words` 2-float words in, the first `cols` floats of each row out.
void dwc_unpack2_ip(hls::stream<ap_uint<64> >& in, hls::stream<float>& out, int rows, int words, int cols);
/// 32 -> 128: rows of `cols` floats in, rows of ceil(cols / 4) 4-float words out (zero padded):
/// the layout half_sample reads, so the DRAM buffer a DMA writes is the next level's input.
void dwc_pack4_ip(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols);

}  // namespace fpga
}  // namespace hf
