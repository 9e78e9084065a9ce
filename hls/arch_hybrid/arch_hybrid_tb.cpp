// Vitis testbench of the hybrid tops (arch_hybrid2_top, arch_hybrid4_top and their 5x5 variants):
// as hls/arch_hls/arch_hls_tb.cpp, with the element's lanes collected from 2 x 128-bit or 4 x
// 64-bit output streams.
#include <cstdio>
#include <vector>

#include "fpga/arch/arch_hybrid_top.hpp"
#include "../arch_hls/arch_reference_tb.hpp"

namespace {

/// The top's outputs of one level as the PS sees them: 8 float lanes per element.
struct Lanes {
  std::vector<float> v;
  float at(int i, int k) const { return v[8 * i + k]; }
};

template <int D, int PORTS>
Lanes call(int level, hls::stream<ap_uint<64> >& in, int in_rows, int in_cols, int n) {
  using namespace arch_tb;
  const float s = level_scale(level);
  Lanes l;
  if (PORTS == 2) {
    hls::stream<ap_uint<128> > o0, o1;
    (D == 3 ? hf::fpga::arch_hybrid2_top : hf::fpga::arch_hybrid2_5x5_top)(
        in, o0, o1, level, in_rows, in_cols, kRatioLog2, kUnits, kGaussianDelta, kEDelta, kEDelta, kFx / s, kFy / s,
        kCx / s, kCy / s);
    for (int i = 0; i < n; ++i) {
      const ap_uint<128> a = o0.read(), b = o1.read();
      for (int k = 0; k < 4; ++k) l.v.push_back(hf::hw::get_float_lane(a, k));
      for (int k = 0; k < 4; ++k) l.v.push_back(hf::hw::get_float_lane(b, k));
    }
    if (!o0.empty() || !o1.empty()) l.v.clear();
  } else {
    hls::stream<ap_uint<64> > o[4];
    (D == 3 ? hf::fpga::arch_hybrid4_top : hf::fpga::arch_hybrid4_5x5_top)(
        in, o[0], o[1], o[2], o[3], level, in_rows, in_cols, kRatioLog2, kUnits, kGaussianDelta, kEDelta, kEDelta,
        kFx / s, kFy / s, kCx / s, kCy / s);
    for (int i = 0; i < n; ++i)
      for (int p = 0; p < 4; ++p) {
        const ap_uint<64> w = o[p].read();
        l.v.push_back(hf::hw::get_float_lane(w, 0));
        l.v.push_back(hf::hw::get_float_lane(w, 1));
      }
    for (int p = 0; p < 4; ++p)
      if (!o[p].empty()) l.v.clear();
  }
  return l;
}

template <int D, int PORTS>
int run() {
  using namespace arch_tb;
  const std::vector<unsigned short> frame = sensor_frame();
  Level want, got;
  int bad = 0;
  for (int level = 0; level < 3; ++level) {
    const Level want_above = want, got_above = got;
    want = reference_level<D>(level, frame, want_above);
    const std::vector<ap_uint<64> > words = pack_input(level, frame, got_above);
    hls::stream<ap_uint<64> > in;
    for (size_t i = 0; i < words.size(); ++i) in.write(words[i]);
    const int in_rows = level == 0 ? kRows : got_above.rows, in_cols = level == 0 ? kCols : got_above.cols;
    got = Level();
    got.rows = level == 0 ? in_rows >> kRatioLog2 : in_rows / 2;
    got.cols = level == 0 ? in_cols >> kRatioLog2 : in_cols / 2;
    const int n = got.rows * got.cols;
    const Lanes l = call<D, PORTS>(level, in, in_rows, in_cols, n);
    if (static_cast<int>(l.v.size()) != 8 * n || !in.empty()) {
      std::printf("level %d: streams not drained\n", level);
      return 1;
    }
    for (int i = 0; i < n; ++i) {
      if (level == 0) got.mm.push_back(l.at(i, 0));
      got.depth.push_back(l.at(i, 1));
      got.vertex.push_back(hf::Vec3f{l.at(i, 2), l.at(i, 3), l.at(i, 4)});
      got.normal.push_back(hf::Vec3f{l.at(i, 5), l.at(i, 6), l.at(i, 7)});
    }
    bad += compare_level(PORTS == 2 ? "arch_hybrid2" : "arch_hybrid4", level, got, want);
  }
  std::printf("arch_hybrid_tb %dx%d, %d ports: %d mismatching pixels\n", D, D, PORTS, bad);
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main() { return run<3, 2>() | run<3, 4>() | run<5, 2>() | run<5, 4>(); }
