// Per-kernel comparisons of image outputs (kernel_error.hpp): depth, vertex and normal maps.
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/kernel_error.hpp"

namespace hf::eval {

namespace {

/// A non-finite element is never data: it lands among the validity mismatches instead of
/// turning the mean into NaN.
bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool valid_depth(float d) { return std::isfinite(d) && d > 0.0f; }
/// (0, 0, 0) is "no point" for depth2vertex (z = d) and raycast alike; testing the whole vector
/// rather than z alone keeps a raycast vertex that happens to lie on the world's z = 0 plane.
bool valid_vertex(const Vec3f& v) { return finite(v) && !(v.x == 0.0f && v.y == 0.0f && v.z == 0.0f); }
bool valid_normal_element(const Vec3f& n) { return finite(n) && valid_normal(n); }

template <class T, class Valid>
KernelError compare(const char* what, const Image<T>& ref, const Image<T>& test, Valid valid) {
  if (ref.width != test.width || ref.height != test.height)
    throw std::invalid_argument(std::string("compare_") + what + ": sizes differ (" + std::to_string(ref.width) +
                                "x" + std::to_string(ref.height) + " vs " + std::to_string(test.width) + "x" +
                                std::to_string(test.height) + ")");
  KernelErrorAccumulator acc;
  for (size_t i = 0; i < ref.data.size(); ++i) {
    const bool vr = valid(ref.data[i]), vt = valid(test.data[i]);
    if (vr && vt)
      acc.add(ref.data[i], test.data[i]);
    else if (vr != vt)
      acc.add_validity_mismatch();
  }
  return acc.result();
}

}  // namespace

KernelError compare_depth(const Image<float>& ref, const Image<float>& test) {
  return compare("depth", ref, test, [](float d) { return valid_depth(d); });
}

KernelError compare_vertex(const Image<Vec3f>& ref, const Image<Vec3f>& test) {
  return compare("vertex", ref, test, [](const Vec3f& v) { return valid_vertex(v); });
}

KernelError compare_normal(const Image<Vec3f>& ref, const Image<Vec3f>& test) {
  return compare("normal", ref, test, [](const Vec3f& n) { return valid_normal_element(n); });
}

}  // namespace hf::eval
