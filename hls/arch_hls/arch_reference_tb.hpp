// Shared by the architectures' Vitis testbenches (hls/arch_*/*_tb.cpp): a small synthetic sensor
// frame and the reference, the per-kernel stream designs (src/kernels/<kernel>/<kernel>_hw.hpp)
// chained level by level as the per-kernel hw schedule runs them, with the PS's packing done here
// in plain C++. C++14, host code.
#pragma once
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <ap_int.h>
#include <hls_stream.h>

#include "hw/word_pack.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw.hpp"
#include "kernels/depth2vertex/depth2vertex_hw.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"

namespace arch_tb {

const int kRows = 74, kCols = 100;  ///< odd word counts: 100 = 12.5 words of 8, 25 of 4
const int kRatioLog2 = 1;           ///< ratio 2: 50x37, 25x18, 12x9
const float kUnits = 1000.0f, kGaussianDelta = 4.0f, kEDelta = 0.1f;
const float kFx = 262.5f, kFy = 262.5f, kCx = 49.5f, kCy = 36.5f;  ///< level 0 (compute size)

/// A tilted plane in mm with a step (a depth edge for both stencils), ripples and holes.
inline std::vector<unsigned short> sensor_frame() {
  std::vector<unsigned short> f(kRows * kCols);
  for (int y = 0; y < kRows; ++y)
    for (int x = 0; x < kCols; ++x) {
      double mm = 1200.0 + 9.0 * x + 4.0 * y + 25.0 * std::sin(0.3 * x) * std::cos(0.2 * y);
      if (x > 60 && y > 30) mm += 700.0;
      const bool hole = (x * 13 + y * 7) % 41 == 0 || (x > 20 && x < 26 && y > 10 && y < 14);
      f[y * kCols + x] = hole ? 0 : static_cast<unsigned short>(mm);
    }
  return f;
}

/// One level's outputs as plain arrays.
struct Level {
  int rows = 0, cols = 0;
  std::vector<float> mm;  ///< level 0 only
  std::vector<float> depth;
  std::vector<hf::Vec3f> vertex, normal;
};

inline float level_scale(int level) { return static_cast<float>(1 << level); }

/// The per-kernel designs on level `level` (0: from the sensor frame; else from `above.depth`).
template <int D>
Level reference_level(int level, const std::vector<unsigned short>& frame, const Level& above) {
  using namespace hf::hw;
  Level o;
  if (level == 0) {
    const int in_words = mm2m_in_words(kCols), out_words = mm2m_out_words(in_words, kRatioLog2);
    o.rows = kRows >> kRatioLog2;
    o.cols = kCols >> kRatioLog2;
    hls::stream<ap_uint<128> > s_raw, s_mm;
    for (int y = 0; y < kRows; ++y)
      for (int w = 0; w < in_words; ++w) {
        ap_uint<128> word = 0;
        for (int k = 0; k < 8; ++k) {
          const int x = 8 * w + k;
          set_lane<16>(word, k, ap_uint<16>(x < kCols ? frame[y * kCols + x] : 0));
        }
        s_raw.write(word);
      }
    mm2m_sample_hw<480, 80>(s_raw, s_mm, kRows, in_words, kRatioLog2, kUnits);
    hls::stream<float> s_bf_in, s_bf;
    for (int y = 0; y < o.rows; ++y)
      for (int w = 0; w < out_words; ++w) {
        const ap_uint<128> word = s_mm.read();
        for (int k = 0; k < 4; ++k)
          if (4 * w + k < o.cols) o.mm.push_back(get_float_lane(word, k));
      }
    for (float d : o.mm) s_bf_in.write(d);
    bilateral_filter_hw<D, true, 480, 640>(s_bf_in, s_bf, o.rows, o.cols, kGaussianDelta, kEDelta);
    for (int i = 0; i < o.rows * o.cols; ++i) o.depth.push_back(s_bf.read());
  } else {
    const int words = half_sample_words(above.cols);
    o.rows = above.rows / 2;
    o.cols = above.cols / 2;
    hls::stream<ap_uint<128> > s_in;
    hls::stream<ap_uint<64> > s_hs;
    for (int y = 0; y < above.rows; ++y)
      for (int w = 0; w < words; ++w) {
        ap_uint<128> word = 0;
        for (int k = 0; k < 4; ++k) {
          const int x = 4 * w + k;
          set_float_lane(word, k, x < above.cols ? above.depth[y * above.cols + x] : 0.0f);
        }
        s_in.write(word);
      }
    half_sample_hw<480, 160>(s_in, s_hs, above.rows, words, kEDelta);
    for (int y = 0; y < o.rows; ++y)
      for (int w = 0; w < words; ++w) {
        const ap_uint<64> word = s_hs.read();
        for (int k = 0; k < 2; ++k)
          if (2 * w + k < o.cols) o.depth.push_back(get_float_lane(word, k));
      }
  }
  const float s = level_scale(level);
  hls::stream<float> s_d;
  hls::stream<ap_uint<128> > s_v, s_v2, s_n;
  for (float d : o.depth) s_d.write(d);
  depth2vertex_hw<480, 640>(s_d, s_v, o.rows, o.cols, kFx / s, kFy / s, kCx / s, kCy / s);
  for (int i = 0; i < o.rows * o.cols; ++i) {
    const ap_uint<128> w = s_v.read();
    o.vertex.push_back(unpack_point(w));
    s_v2.write(w);
  }
  vertex2normal_hw<480, 640>(s_v2, s_n, o.rows, o.cols);
  for (int i = 0; i < o.rows * o.cols; ++i) o.normal.push_back(unpack_point(s_n.read()));
  return o;
}

inline bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(const hf::Vec3f& a, const hf::Vec3f& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Counts (and prints the first few) bitwise differences of `got` against `want`.
inline int compare_level(const char* what, int level, const Level& got, const Level& want) {
  if (got.rows != want.rows || got.cols != want.cols || got.depth.size() != want.depth.size() ||
      got.vertex.size() != want.vertex.size() || got.normal.size() != want.normal.size() ||
      got.mm.size() != want.mm.size()) {
    std::printf("%s level %d: size mismatch\n", what, level);
    return 1 << 20;
  }
  int bad = 0;
  for (size_t i = 0; i < want.depth.size(); ++i) {
    const bool ok = same_bits(got.depth[i], want.depth[i]) && same_bits(got.vertex[i], want.vertex[i]) &&
                    same_bits(got.normal[i], want.normal[i]) && (want.mm.empty() || same_bits(got.mm[i], want.mm[i]));
    if (!ok && bad++ < 5)
      std::printf("%s level %d: pixel %d differs (depth %g vs %g)\n", what, level, static_cast<int>(i), got.depth[i],
                  want.depth[i]);
  }
  return bad;
}

/// Pixels with a valid normal in the level (the frame must exercise the stencils, not only holes).
inline int valid_normals(const Level& l) {
  int n = 0;
  for (const hf::Vec3f& v : l.normal) n += v.x != hf::hw::kHwInvalidNormal;
  return n;
}

/// The next level's input as the PS packs it for the HLS-level / hybrid tops: 2 floats per 64-bit word.
inline std::vector<ap_uint<64> > pack_input(int level, const std::vector<unsigned short>& frame, const Level& above) {
  std::vector<ap_uint<64> > in;
  if (level == 0) {
    for (int y = 0; y < kRows; ++y)
      for (int w = 0; w < (kCols + 3) / 4; ++w) {
        ap_uint<64> word = 0;
        for (int k = 0; k < 4; ++k) {
          const int x = 4 * w + k;
          hf::hw::set_lane<16>(word, k, ap_uint<16>(x < kCols ? frame[y * kCols + x] : 0));
        }
        in.push_back(word);
      }
  } else {
    for (int y = 0; y < above.rows; ++y)
      for (int w = 0; w < (above.cols + 1) / 2; ++w) {
        ap_uint<64> word = 0;
        for (int k = 0; k < 2; ++k) {
          const int x = 2 * w + k;
          hf::hw::set_float_lane(word, k, x < above.cols ? above.depth[y * above.cols + x] : 0.0f);
        }
        in.push_back(word);
      }
  }
  return in;
}

}  // namespace arch_tb
