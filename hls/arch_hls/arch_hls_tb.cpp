// Vitis testbench of arch_hls_top / arch_hls_5x5_top (csim_design / cosim_design): a synthetic
// sensor frame with holes and a depth edge, three levels through the HLS-level dataflow top, each
// output (mm, bf / hs, vertex, normal, de-interleaved from the 256-bit elements) compared bit for
// bit with the per-kernel stream designs chained as the per-kernel hw schedule runs them.
#include <cstdio>
#include <vector>

#include "fpga/arch/arch_hls_top.hpp"
#include "../arch_hls/arch_reference_tb.hpp"

namespace {

template <int D>
int run(void (*top)(hls::stream<ap_uint<64> >&, hls::stream<hf::fpga::ArchElem>&, int, int, int, int, float, float,
                    float, float, float, float, float, float)) {
  using namespace arch_tb;
  const std::vector<unsigned short> frame = sensor_frame();
  Level want, got;
  int bad = 0, valid = 0;
  for (int level = 0; level < 3; ++level) {
    const Level want_above = want, got_above = got;
    want = reference_level<D>(level, frame, want_above);
    const std::vector<ap_uint<64> > words = pack_input(level, frame, got_above);
    hls::stream<ap_uint<64> > in;
    hls::stream<hf::fpga::ArchElem> out;
    for (size_t i = 0; i < words.size(); ++i) in.write(words[i]);
    const int in_rows = level == 0 ? kRows : got_above.rows, in_cols = level == 0 ? kCols : got_above.cols;
    const float s = level_scale(level);
    top(in, out, level, in_rows, in_cols, kRatioLog2, kUnits, kGaussianDelta, kEDelta, kEDelta, kFx / s, kFy / s,
        kCx / s, kCy / s);
    got = Level();
    got.rows = level == 0 ? in_rows >> kRatioLog2 : in_rows / 2;
    got.cols = level == 0 ? in_cols >> kRatioLog2 : in_cols / 2;
    for (int i = 0; i < got.rows * got.cols; ++i) {
      const hf::fpga::ArchElem e = out.read();
      if (level == 0) got.mm.push_back(e.mm);
      got.depth.push_back(e.bf);
      got.vertex.push_back(e.dv);
      got.normal.push_back(e.vn);
    }
    if (!in.empty() || !out.empty()) {
      std::printf("level %d: streams not drained\n", level);
      ++bad;
    }
    bad += compare_level(D == 3 ? "arch_hls_top" : "arch_hls_5x5_top", level, got, want);
    valid += valid_normals(want);
  }
  std::printf("arch_hls_tb %dx%d: %d mismatching pixels, %d valid normals\n", D, D, bad, valid);
  return bad == 0 && valid > 1000 ? 0 : 1;
}

}  // namespace

int main() {
  const int a = run<3>(hf::fpga::arch_hls_top);
  const int b = run<5>(hf::fpga::arch_hls_5x5_top);
  return a | b;
}
