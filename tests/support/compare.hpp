#pragma once
// Image comparison for tests: one schedule's output against another's (ref is the oracle) or
// against an analytic expectation, with an explicit tolerance. The failure message says how bad
// and where: max / mean abs error, the fraction over tolerance, validity mismatches, and the
// first bad pixel with both values (Vitis `analyzeDiff`, Open3D's AllClose reports).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "hlsfusion/kernels.hpp"
#include "hlsfusion/types.hpp"

namespace hf::test {

/// (value - reference) / reference: signed, so a test can bound it on one side.
inline double relative_error(double value, double reference) { return (value - reference) / reference; }

/// Per-element-type rules: what counts as valid, the distance between two elements, and how
/// to print one. Specialise for a new element type (e.g. TrackData) to compare its images.
template <class T>
struct PixelTraits;

template <>
struct PixelTraits<float> {
  /// Depth convention: 0 means "no data"; non-finite values are never valid.
  static bool valid(float v) { return std::isfinite(v) && v != 0.0f; }
  static double distance(float a, float b) { return std::fabs(static_cast<double>(a) - b); }
  static std::string str(float v) {
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
  }
};

template <>
struct PixelTraits<uint16_t> {
  static bool valid(uint16_t v) { return v != 0; }
  static double distance(uint16_t a, uint16_t b) { return std::fabs(static_cast<double>(a) - b); }
  static std::string str(uint16_t v) { return std::to_string(v); }
};

template <>
struct PixelTraits<Vec3f> {
  /// Vertex maps mark "no point" with (0, 0, 0), normal maps with x == kInvalidNormal.
  static bool valid(const Vec3f& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && valid_normal(v) &&
           !(v.x == 0.0f && v.y == 0.0f && v.z == 0.0f);
  }
  /// Euclidean distance, so the tolerance is in the vector's own unit (metres, or unit length).
  static double distance(const Vec3f& a, const Vec3f& b) {
    const double dx = static_cast<double>(a.x) - b.x, dy = static_cast<double>(a.y) - b.y,
                 dz = static_cast<double>(a.z) - b.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  static std::string str(const Vec3f& v) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
  }
};

/// What may differ before a comparison fails. The defaults demand every pixel within tolerance
/// and identical validity; fixed-point schedules may allow a small fraction of outliers.
struct NearOptions {
  double max_fraction_over = 0.0;       ///< of pixels valid in both
  double max_fraction_mismatch = 0.0;   ///< of all pixels, valid in exactly one image
};

/// Statistics of `actual` against `expected`; errors are over pixels valid in both.
struct ImageDiff {
  bool same_size = true;
  size_t pixels = 0;
  size_t compared = 0;        ///< valid in both
  size_t over = 0;            ///< compared pixels with distance > tolerance (or non-finite)
  size_t mismatched = 0;      ///< valid in exactly one
  double max_abs = 0;
  double mean_abs = 0;
  int max_x = -1, max_y = -1;
  int bad_x = -1, bad_y = -1; ///< first (row-major) pixel that is over tolerance or mismatched
  double fraction_over() const { return compared ? static_cast<double>(over) / compared : 0.0; }
  double fraction_mismatch() const { return pixels ? static_cast<double>(mismatched) / pixels : 0.0; }
};

template <class T>
ImageDiff diff_images(const Image<T>& actual, const Image<T>& expected, double tol) {
  using P = PixelTraits<T>;
  ImageDiff d;
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.data.size() != expected.data.size() ||
      actual.data.size() != static_cast<size_t>(actual.width) * static_cast<size_t>(actual.height)) {
    d.same_size = false;
    return d;
  }
  d.pixels = actual.data.size();
  double sum = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const T& a = actual(x, y);
      const T& e = expected(x, y);
      const bool va = P::valid(a), ve = P::valid(e);
      bool bad = false;
      if (va != ve) {
        ++d.mismatched;
        bad = true;
      } else if (va) {
        double dist = P::distance(a, e);
        if (!std::isfinite(dist)) dist = std::numeric_limits<double>::infinity();
        ++d.compared;
        sum += dist;
        if (dist > d.max_abs || d.max_x < 0) {
          d.max_abs = dist;
          d.max_x = x;
          d.max_y = y;
        }
        if (!(dist <= tol)) {
          ++d.over;
          bad = true;
        }
      }
      if (bad && d.bad_x < 0) {
        d.bad_x = x;
        d.bad_y = y;
      }
    }
  }
  d.mean_abs = d.compared ? sum / d.compared : 0.0;
  return d;
}

/// EXPECT_TRUE(images_near(actual, expected, 1e-5)): passes when the fraction of pixels over
/// `tol` and the fraction of validity mismatches are within `opt`; the message describes both.
template <class T>
::testing::AssertionResult images_near(const Image<T>& actual, const Image<T>& expected, double tol,
                                       const NearOptions& opt = {}) {
  using P = PixelTraits<T>;
  const ImageDiff d = diff_images(actual, expected, tol);
  if (!d.same_size) {
    return ::testing::AssertionFailure()
           << "size differs: actual " << actual.width << "x" << actual.height << " (" << actual.data.size()
           << " elements), expected " << expected.width << "x" << expected.height << " ("
           << expected.data.size() << " elements)";
  }
  const bool ok = d.fraction_over() <= opt.max_fraction_over && d.fraction_mismatch() <= opt.max_fraction_mismatch;
  std::ostringstream m;
  m << actual.width << "x" << actual.height << ", tolerance " << tol << ": max abs error " << d.max_abs;
  if (d.max_x >= 0) m << " at (" << d.max_x << ", " << d.max_y << ")";
  m << ", mean abs error " << d.mean_abs << " over " << d.compared << " pixels valid in both; " << d.over
    << " over tolerance (" << 100.0 * d.fraction_over() << " %, allowed " << 100.0 * opt.max_fraction_over
    << " %); " << d.mismatched << " validity mismatches (" << 100.0 * d.fraction_mismatch() << " %, allowed "
    << 100.0 * opt.max_fraction_mismatch << " %)";
  if (d.bad_x >= 0) {
    const T& a = actual(d.bad_x, d.bad_y);
    const T& e = expected(d.bad_x, d.bad_y);
    m << "; first bad pixel (" << d.bad_x << ", " << d.bad_y << "): actual " << P::str(a)
      << (P::valid(a) ? "" : " [invalid]") << ", expected " << P::str(e) << (P::valid(e) ? "" : " [invalid]");
  }
  return ok ? ::testing::AssertionSuccess() << m.str() : ::testing::AssertionFailure() << m.str();
}

}  // namespace hf::test
