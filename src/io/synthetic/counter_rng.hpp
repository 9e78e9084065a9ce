#pragma once
// Counter-based random numbers: every random value is a hash of (seed, frame, pixel, stream),
// so a frame's noise does not depend on which thread renders which row, or in what order.
#include <cmath>
#include <cstdint>

namespace hf::io::synth {

/// SplitMix64 output function (Steele, Lea & Flood 2014): a bijective, well-mixing 64-bit hash.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// Key of one frame's noise: mix64(mix64(seed) ^ frame).
inline uint64_t frame_key(uint64_t seed, uint64_t frame) { return mix64(mix64(seed) ^ frame); }
/// Key of one pixel of that frame: mix64(frame_key ^ pixel).
inline uint64_t pixel_key(uint64_t frame_key, uint64_t pixel) { return mix64(frame_key ^ pixel); }
/// The `stream`-th random word of a pixel: mix64(pixel_key ^ stream).
inline uint64_t stream_word(uint64_t pixel_key, uint64_t stream) { return mix64(pixel_key ^ stream); }

/// The `stream`-th random word of one pixel of one frame: mix64 chained over the key parts.
inline uint64_t counter_hash(uint64_t seed, uint64_t frame, uint64_t pixel, uint64_t stream) {
  return stream_word(pixel_key(frame_key(seed, frame), pixel), stream);
}

/// Uniform in [0, 1) from the top 53 bits.
inline double unit_uniform(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

/// Uniform in [0, 1) with 24-bit resolution, for single-precision uses.
inline float unit_uniform_f(uint64_t h) { return static_cast<float>(h >> 40) * 0x1.0p-24f; }

/// Standard normal from two words by Box-Muller: sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1]
/// (single precision; the tails are cut at 5.8 sigma by the 24-bit u1).
inline float standard_normal(uint64_t h1, uint64_t h2) {
  const float u1 = 1.0f - unit_uniform_f(h1);
  const float u2 = unit_uniform_f(h2);
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(6.28318530718f * u2);
}

/// A sequential generator for non-pixel uses (surface sampling): SplitMix64 over a counter.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(mix64(seed)) {}
  uint64_t next() { return mix64(state_++); }
  double uniform() { return unit_uniform(next()); }

 private:
  uint64_t state_;
};

}  // namespace hf::io::synth
