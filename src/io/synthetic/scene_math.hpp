#pragma once
// Signed distance functions of the synthetic room's primitives in each primitive's local frame,
// their gradients, and the slab test that bounds them. All distances are exact Euclidean
// distances (positive outside the solid), so sphere tracing may step by them safely.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::io::synth {

/// Box of half extents h at the origin: q = |p| - h, d = |max(q, 0)| + min(max_i q_i, 0)
/// (Quilez, "distance functions", sdBox; exact inside and outside).
inline float box_sdf(float px, float py, float pz, float hx, float hy, float hz) {
  const float qx = std::abs(px) - hx, qy = std::abs(py) - hy, qz = std::abs(pz) - hz;
  const float ox = std::max(qx, 0.0f), oy = std::max(qy, 0.0f), oz = std::max(qz, 0.0f);
  return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max(qx, std::max(qy, qz)), 0.0f);
}
inline float box_sdf(const Eigen::Vector3f& p, const Eigen::Vector3f& h) {
  return box_sdf(p.x(), p.y(), p.z(), h.x(), h.y(), h.z());
}

/// Gradient of box_sdf: sign(p) * max(q, 0) / |max(q, 0)| outside, the axis of the largest q inside.
inline Eigen::Vector3f box_gradient(const Eigen::Vector3f& p, const Eigen::Vector3f& h) {
  const Eigen::Vector3f q = p.cwiseAbs() - h;
  Eigen::Vector3f g = Eigen::Vector3f::Zero();
  if (q.maxCoeff() > 0.0f) {
    g = q.cwiseMax(0.0f);
    g /= g.norm();
  } else {
    int a = 0;
    q.maxCoeff(&a);
    g[a] = 1.0f;
  }
  for (int i = 0; i < 3; ++i) g[i] = p[i] < 0.0f ? -g[i] : g[i];
  return g;
}

/// Capped cylinder with axis y, radius r, half height hh: d = (|p.xz| - r, |p.y| - hh),
/// min(max(d.x, d.y), 0) + |max(d, 0)| (Quilez, sdCappedCylinder; exact).
inline float cylinder_sdf(float px, float py, float pz, float r, float hh) {
  const float dx = std::sqrt(px * px + pz * pz) - r;
  const float dy = std::abs(py) - hh;
  const float ox = std::max(dx, 0.0f), oy = std::max(dy, 0.0f);
  return std::min(std::max(dx, dy), 0.0f) + std::sqrt(ox * ox + oy * oy);
}
inline float cylinder_sdf(const Eigen::Vector3f& p, float r, float hh) { return cylinder_sdf(p.x(), p.y(), p.z(), r, hh); }

/// Gradient of cylinder_sdf: radial, axial, or their blend beyond the rim.
inline Eigen::Vector3f cylinder_gradient(const Eigen::Vector3f& p, float r, float hh) {
  const float rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
  const Eigen::Vector3f radial = rho > 1e-9f ? Eigen::Vector3f(p.x() / rho, 0, p.z() / rho) : Eigen::Vector3f(1, 0, 0);
  const Eigen::Vector3f axial(0, p.y() < 0.0f ? -1.0f : 1.0f, 0);
  const float dx = rho - r, dy = std::abs(p.y()) - hh;
  if (dx > 0.0f && dy > 0.0f) return (dx * radial + dy * axial) / std::sqrt(dx * dx + dy * dy);
  return dx >= dy ? radial : axial;
}

/// Sphere of radius r: d = |p| - r.
inline float sphere_sdf(float px, float py, float pz, float r) { return std::sqrt(px * px + py * py + pz * pz) - r; }
inline float sphere_sdf(const Eigen::Vector3f& p, float r) { return sphere_sdf(p.x(), p.y(), p.z(), r); }

inline Eigen::Vector3f sphere_gradient(const Eigen::Vector3f& p) {
  const float n = p.norm();
  return n > 1e-9f ? Eigen::Vector3f(p / n) : Eigen::Vector3f(0, -1, 0);
}

/// Clips [t0, t1] to the parameters where o + t d lies in the box [-h, h] (Kay & Kajiya slabs).
/// Returns false when the clipped interval is empty.
inline bool clip_to_box(const float* o, const float* d, const float* h, float& t0, float& t1) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-20f) {
      if (std::abs(o[a]) > h[a]) return false;
      continue;
    }
    const float inv = 1.0f / d[a];
    float ta = (-h[a] - o[a]) * inv, tb = (h[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}
inline bool clip_to_box(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& h, float& t0,
                        float& t1) {
  return clip_to_box(o.data(), d.data(), h.data(), t0, t1);
}

/// Where a ray from inside the axis-aligned box [lo, hi] leaves it: t = min over axes of the
/// positive slab distance; `axis` and `positive_side` name the face it leaves through.
inline float exit_box(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
                      const Eigen::Vector3f& hi, int& axis, bool& positive_side) {
  float best = std::numeric_limits<float>::infinity();
  axis = 0;
  positive_side = true;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0.0f) {
      const float t = (hi[a] - o[a]) / d[a];
      if (t < best) best = t, axis = a, positive_side = true;
    } else if (d[a] < 0.0f) {
      const float t = (lo[a] - o[a]) / d[a];
      if (t < best) best = t, axis = a, positive_side = false;
    }
  }
  return best;
}

}  // namespace hf::io::synth
