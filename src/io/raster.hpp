#pragma once
// Tiny RGB raster drawing for the plots: clipped thick lines, dashes, discs, rectangles and a
// built-in 5x7 bitmap font. Private to src/io; every call clips to the image, so callers may pass
// any coordinates.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include "io/png.hpp"

namespace hf::io::raster {

inline void put(Image<Rgb8>& img, int x, int y, Rgb8 c) {
  if (x >= 0 && y >= 0 && x < img.width && y < img.height) img(x, y) = c;
}

/// Filled axis-aligned rectangle [x0, x1] x [y0, y1] (inclusive).
inline void fill_rect(Image<Rgb8>& img, int x0, int y0, int x1, int y1, Rgb8 c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width - 1);
  y1 = std::min(y1, img.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) img(x, y) = c;
}

/// Rectangle outline, one pixel wide.
inline void rect(Image<Rgb8>& img, int x0, int y0, int x1, int y1, Rgb8 c) {
  fill_rect(img, x0, y0, x1, y0, c);
  fill_rect(img, x0, y1, x1, y1, c);
  fill_rect(img, x0, y0, x0, y1, c);
  fill_rect(img, x1, y0, x1, y1, c);
}

/// Disc of radius r (pixels) centred at (cx, cy); pixel centres at integer coordinates.
inline void fill_circle(Image<Rgb8>& img, double cx, double cy, double r, Rgb8 c) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !(r >= 0)) return;
  const int x0 = static_cast<int>(std::floor(std::max(cx - r, -1.0)));
  const int x1 = static_cast<int>(std::ceil(std::min(cx + r, static_cast<double>(img.width))));
  const int y0 = static_cast<int>(std::floor(std::max(cy - r, -1.0)));
  const int y1 = static_cast<int>(std::ceil(std::min(cy + r, static_cast<double>(img.height))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r + 0.25) put(img, x, y, c);
}

/// Liang-Barsky clip of the segment to [lo_x, hi_x] x [lo_y, hi_y]; false if nothing is left.
inline bool clip_segment(double& x0, double& y0, double& x1, double& y1, double lo_x, double lo_y, double hi_x,
                         double hi_y) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - lo_x, hi_x - x0, y0 - lo_y, hi_y - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
  x1 = x0 + t1 * dx;
  y1 = y0 + t1 * dy;
  x0 = ax;
  y0 = ay;
  return true;
}

/// Line of the given width in pixels: a disc stamped every half pixel along the clipped segment.
inline void line(Image<Rgb8>& img, double x0, double y0, double x1, double y1, Rgb8 c, double width = 1) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double r = std::max(0.0, 0.5 * (width - 1));
  if (!clip_segment(x0, y0, x1, y1, -r - 1, -r - 1, img.width + r, img.height + r)) return;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    if (r == 0)
      put(img, static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), c);
    else
      fill_circle(img, x, y, r, c);
  }
}

/// Dashed line; `phase` (pixels along the dash pattern) carries over between consecutive
/// segments of a polyline so the dashes run on evenly through the corners.
inline void dashed_line(Image<Rgb8>& img, double x0, double y0, double x1, double y1, Rgb8 c, double width, double dash,
                        double gap, double& phase) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (!std::isfinite(len) || len == 0) return;
  const double period = dash + gap;
  double s = 0;
  while (s < len) {
    const double in_period = std::fmod(phase + s, period);
    const bool on = in_period < dash;
    // At least 1/1000 px per step: rounding can leave a remainder too small to advance s.
    const double run = std::max(1e-3, std::min(len - s, on ? dash - in_period : period - in_period));
    if (on)
      line(img, x0 + (x1 - x0) * s / len, y0 + (y1 - y0) * s / len, x0 + (x1 - x0) * (s + run) / len,
           y0 + (y1 - y0) * (s + run) / len, c, width);
    s += run;
  }
  phase = std::fmod(phase + len, period);
}

// ---------------------------------------------------------------------------------------------
// 5x7 font: one byte per row, bit 4 is the leftmost column. Lower-case letters, digits and the
// punctuation axis labels and numbers need; upper case falls back to lower case. Lower case has
// its x-height on rows 2-6, so g, p, q, y fold their descenders into the last two rows.

struct Glyph {
  char ch;
  std::array<uint8_t, 7> rows;
};

// clang-format off
inline constexpr Glyph kFont[] = {
    {' ', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b00000}},
    {'0', {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}},
    {'1', {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'2', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'3', {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110}},
    {'4', {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}},
    {'5', {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}},
    {'6', {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}},
    {'7', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}},
    {'8', {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}},
    {'9', {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}},
    {'a', {0b00000, 0b00000, 0b01110, 0b00001, 0b01111, 0b10001, 0b01111}},
    {'b', {0b10000, 0b10000, 0b10110, 0b11001, 0b10001, 0b10001, 0b11110}},
    {'c', {0b00000, 0b00000, 0b01110, 0b10000, 0b10000, 0b10001, 0b01110}},
    {'d', {0b00001, 0b00001, 0b01101, 0b10011, 0b10001, 0b10001, 0b01111}},
    {'e', {0b00000, 0b00000, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110}},
    {'f', {0b00110, 0b01001, 0b01000, 0b11100, 0b01000, 0b01000, 0b01000}},
    {'g', {0b00000, 0b00000, 0b01111, 0b10001, 0b01111, 0b00001, 0b01110}},
    {'h', {0b10000, 0b10000, 0b10110, 0b11001, 0b10001, 0b10001, 0b10001}},
    {'i', {0b00100, 0b00000, 0b01100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'j', {0b00010, 0b00000, 0b00110, 0b00010, 0b00010, 0b10010, 0b01100}},
    {'k', {0b10000, 0b10000, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010}},
    {'l', {0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'m', {0b00000, 0b00000, 0b11010, 0b10101, 0b10101, 0b10001, 0b10001}},
    {'n', {0b00000, 0b00000, 0b10110, 0b11001, 0b10001, 0b10001, 0b10001}},
    {'o', {0b00000, 0b00000, 0b01110, 0b10001, 0b10001, 0b10001, 0b01110}},
    {'p', {0b00000, 0b00000, 0b11110, 0b10001, 0b11110, 0b10000, 0b10000}},
    {'q', {0b00000, 0b00000, 0b01111, 0b10001, 0b01111, 0b00001, 0b00001}},
    {'r', {0b00000, 0b00000, 0b10110, 0b11001, 0b10000, 0b10000, 0b10000}},
    {'s', {0b00000, 0b00000, 0b01111, 0b10000, 0b01110, 0b00001, 0b11110}},
    {'t', {0b01000, 0b01000, 0b11100, 0b01000, 0b01000, 0b01001, 0b00110}},
    {'u', {0b00000, 0b00000, 0b10001, 0b10001, 0b10001, 0b10011, 0b01101}},
    {'v', {0b00000, 0b00000, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100}},
    {'w', {0b00000, 0b00000, 0b10001, 0b10001, 0b10101, 0b10101, 0b01010}},
    {'x', {0b00000, 0b00000, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001}},
    {'y', {0b00000, 0b00000, 0b10001, 0b10001, 0b01111, 0b00001, 0b01110}},
    {'z', {0b00000, 0b00000, 0b11111, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'.', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b01100}},
    {',', {0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b00100, 0b01000}},
    {'-', {0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000}},
    {'+', {0b00000, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0b00000}},
    {'=', {0b00000, 0b00000, 0b11111, 0b00000, 0b11111, 0b00000, 0b00000}},
    {'[', {0b01110, 0b01000, 0b01000, 0b01000, 0b01000, 0b01000, 0b01110}},
    {']', {0b01110, 0b00010, 0b00010, 0b00010, 0b00010, 0b00010, 0b01110}},
    {'(', {0b00010, 0b00100, 0b01000, 0b01000, 0b01000, 0b00100, 0b00010}},
    {')', {0b01000, 0b00100, 0b00010, 0b00010, 0b00010, 0b00100, 0b01000}},
    {':', {0b00000, 0b01100, 0b01100, 0b00000, 0b01100, 0b01100, 0b00000}},
    {'/', {0b00000, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b00000}},
    {'%', {0b11000, 0b11001, 0b00010, 0b00100, 0b01000, 0b10011, 0b00011}},
    {'_', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b11111}},
    {'>', {0b01000, 0b00100, 0b00010, 0b00001, 0b00010, 0b00100, 0b01000}},
};
// clang-format on

/// A character without a glyph draws as a hollow box, so a missing glyph is visible, not silent.
inline constexpr std::array<uint8_t, 7> kMissingGlyph = {0b11111, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b11111};

inline const std::array<uint8_t, 7>& glyph(char ch) {
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const Glyph& g : kFont)
    if (g.ch == lower) return g.rows;
  return kMissingGlyph;
}

/// Text advances 6 font pixels per character (5 wide + 1 space); `scale` magnifies each pixel.
inline int text_width(const std::string& s, int scale) {
  return s.empty() ? 0 : static_cast<int>(s.size()) * 6 * scale - scale;
}
inline int text_height(int scale) { return 7 * scale; }

/// Draws `s` with its top-left corner at (x, y).
inline void text(Image<Rgb8>& img, int x, int y, const std::string& s, int scale, Rgb8 c) {
  for (size_t i = 0; i < s.size(); ++i) {
    const auto& rows = glyph(s[i]);
    const int gx = x + static_cast<int>(i) * 6 * scale;
    for (int r = 0; r < 7; ++r)
      for (int col = 0; col < 5; ++col)
        if (rows[r] & (0b10000 >> col))
          fill_rect(img, gx + col * scale, y + r * scale, gx + (col + 1) * scale - 1, y + (r + 1) * scale - 1, c);
  }
}

}  // namespace hf::io::raster
