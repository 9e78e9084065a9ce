#pragma once
// Lanes of wide stream words: the AXI streams carry several pixels per beat (thesis 4.1.1: 128-bit
// words of 8 x uint16 or 4 x float; 4.1.4: a 96-bit point padded to 128 bits). A float travels as
// its IEEE-754 bit pattern, so packing and unpacking are exact.
#include <ap_int.h>

#include "hlsfusion/vec.hpp"

namespace hf {
namespace hw {

/// The IEEE-754 bits of f (a union: the idiom HLS synthesizes to plain wires).
inline ap_uint<32> float_to_bits(float f) {
  union {
    float f;
    unsigned int u;
  } c;
  c.f = f;
  return ap_uint<32>(c.u);
}

inline float bits_to_float(const ap_uint<32>& b) {
  union {
    float f;
    unsigned int u;
  } c;
  c.u = b.to_uint();
  return c.f;
}

/// Lane `lane` (LANE_BITS wide, lane 0 in the low bits) of a W-bit word.
/// (A shift and a truncation: the same wires as a part-select, and far cheaper in C-simulation.)
template <int LANE_BITS, int W>
inline ap_uint<LANE_BITS> get_lane(const ap_uint<W>& word, int lane) {
  return ap_uint<LANE_BITS>(word >> (LANE_BITS * lane));
}

template <int LANE_BITS, int W>
inline void set_lane(ap_uint<W>& word, int lane, const ap_uint<LANE_BITS>& v) {
  word.range(LANE_BITS * lane + LANE_BITS - 1, LANE_BITS * lane) = v;
}

template <int W>
inline float get_float_lane(const ap_uint<W>& word, int lane) {
  return bits_to_float(get_lane<32>(word, lane));
}

template <int W>
inline void set_float_lane(ap_uint<W>& word, int lane, float f) {
  set_lane<32>(word, lane, float_to_bits(f));
}

/// A point (x, y, z) as a 128-bit word: three float lanes and a zero pad lane (AXI DMAs move
/// power-of-two widths only, thesis 4.1.4).
inline ap_uint<128> pack_point(const Vec3f& p) {
  ap_uint<128> w = float_to_bits(p.z);
  w = (w << 32) | ap_uint<128>(float_to_bits(p.y));
  w = (w << 32) | ap_uint<128>(float_to_bits(p.x));
  return w;
}

inline Vec3f unpack_point(const ap_uint<128>& w) {
  return Vec3f{get_float_lane(w, 0), get_float_lane(w, 1), get_float_lane(w, 2)};
}

}  // namespace hw
}  // namespace hf
