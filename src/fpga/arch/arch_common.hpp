#pragma once
// Host-side (PS) helpers shared by the architectures' drivers: parameter checks, the level sizes,
// packing images into the word formats the DMAs move and back. Not synthesizable.
#include <cstddef>
#include <vector>

#include <ap_int.h>

#include "fpga/arch/architectures.hpp"
#include "hw/word_pack.hpp"

namespace hf::fpga::detail {

/// One level's sizes: its input (level 0 the sensor frame) and its output.
struct LevelSize {
  int in_rows = 0, in_cols = 0;
  int out_rows = 0, out_cols = 0;
  bool empty() const { return out_rows == 0 || out_cols == 0; }
};

/// log2 of mm2m's ratio (1, 2, 4, 8).
int ratio_log2(int ratio);
/// The levels' sizes for a raw frame (level l >= 1 takes level l - 1's output).
std::vector<LevelSize> level_sizes(const Image<uint16_t>& raw, const PreprocessParams& p);
/// What the designs support, as the per-kernel hw drivers check it; std::invalid_argument naming
/// the parameter (InputError for a malformed frame). hybrid_ports only for Arch::hybrid.
void check_params(const Image<uint16_t>& raw, const PreprocessParams& p, bool hybrid);
/// Every output to 0 x 0 (before a run: levels >= p.levels stay so).
void clear_outputs(SevenOutputs& out);
/// Every output of levels < sizes.size() to its level's size (what the per-kernel drivers leave
/// also for a level with no pixels, e.g. 0 x 120).
void shape_outputs(SevenOutputs& out, const std::vector<LevelSize>& sizes);
/// The level's depth output image: filtered (l = 0) or half[l - 1].
Image<float>& depth_of(SevenOutputs& out, int level);
const Image<float>& depth_of(const SevenOutputs& out, int level);

/// The sensor frame as W-bit words of W / 16 uint16, rows padded with zero pixels.
template <int W>
std::vector<ap_uint<W> > pack_sensor(const Image<uint16_t>& raw) {
  constexpr int lanes = W / 16;
  const int words = (raw.width + lanes - 1) / lanes;
  std::vector<ap_uint<W> > buf(static_cast<size_t>(raw.height) * words);
  for (int y = 0; y < raw.height; ++y)
    for (int w = 0; w < words; ++w) {
      ap_uint<W> word = 0;
      for (int k = lanes - 1; k >= 0; --k) {
        const int x = w * lanes + k;
        word = (word << 16) | ap_uint<W>(x < raw.width ? raw(x, y) : 0);
      }
      buf[static_cast<size_t>(y) * words + w] = word;
    }
  return buf;
}

/// A depth map as W-bit words of W / 32 floats, rows padded with zeros.
template <int W>
std::vector<ap_uint<W> > pack_depth(const Image<float>& d) {
  constexpr int lanes = W / 32;
  const int words = (d.width + lanes - 1) / lanes;
  std::vector<ap_uint<W> > buf(static_cast<size_t>(d.height) * words);
  for (int y = 0; y < d.height; ++y)
    for (int w = 0; w < words; ++w) {
      ap_uint<W> word = 0;
      for (int k = 0; k < lanes; ++k) {
        const int x = w * lanes + k;
        hw::set_float_lane(word, k, x < d.width ? d(x, y) : 0.0f);
      }
      buf[static_cast<size_t>(y) * words + w] = word;
    }
  return buf;
}

/// rows x cols floats from W-bit words of W / 32 floats, `words` words per row.
template <int W>
void unpack_depth(Image<float>& out, const std::vector<ap_uint<W> >& buf, int rows, int cols, int words) {
  constexpr int lanes = W / 32;
  out.resize(cols, rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      out(x, y) = hw::get_float_lane(buf[static_cast<size_t>(y) * words + x / lanes], x % lanes);
}

void unpack_points(Image<Vec3f>& out, const std::vector<ap_uint<128> >& buf, int rows, int cols);
std::vector<ap_uint<128> > pack_points(const Image<Vec3f>& v);

void run_coexistence(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p);
void run_block(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p);
/// hls (ports = 1) and hybrid (ports = 2 or 4).
void run_hls(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p, int ports);

}  // namespace hf::fpga::detail
