// Vitis testbench of the block-level architecture's IP cores (arch_block_top.hpp): the IPs chained
// as the block design of src/fpga/arch/designs.cpp chains them (switches and broadcasters are
// plain copies here, the DMAs plain buffers), three levels of a synthetic sensor frame, every
// output compared bit for bit with the per-kernel stream designs fed by host-side packing. So the
// row-aware width converters are checked against the PS's packing, and the chain against the
// per-kernel schedule.
#include <cstdio>
#include <vector>

#include "fpga/arch/arch_block_top.hpp"
#include "../arch_hls/arch_reference_tb.hpp"

namespace {

template <class T>
void broadcast(hls::stream<T>& in, hls::stream<T>& a, hls::stream<T>& b) {
  while (!in.empty()) {
    const T v = in.read();
    a.write(v);
    b.write(v);
  }
}

template <class T>
std::vector<T> drain(hls::stream<T>& s) {
  std::vector<T> v;
  while (!s.empty()) v.push_back(s.read());
  return v;
}

template <int D>
int run() {
  using namespace arch_tb;
  using namespace hf::fpga;
  const std::vector<unsigned short> frame = sensor_frame();
  Level want;
  std::vector<ap_uint<128> > dram_depth;  // dma1 / dma2's buffer: the next level's input
  int rows = kRows, cols = kCols, bad = 0;
  for (int level = 0; level < 3; ++level) {
    const Level want_above = want;
    want = reference_level<D>(level, frame, want_above);
    Level got;
    hls::stream<float> s_depth, s_depth_dram, s_depth_next;
    if (level == 0) {
      const int in_words = (cols + 7) / 8, mm_words = (in_words * 4 + 3) / 4;
      got.rows = rows >> kRatioLog2;
      got.cols = cols >> kRatioLog2;
      hls::stream<ap_uint<128> > s_in, s_mm, s_mm_dram, s_mm_next;
      for (int y = 0; y < rows; ++y)
        for (int w = 0; w < in_words; ++w) {
          ap_uint<128> word = 0;
          for (int k = 0; k < 8; ++k) {
            const int x = 8 * w + k;
            hf::hw::set_lane<16>(word, k, ap_uint<16>(x < cols ? frame[y * cols + x] : 0));
          }
          s_in.write(word);
        }
      mm2m_sample_ip(s_in, s_mm, rows, in_words, kRatioLog2, kUnits);
      broadcast(s_mm, s_mm_dram, s_mm_next);
      const std::vector<ap_uint<128> > mm = drain(s_mm_dram);
      for (int y = 0; y < got.rows; ++y)
        for (int x = 0; x < got.cols; ++x) got.mm.push_back(hf::hw::get_float_lane(mm[y * mm_words + x / 4], x % 4));
      hls::stream<float> s_bf_in;
      dwc_unpack4_ip(s_mm_next, s_bf_in, got.rows, mm_words, got.cols);
      (D == 3 ? bilateral_filter_3x3_ip : bilateral_filter_5x5_ip)(s_bf_in, s_depth, got.rows, got.cols,
                                                                    kGaussianDelta, kEDelta);
    } else {
      const int words = (cols + 3) / 4;
      got.rows = rows / 2;
      got.cols = cols / 2;
      hls::stream<ap_uint<128> > s_in;
      hls::stream<ap_uint<64> > s_hs;
      for (size_t i = 0; i < dram_depth.size(); ++i) s_in.write(dram_depth[i]);
      half_sample_ip(s_in, s_hs, rows, words, kEDelta);
      dwc_unpack2_ip(s_hs, s_depth, got.rows, words, got.cols);
    }
    broadcast(s_depth, s_depth_dram, s_depth_next);
    hls::stream<ap_uint<128> > s_packed;
    dwc_pack4_ip(s_depth_dram, s_packed, got.rows, got.cols);
    dram_depth = drain(s_packed);
    const int pw = (got.cols + 3) / 4;
    for (int y = 0; y < got.rows; ++y)
      for (int x = 0; x < got.cols; ++x) got.depth.push_back(hf::hw::get_float_lane(dram_depth[y * pw + x / 4], x % 4));
    const float s = level_scale(level);
    hls::stream<ap_uint<128> > s_v, s_v_dram, s_v_next, s_n;
    depth2vertex_ip(s_depth_next, s_v, got.rows, got.cols, kFx / s, kFy / s, kCx / s, kCy / s);
    broadcast(s_v, s_v_dram, s_v_next);
    vertex2normal_ip(s_v_next, s_n, got.rows, got.cols);
    const std::vector<ap_uint<128> > v = drain(s_v_dram), n = drain(s_n);
    for (size_t i = 0; i < v.size(); ++i) got.vertex.push_back(hf::hw::unpack_point(v[i]));
    for (size_t i = 0; i < n.size(); ++i) got.normal.push_back(hf::hw::unpack_point(n[i]));
    bad += compare_level("block design", level, got, want);
    rows = got.rows;
    cols = got.cols;
  }
  std::printf("arch_block_tb %dx%d: %d mismatching pixels\n", D, D, bad);
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main() { return run<3>() | run<5>(); }
