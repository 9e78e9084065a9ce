#pragma once
// Small fixed-size vector types used by every kernel's math. They are plain aggregates
// templated on the scalar (float, double, ap_fixed) so the same equations compile for the
// ref/fast schedules and for HLS, where Eigen is not available.

// Per-pixel and per-sample math that the fast schedule calls in its inner loops and GCC's
// heuristics would leave out of line (a call costs up to 60 % there): HF_ALWAYS_INLINE on a
// function, HF_LAMBDA_INLINE on a lambda (after its parameter list). Nothing for HLS.
#if defined(__GNUC__) && !defined(__SYNTHESIS__)
#define HF_ALWAYS_INLINE inline __attribute__((always_inline))
#define HF_LAMBDA_INLINE __attribute__((always_inline))
#else
#define HF_ALWAYS_INLINE inline
#define HF_LAMBDA_INLINE
#endif

namespace hf {

template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T> inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> inline Vec3<T> operator*(const Vec3<T>& a, T s) { return {a.x * s, a.y * s, a.z * s}; }
template <class T> inline T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

using Vec3f = Vec3<float>;

/// Rigid transform p' = R p + t as a 3x4 row-major matrix (the kernels' view of an SE3 pose).
template <class T>
struct Rigid {
  T r[3][3];
  T t[3];
};

template <class T> inline Vec3<T> transform(const Rigid<T>& m, const Vec3<T>& p) {
  return {m.r[0][0] * p.x + m.r[0][1] * p.y + m.r[0][2] * p.z + m.t[0],
          m.r[1][0] * p.x + m.r[1][1] * p.y + m.r[1][2] * p.z + m.t[1],
          m.r[2][0] * p.x + m.r[2][1] * p.y + m.r[2][2] * p.z + m.t[2]};
}
template <class T> inline Vec3<T> rotate(const Rigid<T>& m, const Vec3<T>& p) {
  return {m.r[0][0] * p.x + m.r[0][1] * p.y + m.r[0][2] * p.z,
          m.r[1][0] * p.x + m.r[1][1] * p.y + m.r[1][2] * p.z,
          m.r[2][0] * p.x + m.r[2][1] * p.y + m.r[2][2] * p.z};
}

}  // namespace hf
