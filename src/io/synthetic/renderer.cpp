// Depth rendering of the synthetic room. Each pixel's ray is sphere-traced through the
// primitives whose oriented bounds it crosses; a per-frame screen-space cull (8x8 tiles) keeps
// that list short, and the room shell (an axis-aligned box with recesses) is intersected
// analytically. The Kinect noise model then perturbs or removes the exact depth.
#include "io/synthetic/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "io/synthetic/counter_rng.hpp"
#include "io/synthetic/scene_impl.hpp"
#include "io/synthetic/sensor_noise.hpp"

namespace hf::io::synth {
namespace {

constexpr int kTile = 8;               // px, culling tile edge
constexpr float kBoundMargin = 1e-3f;  // m, bounds are this much larger than their solid
constexpr float kHitEps = 1e-4f;       // m, a camera ray stops this close to a surface
constexpr float kShadowEps = 2e-4f;    // m, a projector ray this close to a surface is blocked
constexpr float kShadowOffset = 2e-3f; // m, projector rays start this far off the surface
constexpr int kMaxSteps = 256;         // sphere-tracing steps before a ray is given up (left missing)
constexpr float kNearZ = 1e-3f;        // m, nearest clipping depth for the bounds' projection
constexpr float kInf = std::numeric_limits<float>::infinity();

/// out = m v for a row-major 3x3 m (plain floats: the hot loops avoid Eigen's call overhead).
inline void mul3(const float* m, const float* v, float* out) {
  out[0] = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
  out[1] = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
  out[2] = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
}

void store(const Eigen::Matrix3f& m, float* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
}

/// A primitive as one frame sees it.
struct FramePrim {
  float world_to_local[9];  ///< R_l^T, row-major
  float cam_to_local[9];    ///< R_l^T R_c: camera-frame directions to local
  float origin_local[3];    ///< camera centre in the local frame
  float centre[3];          ///< m, world
  float bound[3];           ///< local half extents + margin
  float u0 = 0, u1 = 0, v0 = 0, v1 = 0;  ///< projected bounds, px
  float a0 = 0, a1 = 0;                  ///< the same columns as normalised x/z
  float inv_z0 = 0, inv_z1 = 0;          ///< 1 / camera depth over the bound's corners: [1/z_max, 1/z_min]
  bool visible = false;                  ///< some part lies beyond the clipping depth
};

/// A ray (o + t d, local frame) inside one primitive's bound for t in [t0, t1].
struct Candidate {
  float o[3], d[3];
  float t0, t1;
  int prim;
  float sdf_at(const Primitive& p, float t) const {
    return p.local_sdf(o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]);
  }
  Eigen::Vector3f point(float t) const { return {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]}; }
};

enum class Trace { hit, miss, exhausted };

struct Hit {
  float t = 0;  ///< ray parameter = depth along the optical axis for camera rays
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
};

void sort_by_entry(Candidate* c, int n) {
  for (int i = 1; i < n; ++i) {
    Candidate x = c[i];
    int j = i - 1;
    for (; j >= 0 && c[j].t0 > x.t0; --j) c[j + 1] = c[j];
    c[j + 1] = x;
  }
}

/// Sphere tracing over the candidates (Hart 1996): at t the step is the smallest exact SDF of the
/// primitives whose bound contains t, capped at the next bound's entry, so no surface is skipped.
/// `len` is the Euclidean length of one unit of t.
Trace sphere_trace(const std::vector<Primitive>& prims, const Candidate* c, int n, float len, float eps,
                   float& t_hit, int& j_hit) {
  if (n == 0) return Trace::miss;
  float t = c[0].t0;
  int first = 0;
  for (int step = 0; step < kMaxSteps; ++step) {
    while (first < n && c[first].t1 < t) ++first;
    float best = kInf, next_t0 = kInf;
    int best_j = -1;
    bool live = false;
    for (int j = first; j < n; ++j) {
      if (c[j].t0 > t) {
        next_t0 = c[j].t0;
        live = true;
        break;
      }
      if (c[j].t1 < t) continue;
      live = true;
      const float d = c[j].sdf_at(prims[c[j].prim], t);
      if (d < best) best = d, best_j = j;
    }
    if (!live) return Trace::miss;
    if (best_j < 0) {
      t = next_t0;
      continue;
    }
    if (best < eps) {
      t_hit = t;
      j_hit = best_j;
      return Trace::hit;
    }
    t = std::min(t + best / len, next_t0);
  }
  return Trace::exhausted;
}

/// Newton steps on f(t) = sdf(o + t d) from a sphere-traced hit: t -= f / f' (f' = grad . d),
/// taking the residual below 1e-6 m on planar faces, and far below 0.5 mm on curved ones.
float refine_hit(const Primitive& p, const Candidate& c, float t, float len) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3f q = c.point(t);
    const float f = p.local_sdf(q);
    const float g = p.local_gradient(q).dot(Eigen::Vector3f(c.d[0], c.d[1], c.d[2]));
    if (g > -0.02f * len) break;  // near-grazing: the step would be unreliable; keep the traced t
    const float dt = std::clamp(-f / g, -0.005f, 0.005f);
    t += dt;
    if (std::abs(dt) < 1e-7f) break;
  }
  return t;
}

bool inside(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Eigen::Vector3f& p, float tol) {
  return p.x() >= lo.x() - tol && p.y() >= lo.y() - tol && p.z() >= lo.z() - tol && p.x() <= hi.x() + tol &&
         p.y() <= hi.y() + tol && p.z() <= hi.z() + tol;
}

class FrameRenderer {
 public:
  FrameRenderer(const SyntheticScene::Impl& scene, const SyntheticOptions& opts, const Pose& pose, uint64_t key,
                bool brute_force)
      : scene_(scene), opts_(opts), frame_key_(frame_key(opts.noise.seed, key)), brute_force_(brute_force) {
    rc_ = pose.topLeftCorner<3, 3>();
    oc_ = pose.topRightCorner<3, 1>();
    projector_ = oc_ + rc_ * Eigen::Vector3f(opts.noise.baseline_m, 0, 0);
    ntx_ = (opts.width + kTile - 1) / kTile;
    nty_ = (opts.height + kTile - 1) / kTile;
    // Incidence angles below both grazing thresholds never drop a pixel; skip acos for them.
    const float start = std::min(opts.noise.grazing_ramp_start_deg, opts.noise.grazing_angle_deg);
    cos_ramp_start_ = start <= 0.0f ? 2.0f : std::cos(start * static_cast<float>(M_PI) / 180.0f);
    setup_culling();
  }

  void render(Image<uint16_t>& out, RenderStats& stats) const {
    const int w = opts_.width, h = opts_.height;
    out = Image<uint16_t>(w, h, 0);
    size_t hits = 0, exhausted = 0;
#pragma omp parallel reduction(+ : hits, exhausted)
    {
      std::vector<Candidate> scratch(scene_.prims.size() + 1);
#pragma omp for schedule(dynamic, 2)
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          out(u, v) = render_pixel(u, v, scratch.data(), hits, exhausted);
        }
      }
    }
    stats.surface_hits = hits;
    stats.budget_exhausted = exhausted;
  }

 private:
  /// Projects every primitive's bound, then lists per 8x8 tile the primitives that camera rays and
  /// projector rays from its pixels may meet.
  void setup_culling() {
    const Intrinsics& k = opts_.camera;
    const float lateral = opts_.noise.enabled ? std::max(0.0f, opts_.noise.lateral_sigma_px) : 0.0f;
    // Covers rounding, lateral jitter (clamped to 4 sigma) and the few-px shift of a projector
    // ray's start point off the surface.
    const float margin_px = 3.0f + 4.0f * lateral;
    const int n = static_cast<int>(scene_.prims.size());
    frame_prims_.assign(n, FramePrim{});

    // Clipping depth: no primitive comes nearer to the camera centre than d0 (its distance to
    // the nearest one), so camera rays (t |(x, y, 1)| < d0) and projector rays (which stay within
    // z |(x, y, 1)| + |b| of the centre at depth z) meet nothing nearer than
    // z_c = (d0 - |b|) / max |(x, y, 1)|. Bounds are projected only beyond z_c, which keeps the
    // projection of furniture beside the camera finite and small.
    float d0 = kInf;
    for (const Primitive& p : scene_.prims) d0 = std::min(d0, p.sdf(oc_));
    const float xm = std::max(k.cx + margin_px, opts_.width - 1 - k.cx + margin_px) / k.fx;
    const float ym = std::max(k.cy + margin_px, opts_.height - 1 - k.cy + margin_px) / k.fy;
    const float ray_len_max = std::sqrt(xm * xm + ym * ym + 1.0f);
    clip_z_ = std::max(kNearZ, 0.99f * (d0 - std::abs(opts_.noise.baseline_m)) / ray_len_max);
    for (int i = 0; i < n; ++i) {
      const Primitive& p = scene_.prims[i];
      FramePrim& f = frame_prims_[i];
      const Eigen::Matrix3f w2l = p.rot.transpose();
      store(w2l, f.world_to_local);
      store(w2l * rc_, f.cam_to_local);
      const Eigen::Vector3f ol = w2l * (oc_ - p.centre);
      const Eigen::Vector3f bound = p.half + Eigen::Vector3f::Constant(kBoundMargin);
      for (int a = 0; a < 3; ++a) f.origin_local[a] = ol[a], f.centre[a] = p.centre[a], f.bound[a] = bound[a];
      // Project the part of the bound beyond the clipping depth: its corners there plus the
      // points where its edges cross the clipping plane (a convex polytope's projection is the
      // hull of its vertices' projections).
      Eigen::Vector3f corners[8];
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3f corner((c & 1) ? bound.x() : -bound.x(), (c & 2) ? bound.y() : -bound.y(),
                                     (c & 4) ? bound.z() : -bound.z());
        corners[c] = rc_.transpose() * (p.rot * corner + p.centre - oc_);
      }
      f.u0 = f.v0 = f.inv_z0 = kInf;
      f.u1 = f.v1 = f.inv_z1 = -kInf;
      auto add = [&](const Eigen::Vector3f& x) {
        const float iz = 1.0f / x.z(), u = k.fx * x.x() * iz + k.cx, v = k.fy * x.y() * iz + k.cy;
        f.inv_z0 = std::min(f.inv_z0, iz), f.inv_z1 = std::max(f.inv_z1, iz);
        f.u0 = std::min(f.u0, u), f.u1 = std::max(f.u1, u);
        f.v0 = std::min(f.v0, v), f.v1 = std::max(f.v1, v);
      };
      for (int c = 0; c < 8; ++c) {
        if (corners[c].z() >= clip_z_) add(corners[c]);
        for (int bit = 1; bit < 8; bit <<= 1) {
          if (c & bit) continue;
          const Eigen::Vector3f &x0 = corners[c], &x1 = corners[c | bit];
          if ((x0.z() < clip_z_) != (x1.z() < clip_z_)) {
            Eigen::Vector3f x = x0 + (clip_z_ - x0.z()) / (x1.z() - x0.z()) * (x1 - x0);
            x.z() = clip_z_;
            add(x);
          }
        }
      }
      f.visible = f.inv_z1 > 0.0f;
      if (!f.visible) continue;
      f.u0 -= margin_px, f.v0 -= margin_px, f.u1 += margin_px, f.v1 += margin_px;
      f.a0 = (f.u0 - k.cx) / k.fx;
      f.a1 = (f.u1 - k.cx) / k.fx;
    }
    if (brute_force_) {  // every primitive is a candidate for every ray
      for (FramePrim& f : frame_prims_) {
        f.u0 = f.v0 = f.a0 = -kInf;
        f.u1 = f.v1 = f.a1 = f.inv_z1 = kInf;
        f.inv_z0 = 0.0f;
        f.visible = true;
      }
    }

    // Camera rays: primitives whose projected bound covers the tile. Projector rays from a pixel
    // can only meet a primitive whose bound, widened towards the far side of the baseline by its
    // largest disparity f b / z_min, covers that pixel (see projector_shadowed).
    const float bp = std::max(opts_.noise.baseline_m, 0.0f), bn = std::max(-opts_.noise.baseline_m, 0.0f);
    build_tile_lists([](const FramePrim& f, float& u0, float& u1) { u0 = f.u0, u1 = f.u1; }, camera_tiles_);
    build_tile_lists(
        [&](const FramePrim& f, float& u0, float& u1) {
          u0 = bp > 0.0f ? f.u0 - k.fx * bp * f.inv_z1 : f.u0;
          u1 = bn > 0.0f ? f.u1 + k.fx * bn * f.inv_z1 : f.u1;
        },
        shadow_tiles_);
  }

  /// Compressed per-tile lists (offsets + items, primitives in index order) of the primitives
  /// whose column range `cols(f, u0, u1)` and row range [v0, v1] overlap each tile.
  struct TileLists {
    std::vector<uint32_t> offsets;  ///< items of tile t: [offsets[t], offsets[t + 1])
    std::vector<uint16_t> items;
  };
  template <class Cols>
  void build_tile_lists(Cols cols, TileLists& out) const {
    const int n = static_cast<int>(frame_prims_.size());
    out.offsets.assign(static_cast<size_t>(ntx_) * nty_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<uint32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
      for (int i = 0; i < n; ++i) {
        const FramePrim& f = frame_prims_[i];
        float u0, u1;
        cols(f, u0, u1);
        if (!f.visible || u1 < 0 || u0 > opts_.width - 1 || f.v1 < 0 || f.v0 > opts_.height - 1) continue;
        const int tx0 = tile_index(u0, ntx_), tx1 = tile_index(u1, ntx_);
        const int ty0 = tile_index(f.v0, nty_), ty1 = tile_index(f.v1, nty_);
        for (int ty = ty0; ty <= ty1; ++ty)
          for (int tx = tx0; tx <= tx1; ++tx) {
            const size_t t = static_cast<size_t>(ty) * ntx_ + tx;
            if (pass == 0) ++out.offsets[t + 1];
            else out.items[fill[t]++] = static_cast<uint16_t>(i);
          }
      }
      if (pass == 0) {
        for (size_t t = 1; t < out.offsets.size(); ++t) out.offsets[t] += out.offsets[t - 1];
        out.items.assign(out.offsets.back(), 0);
      }
    }
  }

  static int tile_index(float px, int n) {
    if (!(px > 0.0f)) return 0;  // also -inf
    if (px >= static_cast<float>(n * kTile)) return n - 1;
    return std::min(n - 1, static_cast<int>(px) / kTile);
  }

  /// Where a camera ray leaves the room's free space (box plus recesses); `normal` faces the room.
  float room_exit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, Eigen::Vector3f& normal) const {
    const Room& room = scene_.room;
    int axis = 0;
    bool positive = true;
    float t = exit_box(o, d, room.lo, room.hi, axis, positive);
    const Eigen::Vector3f x = o + t * d;
    for (const Recess& r : room.recesses) {
      if (inside(r.lo, r.hi, x, 1e-5f)) {
        t = exit_box(o, d, r.lo, r.hi, axis, positive);
        break;
      }
    }
    normal = Eigen::Vector3f::Zero();
    normal[axis] = positive ? -1.0f : 1.0f;
    return t;
  }

  /// Whether the segment from s (in free space) to the projector b (inside the room box) stays in
  /// the room's free space: trivially when s is in the convex room box; from a recess, when the
  /// segment enters the room box through that recess's opening.
  bool room_segment_free(const Eigen::Vector3f& s, const Eigen::Vector3f& b) const {
    const Room& room = scene_.room;
    if (inside(room.lo, room.hi, s, 1e-6f)) return true;
    for (const Recess& r : room.recesses) {
      if (!inside(r.lo, r.hi, s, 1e-6f)) continue;
      float s0 = 0, s1 = 1;
      if (!clip_to_box(s - 0.5f * (room.lo + room.hi), b - s, 0.5f * (room.hi - room.lo), s0, s1)) return false;
      return inside(r.lo, r.hi, s + s0 * (b - s), 1e-4f);
    }
    return false;
  }

  /// The exact surface seen through camera-frame direction (xn, yn, 1), at most max range away.
  Trace trace_camera_ray(float uu, float vv, float xn, float yn, int tile, Candidate* cand, Hit& hit) const {
    const float dc[3] = {xn, yn, 1.0f};
    const float len = std::sqrt(xn * xn + yn * yn + 1.0f);
    const Eigen::Vector3f dw = rc_ * Eigen::Vector3f(xn, yn, 1.0f);
    Eigen::Vector3f room_normal;
    const float t_room = room_exit(oc_, dw, room_normal);
    const float t_max = std::min(t_room, opts_.noise.max_range_m);
    int n = 0;
    for (uint32_t it = camera_tiles_.offsets[tile], end = camera_tiles_.offsets[tile + 1]; it < end; ++it) {
      const int i = camera_tiles_.items[it];
      const FramePrim& f = frame_prims_[i];
      if (uu < f.u0 || uu > f.u1 || vv < f.v0 || vv > f.v1) continue;
      Candidate& c = cand[n];
      mul3(f.cam_to_local, dc, c.d);
      c.o[0] = f.origin_local[0], c.o[1] = f.origin_local[1], c.o[2] = f.origin_local[2];
      c.t0 = 0.0f;
      c.t1 = t_max;
      c.prim = i;
      if (clip_to_box(c.o, c.d, f.bound, c.t0, c.t1)) ++n;
    }
    sort_by_entry(cand, n);
    float t = 0;
    int j = -1;
    const Trace r = sphere_trace(scene_.prims, cand, n, len, kHitEps, t, j);
    if (r == Trace::hit) {
      const Primitive& p = scene_.prims[cand[j].prim];
      hit.t = refine_hit(p, cand[j], t, len);
      hit.normal = p.rot * p.local_gradient(cand[j].point(hit.t));
      return Trace::hit;
    }
    if (r == Trace::exhausted) return r;
    if (t_room <= opts_.noise.max_range_m) {
      hit.t = t_room;
      hit.normal = room_normal;
      return Trace::hit;
    }
    return Trace::miss;
  }

  /// Whether the projector (baseline_m along camera +x) cannot light surface point p (normal n):
  /// the surface faces away from it, or the segment towards it crosses a surface. In the camera
  /// image that segment runs along the point's own row towards the projector's side, and its
  /// inverse depth is linear in the normalised column a = x/z: 1/z(a) = 1/z_s + (a - a_s) / b
  /// (the projector ray has constant disparity). A primitive can block it only if its projected
  /// column range and inverse-depth range overlap that line, which rejects almost all of them
  /// before any 3D test.
  bool projector_shadowed(const Eigen::Vector3f& p, const Eigen::Vector3f& n, Candidate* cand) const {
    if (n.dot(projector_ - p) <= 0.0f) return true;
    const Eigen::Vector3f s = p + kShadowOffset * n;
    const Eigen::Vector3f d = projector_ - s;
    if (!room_segment_free(s, projector_)) return true;
    const Intrinsics& k = opts_.camera;
    const float b = opts_.noise.baseline_m, inv_b = 1.0f / b;
    const bool right = b > 0.0f;
    const Eigen::Vector3f sc = rc_.transpose() * (s - oc_);
    if (!(sc.z() > clip_z_)) return false;  // cannot happen for a point the camera sees
    const float inv_zs = 1.0f / sc.z(), a_s = sc.x() * inv_zs;
    const float u_s = k.fx * a_s + k.cx, v_s = k.fy * sc.y() * inv_zs + k.cy;
    const int tile = tile_index(v_s, nty_) * ntx_ + tile_index(u_s, ntx_);
    const float sw[3] = {s.x(), s.y(), s.z()}, dw[3] = {d.x(), d.y(), d.z()};
    int count = 0;
    for (uint32_t it = shadow_tiles_.offsets[tile], end = shadow_tiles_.offsets[tile + 1]; it < end; ++it) {
      const int i = shadow_tiles_.items[it];
      const FramePrim& f = frame_prims_[i];
      {
        if (v_s < f.v0 || v_s > f.v1) continue;
        // Columns of the bound on the projector's side of the point, as normalised x/z.
        const float c0 = right ? std::max(f.a0, a_s) : f.a0, c1 = right ? f.a1 : std::min(f.a1, a_s);
        if (c0 > c1) continue;
        const float w0 = inv_zs + (c0 - a_s) * inv_b, w1 = inv_zs + (c1 - a_s) * inv_b;
        if (std::max(w0, w1) < f.inv_z0 || std::min(w0, w1) > f.inv_z1) continue;
      }
      Candidate& c = cand[count];
      const float rel[3] = {sw[0] - f.centre[0], sw[1] - f.centre[1], sw[2] - f.centre[2]};
      mul3(f.world_to_local, rel, c.o);
      mul3(f.world_to_local, dw, c.d);
      c.t0 = 0.0f;
      c.t1 = 1.0f;
      c.prim = i;
      if (clip_to_box(c.o, c.d, f.bound, c.t0, c.t1)) ++count;
    }
    sort_by_entry(cand, count);
    float t = 0;
    int j = -1;
    return sphere_trace(scene_.prims, cand, count, d.norm(), kShadowEps, t, j) != Trace::miss;
  }

  uint16_t render_pixel(int u, int v, Candidate* scratch, size_t& hits, size_t& exhausted) const {
    const Intrinsics& k = opts_.camera;
    const NoiseModel& nm = opts_.noise;
    const uint64_t pixel = pixel_key(frame_key_, static_cast<uint64_t>(v) * opts_.width + u);
    auto random_word = [&](uint64_t stream) { return stream_word(pixel, stream); };
    float uu = static_cast<float>(u), vv = static_cast<float>(v);
    if (nm.enabled && nm.lateral_sigma_px > 0.0f) {
      uu += nm.lateral_sigma_px * std::clamp(standard_normal(random_word(4), random_word(5)), -4.0f, 4.0f);
      vv += nm.lateral_sigma_px * std::clamp(standard_normal(random_word(6), random_word(7)), -4.0f, 4.0f);
    }
    const int tile = tile_index(vv, nty_) * ntx_ + tile_index(uu, ntx_);
    const float xn = (uu - k.cx) / k.fx, yn = (vv - k.cy) / k.fy;
    Hit hit;
    const Trace r = trace_camera_ray(uu, vv, xn, yn, tile, scratch, hit);
    if (r == Trace::exhausted) ++exhausted;
    if (r != Trace::hit) return 0;
    ++hits;
    float z = hit.t;
    if (nm.enabled) {
      const Eigen::Vector3f ray = (rc_ * Eigen::Vector3f(xn, yn, 1.0f)).normalized();
      const float cos_incidence = std::clamp(-hit.normal.dot(ray), 0.0f, 1.0f);
      if (cos_incidence < cos_ramp_start_) {
        const float theta_deg = std::acos(cos_incidence) * (180.0f / static_cast<float>(M_PI));
        const float p = grazing_dropout_probability(theta_deg, nm.grazing_ramp_start_deg, nm.grazing_angle_deg);
        if (p > 0.0f && unit_uniform(random_word(2)) < p) return 0;
      }
      if (nm.dropout_prob > 0.0f && unit_uniform(random_word(3)) < nm.dropout_prob) return 0;
      if (nm.edge_shadows && nm.baseline_m != 0.0f) {
        const Eigen::Vector3f p = oc_ + hit.t * (rc_ * Eigen::Vector3f(xn, yn, 1.0f));
        if (projector_shadowed(p, hit.normal, scratch)) return 0;
      }
      if (nm.disparity_sigma_px > 0.0f || nm.disparity_quant_px > 0.0f) {
        const float noise = standard_normal(random_word(0), random_word(1));
        z = disparity_noisy_depth(z, k.fx * nm.baseline_m, nm.disparity_sigma_px, nm.disparity_quant_px, noise);
      }
      if (z < nm.min_range_m || z > nm.max_range_m) return 0;
    }
    if (!(z > 0.0f)) return 0;
    const float units = std::round(z * kSyntheticUnitsPerMetre);
    return static_cast<uint16_t>(std::min(units, 65535.0f));
  }

  const SyntheticScene::Impl& scene_;
  const SyntheticOptions& opts_;
  uint64_t frame_key_;  ///< noise key of this frame (counter_rng.hpp)
  bool brute_force_;
  Eigen::Matrix3f rc_;
  Eigen::Vector3f oc_, projector_;
  int ntx_ = 0, nty_ = 0;
  float cos_ramp_start_ = 0.0f;
  float clip_z_ = kNearZ;  ///< m, camera depth below which no primitive can be met (setup_culling)
  std::vector<FramePrim> frame_prims_;
  TileLists camera_tiles_, shadow_tiles_;
};

}  // namespace

Image<uint16_t> render_depth(const SyntheticScene& scene, const SyntheticOptions& opts, const Pose& camera_to_world,
                             uint64_t noise_key, RenderStats* stats, bool brute_force) {
  FrameRenderer renderer(scene.impl(), opts, camera_to_world, noise_key, brute_force);
  Image<uint16_t> out;
  RenderStats s;
  renderer.render(out, s);
  if (stats) *stats = s;
  return out;
}

}  // namespace hf::io::synth
